// Uniform rotating blade (Bir, NREL/TP-500-35328, 2005, uniform spinning blade): flap against the
// analytical columns of its Table 6 (Wright, Smith, Thresher & Wang 1982, J. Appl. Mech. 49), lag
// against Euler-Bernoulli with section rotary inertia (derived values, fine mesh), torsion against
// the closed form with the propeller moment, non-rotating cantilever against (beta L)^2 (eq. 4.2).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "asekit/structure/modal_analysis.hpp"

namespace ase {
namespace {

BeamModel uniform_blade(int elements) {
  BeamModel b;
  b.name = "uniform_blade";
  b.length = std::sqrt(1000.0);  // 31.623 m
  b.elements = elements;
  auto& p = b.properties;
  p.mass = PropertyTable::uniform(100.0);
  p.ei_flap = PropertyTable::uniform(1e8);
  p.ei_lag = PropertyTable::uniform(1e9);
  p.gj = PropertyTable::uniform(1e5);
  p.mass_radius_y = PropertyTable::uniform(0.1);
  p.mass_radius_z = PropertyTable::uniform(1e-3);
  b.active.axial = false;  // inextensible (RCAS EA = 1e12)
  return b;
}

std::vector<double> freqs_of(const BeamModalResult& r, const std::string& type) {
  std::vector<double> f;
  for (const auto& m : r.modes)
    if (m.type == type) f.push_back(m.frequency);
  return f;
}

BeamModalResult modes_at(const BeamModel& b, double omega, int count) {
  ModeOptions o;
  o.count = count;
  return compute_modes(assemble(b), omega, o);
}

TEST(UniformBlade, NonRotatingCantileverMatchesBetaLSquared) {
  // Exact cantilever: (beta L)^2 = 3.5160, 22.0345, 61.6972, 120.902, 199.860 (EI/(m L^4) = 1).
  const double ref[] = {3.5160, 22.0345, 61.6972, 120.902, 199.860};
  // Pure Euler-Bernoulli: no flap rotary inertia.
  BeamModel b = uniform_blade(40);
  b.properties.mass_radius_z = PropertyTable::uniform(0.0);
  const auto f = freqs_of(modes_at(b, 0.0, 30), "flap");
  ASSERT_GE(f.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(f[k] / ref[k], 1.0, 2e-5) << "mode " << k + 1;
}

TEST(UniformBlade, RotatingFlapMatchesTable6) {
  // NREL/TP-500-35328 Table 6, analytical columns (Wright et al. 1982), 4 significant digits.
  struct Row { double omega, f1, f2, f3; };
  const Row rows[] = {{0, 3.516, 22.035, 61.697},  {1, 3.682, 22.181, 61.842},
                      {2, 4.137, 22.615, 62.273},  {3, 4.797, 23.320, 62.985},
                      {4, 5.585, 24.273, 63.967},  {6, 7.360, 26.809, 66.684},
                      {8, 9.257, 29.995, 70.293},  {10, 11.202, 33.640, 74.649},
                      {12, 13.170, 37.603, 79.615}};
  const BeamMatrices bm = assemble(uniform_blade(20));
  ModeOptions o;
  o.count = 24;
  for (const auto& r : rows) {
    const auto f = freqs_of(compute_modes(bm, r.omega, o), "flap");
    ASSERT_GE(f.size(), 3u);
    EXPECT_NEAR(f[0], r.f1, 0.5e-3 * 1.5) << "Omega " << r.omega;
    EXPECT_NEAR(f[1], r.f2, 0.5e-2 * 1.5) << "Omega " << r.omega;
    EXPECT_NEAR(f[2], r.f3, 0.5e-2 * 1.5) << "Omega " << r.omega;
  }
}

TEST(UniformBlade, LagMatchesEulerBernoulliWithRotaryInertia) {
  // Derived: fine-mesh EB + lag rotary inertia m*BKMYY^2 = 1 kg m (within 0.03 % of RCAS in
  // NREL/TP-500-35328 Table 7). Omega = 0: 11.118, 69.668, 195.028; 50: 19.292, 135.605, 281.159.
  const BeamMatrices bm = assemble(uniform_blade(20));
  ModeOptions o;
  o.count = 30;
  const auto f0 = freqs_of(compute_modes(bm, 0.0, o), "lag");
  const auto f50 = freqs_of(compute_modes(bm, 50.0, o), "lag");
  ASSERT_GE(f0.size(), 3u);
  ASSERT_GE(f50.size(), 3u);
  const double r0[] = {11.118, 69.668, 195.028}, r50[] = {19.292, 135.605, 281.159};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(f0[k] / r0[k], 1.0, 2e-4) << "Omega 0 mode " << k + 1;
    EXPECT_NEAR(f50[k] / r50[k], 1.0, 2e-4) << "Omega 50 mode " << k + 1;
  }
}

TEST(UniformBlade, TorsionMatchesClosedFormWithPropellerMoment) {
  // Closed form: omega_n^2 = ((2n-1) pi/(2L))^2 GJ/I_p + Omega^2 (k_y^2 - k_z^2)/(k_y^2 + k_z^2),
  // I_p = m (k_y^2 + k_z^2). Ten elements must be within 0.1 % (issue 3).
  const BeamModel b = uniform_blade(10);
  const BeamMatrices bm = assemble(b);
  const double L = b.length, ky2 = 0.01, kz2 = 1e-6, Ip = 100.0 * (ky2 + kz2);
  ModeOptions o;
  o.count = 40;
  for (double omega : {0.0, 2.0, 10.0, 30.0, 50.0}) {
    const auto f = freqs_of(compute_modes(bm, omega, o), "torsion");
    ASSERT_GE(f.size(), 3u) << "Omega " << omega;
    for (int n = 1; n <= 3; ++n) {
      const double kn = (2 * n - 1) * std::numbers::pi / (2 * L);
      const double ref = std::sqrt(kn * kn * 1e5 / Ip + omega * omega * (ky2 - kz2) / (ky2 + kz2));
      EXPECT_NEAR(f[n - 1] / ref, 1.0, 1e-3) << "Omega " << omega << " mode " << n;
    }
  }
}

}  // namespace
}  // namespace ase
