// Validation: isotropic rotor on an isotropic support (benchmarks.md, "Isotropic rotor on an
// isotropic support"; Coleman & Feingold, NACA R-1351). Multi-blade coordinates make the linear
// model of the rotor linearizer time invariant for N >= 3 blades, so the Floquet exponents of the
// periodic linearization equal the eigenvalues of the MBC model modulo j Omega (to 1e-8).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/linearize.hpp"
#include "periodic/floquet.hpp"
#include "periodic/mbc.hpp"
#include "rotor/rotor_model.hpp"

namespace ase {
namespace {

RotorParameters coleman_rotor(int blades) {
  RotorParameters p;
  p.num_blades = blades;
  p.radius = 5.0;
  p.hinge_offset = 0.3;
  p.blade_mass_per_length = 8.0;
  p.lag = true;
  p.lag_damper = 3000.0;
  p.flap_spring = 2.0e4;
  p.hub = true;
  p.hub_mass = 600.0;
  p.hub_spring_x = p.hub_spring_y = 1.5e6;
  p.hub_damper_x = p.hub_damper_y = 2.0e4;
  p.rotor_speed = 30.0;
  p.inflow_ratio = 0.0;
  return p;
}

class IsotropicRotor : public ::testing::TestWithParam<int> {};

TEST_P(IsotropicRotor, FloquetExponentsEqualMbcEigenvaluesModuloOmega) {
  const RotorModel model(coleman_rotor(GetParam()));
  const double Om = model.parameters().rotor_speed;
  const int nx = model.num_states();
  // Zero collective and inflow: the trim orbit is the undeformed rotor at every azimuth.
  const Vector x0 = Vector::Zero(nx), u0 = Vector::Zero(3), w0 = Vector::Zero(3);
  // The periodic linearization at 36 azimuths; A(psi) holds harmonics up to 2/rev only, so the
  // Fourier interpolation of the Floquet solver reproduces it exactly between the stations.
  std::vector<Vector> orbit(36, x0);
  const PeriodicStateSpace lin = linearize_periodic(model, orbit, u0, w0);
  FloquetOptions fo;
  fo.transition.steps = 72;
  const FloquetResult fl = floquet(lin, fo);
  // MBC of the sampled periodic model; isotropic, so every sample is the same constant model.
  const PeriodicStateSpace m = mbc(lin);
  const Matrix& A0 = m.sample(0).A();
  EXPECT_LT((m.sample(7).A() - A0).norm(), 1e-9 * A0.norm()) << "MBC model is not time invariant";
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Matrix>(A0).eigenvalues();
  ASSERT_EQ(static_cast<int>(fl.modes.size()), nx);
  for (const auto& mode : fl.modes) {
    double best = 1e300;
    for (Eigen::Index i = 0; i < ev.size(); ++i) {
      const double dre = mode.exponent.real() - ev(i).real();
      double dim = std::remainder(mode.exponent.imag() - ev(i).imag(), Om);
      best = std::min(best, std::hypot(dre, dim));
    }
    EXPECT_LT(best, 1e-8 * std::max(1.0, std::abs(mode.exponent))) << "exponent " << mode.exponent;
  }
}

INSTANTIATE_TEST_SUITE_P(Blades, IsotropicRotor, ::testing::Values(3, 4, 5));

}  // namespace
}  // namespace ase
