// Turbulence-shaped plants: the H2 variance of the shaped plant equals the integral of the
// output PSD under the Dryden spectrum (docs/gust.md conventions: one-sided, per rad/s).
#include "asekit/analysis/gust_plant.hpp"
#include "asekit/control/gust_shaping.hpp"
#include "asekit/control/h2_cost.hpp"
#include "asekit/core/error.hpp"
#include "support/gust_plants.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

namespace {

using namespace ase;

// x' = -a x + b w_g, outputs y1 = x, y2 = w_g (gust feed-through), disturbances gust and
// gust_rate (the rate column drives nothing but must be accepted).
StateSpace first_order(double a, double b, double V) {
  Matrix A = Matrix::Constant(1, 1, -a), B = Matrix::Zero(1, 1), G(1, 2), C(2, 1),
         D = Matrix::Zero(2, 1), H(2, 2);
  G << b, 0;
  C << 1, 0;
  H << 0, 0, 1, 0;
  SignalList dist(2);
  dist[0].name = "gust";
  dist[1].name = "gust_rate";
  OperatingPoint op;
  op.set("V", V, "m/s");
  return StateSpace(A, B, G, C, D, H, {}, {}, dist, {}, op);
}

double variance(const StateSpace& s, int output) {
  H2Plant p;
  p.name = "shaped";
  p.A = s.A();
  p.B = s.B();
  p.C = Matrix::Zero(0, s.num_states());
  p.G = s.G();
  p.W = Matrix::Identity(1, 1);
  p.Cz = s.C().row(output);
  p.Dz = Matrix::Zero(1, s.num_inputs());
  p.Wz = Matrix::Identity(1, 1);
  return evaluate_h2(p, Matrix::Zero(s.num_inputs(), 0), false).J;
}

TEST(GustShaping, DrydenVarianceOfGustAndOfFirstOrderResponse) {
  const double a = 3.0, b = 2.0, V = 50.0;
  GustShaping g;
  g.turbulence.kind = SpectrumKind::dryden;
  g.turbulence.sigma = 1.5;
  g.turbulence.scale_length = 200.0;
  const StateSpace s = shape_gust(first_order(a, b, V), g);
  EXPECT_EQ(s.num_states(), 3);  // plant + Dryden (order 2)
  EXPECT_EQ(s.disturbances()[0].name, "gust_white");
  EXPECT_NEAR(variance(s, 1), 1.5 * 1.5, 1e-10);  // sigma^2, Dryden is exact
  // int_0^inf b^2 / (w^2 + a^2) Phi_t(w) dw by the trapezoid rule on w = tan(theta).
  Turbulence t = g.turbulence;
  t.velocity = V;
  const int n = 200000;
  double sum = 0.5 * b * b / (a * a) * temporal_psd(t, 0.0);  // end point w = 0
  for (int i = 1; i < n; ++i) {
    const double th = (std::numbers::pi / 2) * i / n, w = std::tan(th);
    sum += b * b / (w * w + a * a) * temporal_psd(t, w) * (1 + w * w);
  }
  const double integral = sum * (std::numbers::pi / 2) / n;
  EXPECT_NEAR(variance(s, 0), integral, 1e-6 * integral);
}


std::complex<double> transfer(const Matrix& A, const Matrix& b, const Matrix& c, double d,
                              double omega) {
  const auto n = A.rows();
  const Eigen::MatrixXcd r =
      (std::complex<double>(0, omega) * Eigen::MatrixXcd::Identity(n, n) -
       A.cast<std::complex<double>>())
          .inverse();
  return (c.cast<std::complex<double>>() * r * b.cast<std::complex<double>>())(0, 0) + d;
}

TEST(GustShaping, FoldsGustDerivativesByTheRuleOfTheGustPlant) {
  // Before, ase-tune cascaded its own roll-off with the filter and ase-gust another with the
  // plant; now both fold the derivatives by fold_gust_derivatives, so the shaped transfer
  // function from white noise to y is the filter's times ase-gust's gust plant's.
  for (bool velocity_output : {false, true}) {
    const StateSpace plant = test::mode_with_gust_derivatives(velocity_output, "gust");
    GustShaping g;
    g.turbulence.kind = SpectrumKind::dryden;
    g.turbulence.scale_length = 300.0;
    const StateSpace s = shape_gust(plant, g);
    const GustPlant gp = extract_gust_plant(plant, GustPlantOptions{});
    EXPECT_EQ(s.num_states(), gp.num_states() + 2) << velocity_output;  // + Dryden order 2
    EXPECT_EQ(gp.rolloff > 0, velocity_output);
    Turbulence t = g.turbulence;
    t.velocity = 60.0;
    const ShapingFilter f = shaping_filter(t, 3);
    for (double omega : {0.05, 0.5, 3.0, 20.0, 200.0}) {
      const auto want = transfer(f.A, f.B, f.C, 0.0, omega) *
                        transfer(gp.A, gp.g, gp.C, gp.d(0), omega);
      const auto got = transfer(s.A(), s.G(), s.C(), s.H()(0, 0), omega);
      EXPECT_NEAR(std::abs(got - want), 0.0, 1e-10 * std::abs(want)) << omega;
    }
  }
}

TEST(GustShaping, VelocityFromOperatingPointOrGiven) {
  GustShaping g;
  g.turbulence.kind = SpectrumKind::dryden;
  const auto s1 = shape_gust(first_order(1, 1, 80), g);
  g.turbulence.velocity = 80;
  const auto s2 = shape_gust(first_order(1, 1, 10), g);
  EXPECT_LT((s1.A() - s2.A()).norm(), 1e-14);
}

TEST(GustShaping, UnknownGustInputIsASignalError) {
  GustShaping g;
  g.input = "turbulence";
  EXPECT_THROW(shape_gust(first_order(1, 1, 50), g), SignalError);
}

}  // namespace
