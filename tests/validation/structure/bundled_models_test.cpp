// Bundled structure models against published or closed-form results:
// spinning cable (NREL/TP-500-35328 eq. 4.5), 1.5-MW tower (NREL/TP-500-35328 Table 4, mode
// labels corrected, see below), Goland wing (Goland 1945; Goland & Luke 1948), 1.5-MW blade mass
// and c.g. (derived from NREL/TP-500-35328 App. A1), and a gyroscopic spinning shaft (closed form,
// Euler-Bernoulli).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "asekit/structure/beam_file.hpp"
#include "asekit/structure/modal_analysis.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

BeamModel bundled(const std::string& name) {
  return read_beam_file(test::source_dir() / "models" / name / (name + ".yaml")).beam;
}

std::vector<double> of_type(const BeamModalResult& r, const std::string& type) {
  std::vector<double> f;
  for (const auto& m : r.modes)
    if (m.type == type) f.push_back(m.frequency);
  return f;
}

TEST(SpinningCable, MatchesOmegaSqrtK2KMinus1) {
  // NREL/TP-500-35328 eq. (4.5): omega_k = Omega sqrt(k (2k - 1)); RCAS (Table 5) is 0.8 % high.
  const BeamMatrices bm = assemble(bundled("spinning_cable"));
  ModeOptions o;
  o.count = 3;
  for (double omega : {2.0, 10.0, 50.0}) {
    const BeamModalResult r = compute_modes(bm, omega, o);
    ASSERT_EQ(r.modes.size(), 3u);
    for (int k = 1; k <= 3; ++k)
      EXPECT_NEAR(r.modes[k - 1].frequency / (omega * std::sqrt(k * (2.0 * k - 1))), 1.0, 1e-3)
          << "Omega " << omega << " mode " << k;
  }
}

TEST(Tower1p5MW, MatchesTable4WithCorrectedLabels) {
  // NREL/TP-500-35328 Table 4 (RCAS column): bending pairs 6.64, 28.09, 69.48, 130.28, 209.89;
  // torsion 95.91, 199.41; axial 121.14, 296.46 (the report labels modes 8 and 14 torsion; torsion
  // and axial FE show they are axial, and mode 11 the 2nd torsion). A fine-mesh FE of the App. A4
  // properties (derived, rotary inertia included) gives bending 6.64 28.09 69.47 130.20 209.46,
  // torsion 95.57 197.01, axial 121.06 293.63; RCAS/UMARC agree with it within 0.2 % (bending),
  // and 1.2 % for the 2nd torsion and axial modes, which are the tolerances used here.
  const BeamModel b = bundled("tower_1p5mw");
  ModeOptions o;
  o.count = 16;
  const BeamModalResult r = compute_modes(assemble(b), 0.0, o);
  const auto flap = of_type(r, "flap"), lag = of_type(r, "lag");
  const auto tors = of_type(r, "torsion"), ax = of_type(r, "axial");
  const double bend[] = {6.64, 28.09, 69.48, 130.28, 209.89};
  ASSERT_GE(flap.size(), 5u);
  ASSERT_GE(lag.size(), 5u);
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(flap[k] / bend[k], 1.0, 3e-3) << "bending " << k + 1;
    EXPECT_NEAR(lag[k] / flap[k], 1.0, 1e-9) << "isotropic pair " << k + 1;
  }
  ASSERT_GE(tors.size(), 2u);
  ASSERT_GE(ax.size(), 2u);
  EXPECT_NEAR(tors[0] / 95.91, 1.0, 5e-3);
  EXPECT_NEAR(tors[1] / 199.41, 1.0, 1.5e-2);
  EXPECT_NEAR(ax[0] / 121.14, 1.0, 3e-3);
  EXPECT_NEAR(ax[1] / 296.46, 1.0, 1.5e-2);
}

TEST(GolandWing, UncoupledAndCoupledFrequencies) {
  // From Goland's (1945) data: uncoupled bending 49.5, torsion 87.1 rad/s; coupled 48.2, 95.7,
  // 243.7 rad/s (converged Rayleigh-Ritz; published values vary with the model: 49.6, 97.0, 248).
  BeamModel b = bundled("goland_wing");
  ModeOptions o;
  o.count = 3;
  const BeamModalResult coupled = compute_modes(assemble(b), 0.0, o);
  ASSERT_EQ(coupled.modes.size(), 3u);
  EXPECT_NEAR(coupled.modes[0].frequency, 48.2, 0.01 * 48.2);
  EXPECT_NEAR(coupled.modes[1].frequency, 95.7, 0.01 * 95.7);
  EXPECT_NEAR(coupled.modes[2].frequency, 243.7, 0.01 * 243.7);
  // Uncoupled: c.g. on the elastic axis with the same pitch inertia about it (8.64 kg m).
  b.properties.cg_y = PropertyTable::uniform(0.0);
  b.properties.mass_radius_y = PropertyTable::uniform(std::sqrt(8.64 / 35.71));
  const BeamModalResult unc = compute_modes(assemble(b), 0.0, o);
  EXPECT_NEAR(of_type(unc, "flap").at(0), 49.5, 0.05);
  EXPECT_NEAR(of_type(unc, "torsion").at(0), 87.1, 0.05);
}

TEST(Blade1p5MW, MassAndCentreOfGravityOfThePropertyTable) {
  // Derived from the App. A1 table of NREL/TP-500-35328 (linear interpolation): blade mass about
  // 4356 kg, c.g. 10.71 m from the root; checks the RCAS property-file reader. M's translational
  // part gives the mass.
  const BeamModel b = bundled("blade_1p5mw");
  EXPECT_DOUBLE_EQ(b.reference_length, 33.25);
  double m = 0, s = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) * b.length / n;
    const double mu = b.properties.mass.at(x / b.reference_length) * b.length / n;
    m += mu;
    s += mu * x;
  }
  EXPECT_NEAR(m, 4356, 1.0);
  EXPECT_NEAR(s / m, 10.71, 0.01);
  EXPECT_NO_THROW(compute_modes(assemble(b), b.rotation.speed, ModeOptions{}));
}

TEST(SpinningShaft, GyroscopicSplitMatchesClosedForm) {
  // A shaft spinning about its own axis (precone 90 deg), seen in the rotating frame:
  // m (q'' + 2 i Omega q' - Omega^2 q) + EI q'''' = 0 with q = v + i w gives
  // (lambda + Omega)^2 = omega_n^2, so each bending mode omega_n splits into omega_n -+ Omega.
  // Needs the Coriolis (G) and spin-softening terms; the quadratic eigenproblem solves it.
  BeamModel b;
  b.name = "shaft";
  b.length = 2.0;
  b.elements = 24;
  b.active = {false, true, true, false};
  b.properties.mass = PropertyTable::uniform(10.0);
  b.properties.ei_flap = PropertyTable::uniform(2e4);
  b.properties.ei_lag = PropertyTable::uniform(2e4);
  b.rotation.precone = std::numbers::pi / 2;
  const double beta1 = 1.8751040687, wn = beta1 * beta1 * std::sqrt(2e4 / (10.0 * 16.0));
  const double omega = 3.0;
  ModeOptions o;
  o.count = 2;
  const BeamModalResult r = compute_modes(assemble(b), omega, o);
  ASSERT_EQ(r.modes.size(), 2u);
  EXPECT_NE(r.method.find("quadratic"), std::string::npos);
  EXPECT_NEAR(r.modes[0].frequency, wn - omega, 1e-4 * wn);
  EXPECT_NEAR(r.modes[1].frequency, wn + omega, 1e-4 * wn);
  // Without G the symmetric problem gives sqrt(wn^2 - Omega^2) twice: G matters.
  o.gyroscopic = false;
  const BeamModalResult s = compute_modes(assemble(b), omega, o);
  EXPECT_NEAR(s.modes[0].frequency, std::sqrt(wn * wn - omega * omega), 1e-4 * wn);
}

}  // namespace
}  // namespace ase
