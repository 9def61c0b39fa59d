// A rigid, restrained typical section in a sharp-edged and in 1-cos gusts against the
// Kuessner-function solution (lift growth in a sharp-edged gust). Kuessner function in R. T.
// Jones's approximation (Bisplinghoff, Ashley & Halfman, Aeroelasticity, 1955, sec. 5-7):
//   psi(s) = 1 - 0.5 e^(-0.13 s) - 0.5 e^(-s),
// s = V t / b semichords travelled. Lift per span L(s) = 2 pi rho V b [w(0) psi(s) +
// integral_0^s w'(sigma) psi(s - sigma) d sigma] (Duhamel). The lag states realize psi' exactly
// (x_k' = -a_k x_k + w), so the closed-form Duhamel integral of each exponential is the
// reference for the discrete-gust time integration.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "asekit/analysis/gust_discrete.hpp"
#include "asekit/analysis/time_response.hpp"

namespace ase {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1.225, kB = 1.0, kV = 100.0;  // kg/m^3, semichord m, m/s
const double a1 = 0.13 * kV / kB, a2 = kV / kB;       // 1/s

GustPlant kuessner_section() {
  GustPlant p;
  p.A = Matrix::Zero(2, 2);
  p.A(0, 0) = -a1;
  p.A(1, 1) = -a2;
  p.g = Vector::Ones(2);
  // psi'(s) = 0.065 e^(-0.13 s) + 0.5 e^(-s); per unit time a factor V/b.
  p.C.resize(1, 2);
  p.C << 2 * kPi * kRho * kV * kB * (kV / kB) * 0.065, 2 * kPi * kRho * kV * kB * (kV / kB) * 0.5;
  p.d = Vector::Zero(1);
  p.output_names = {"lift"};
  p.output_units = {"N/m"};
  return p;
}

double psi(double s) { return 1 - 0.5 * std::exp(-0.13 * s) - 0.5 * std::exp(-s); }

// Duhamel integral of e^(-a t) with the 1-cos gust of amplitude U over [0, T].
double one_cos_lag(double a, double U, double T, double t) {
  const double W = 2 * kPi / T;
  auto during = [&](double s) {
    return 0.5 * U *
           ((1 - std::exp(-a * s)) / a -
            (a * std::cos(W * s) + W * std::sin(W * s) - a * std::exp(-a * s)) / (a * a + W * W));
  };
  return t <= T ? during(t) : during(T) * std::exp(-a * (t - T));
}

TEST(KuessnerValidation, SharpEdgedGustLiftIsKuessnerFunction) {
  const GustPlant p = kuessner_section();
  const StateSpace sys = StateSpace::without_disturbances(p.A, p.g, p.C, p.d);
  InputSignal step;
  step.shape = InputShape::step;
  step.amplitude = 2.0;  // w0, m/s
  const double dt = 1e-4;
  const auto r = simulate(sys, 0, step, dt, 0.5);
  const double quasi_steady = 2 * kPi * kRho * kV * kB * step.amplitude;
  for (double s : {0.5, 1.0, 5.0, 20.0, 50.0}) {
    const auto k = static_cast<Eigen::Index>(std::lround(s * kB / kV / dt));
    EXPECT_NEAR(r.outputs(k, 0) / quasi_steady, psi(s), 1e-7) << "s = " << s;
  }
  EXPECT_NEAR(r.outputs(0, 0), 0.0, 1e-12);  // psi(0) = 0: no lift at entry
}

TEST(KuessnerValidation, OneMinusCosineGustLiftMatchesDuhamelIntegral) {
  DiscreteGustOptions o;
  o.gradients = {9.0, 30.0, 107.0};
  o.velocity = kV;
  o.dt = 1e-4;
  o.t_end = 2.5;
  const auto r = discrete_gust_response(kuessner_section(), o);
  const double k = 2 * kPi * kRho * kV * kB * (kV / kB);
  for (const auto& c : r.cases) {
    double peak = 0;
    for (std::size_t i = 0; i < c.time.size(); i += 50) {
      const double t = c.time[i];
      const double L = k * (0.065 * one_cos_lag(a1, c.u_ds, c.duration, t) +
                            0.5 * one_cos_lag(a2, c.u_ds, c.duration, t));
      EXPECT_NEAR(c.outputs(static_cast<Eigen::Index>(i), 0), L, 1e-6 * k * c.u_ds / a2) << c.H;
      peak = std::max(peak, L);
    }
    // Unsteady lift stays below the quasi-steady 2 pi rho V b U_ds, more so for short gusts.
    EXPECT_LT(c.peak_max[0], 2 * kPi * kRho * kV * kB * c.u_ds);
    EXPECT_NEAR(c.peak_max[0], peak, 1e-3 * peak);
  }
  EXPECT_LT(r.cases[0].peak_max[0] / r.cases[0].u_ds, r.cases[2].peak_max[0] / r.cases[2].u_ds);
  EXPECT_EQ(r.peaks[0].critical_H, 107.0);
}

}  // namespace
}  // namespace ase
