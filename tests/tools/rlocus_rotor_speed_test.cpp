// ase-rlocus sweeping the rotor speed of a rotor model file (lib/rotor/relinearizable_rotor.hpp:
// trim -> periodic linearization -> MBC -> average at every point). Validation against Coleman &
// Feingold (NACA R-1351, ground resonance): the lightly damped isotropic
// rotor of models/ground_resonance, with the air removed, is unstable between two rotor speeds,
// and the crossings the tool reports are the band edges of Coleman's equations written
// independently (tests/validation/periodic/isotropic_rotor.hpp) with the rigid-blade properties.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../validation/periodic/isotropic_rotor.hpp"
#include "asekit/periodic/mbc.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

constexpr double kR = 5.0, kE = 0.3, kMass = 8.0, kHubMass = 600.0, kHubSpring = 1.5e6;
constexpr double kLagDamper = 300.0, kHubDamper = 2000.0;

Eigen::VectorXcd coleman_eigenvalues(double Om) {
  test::RotorParameters q;
  q.blades = 4;
  q.omega = Om;
  q.Mh = kHubMass;
  const double L = kR - kE;
  q.m = kMass * L;
  q.S = kMass * L * L / 2.0;
  q.I = kMass * L * L * L / 3.0;
  q.kh = kHubSpring;
  q.ch = kHubDamper;
  q.kz = kE * q.S * Om * Om;  // centrifugal lag stiffness of a hinge at e
  q.cz = kLagDamper;
  return Eigen::EigenSolver<Matrix>(mbc(test::isotropic_rotor(q, 0.0), 0.0, Om).A()).eigenvalues();
}

double coleman_growth(double Om) { return coleman_eigenvalues(Om).real().maxCoeff(); }

// |Im| of the least stable Coleman eigenvalue: the frequency of the mode that crosses.
double coleman_crossing_frequency(double Om) {
  const Eigen::VectorXcd ev = coleman_eigenvalues(Om);
  Eigen::Index k = 0;
  ev.real().maxCoeff(&k);
  return std::abs(ev(k).imag());
}

double coleman_edge(double stable, double unstable) {
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (stable + unstable);
    (coleman_growth(mid) > 0.0 ? unstable : stable) = mid;
  }
  return 0.5 * (stable + unstable);
}

TEST(AseRlocusRotor, RotorSpeedSweepFindsTheColemanGroundResonanceBand) {
  const auto dir = test::temp_dir();
  const auto model = dir / "ground_resonance_light_damping.yaml";
  {
    std::ofstream f(model);
    f << "kind: rotor\nname: gr\nrotor:\n  num_blades: 4\n  radius: " << kR
      << "\n  hinge_offset: " << kE << "\n  blade_mass_per_length: " << kMass
      << "\n  lag: true\n  lag_damper: " << kLagDamper
      << "\n  flap_damper: 500\n  quadrature_points: 2\n  hub:\n    mass: " << kHubMass
      << "\n    spring_x: " << kHubSpring << "\n    spring_y: " << kHubSpring
      << "\n    damper_x: " << kHubDamper << "\n    damper_y: " << kHubDamper
      << "\noperating_point:\n  rotor_speed: 30\n  air_density: 1e-9\n  # no air (CT needs rho > "
         "0)\ntrim:\n  steps_per_rev: 16\n"
         "linearize:\n  azimuths: 4\n";
  }
  const auto r = test::run_tool(
      "ase-rlocus", model.string() + " --sweep rotor_speed=20:5:110 --format json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& c = j["tables"]["crossings"]["rows"];
  ASSERT_EQ(c.size(), 2u) << r.out.substr(0, 2000);
  EXPECT_EQ(c[0]["direction"], "to_unstable");
  EXPECT_EQ(c[1]["direction"], "to_stable");
  const double lo = c[0]["value"].get<double>(), hi = c[1]["value"].get<double>();
  const double lo_ref = coleman_edge(lo - 3.0, lo + 3.0), hi_ref = coleman_edge(hi + 3.0, hi - 3.0);
  EXPECT_GT(coleman_growth(0.5 * (lo_ref + hi_ref)), 0.0);  // one band between the edges
  EXPECT_NEAR(lo, lo_ref, 1e-6 * lo_ref);
  EXPECT_NEAR(hi, hi_ref, 1e-6 * hi_ref);
  // The crossing mode is Coleman's coalesced regressive-lag / body mode (fixed-frame frequency).
  EXPECT_NEAR(c[0]["omega"].get<double>(), coleman_crossing_frequency(lo_ref),
              1e-5 * c[0]["omega"].get<double>());
  EXPECT_NEAR(c[1]["omega"].get<double>(), coleman_crossing_frequency(hi_ref),
              1e-5 * c[1]["omega"].get<double>());
}

}  // namespace
}  // namespace ase
