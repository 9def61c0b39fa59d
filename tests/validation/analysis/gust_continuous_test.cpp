// Validation of the continuous-turbulence RMS paths (docs/gust.md) against closed-form results:
// random-vibration theory (Rice 1944-45 for N0): single oscillator
// sigma_x^2 = pi G0 / (4 zeta w^3), N0 = w / (2 pi); spectra normalized to sigma^2.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "asekit/analysis/gust_rms.hpp"
#include "asekit/core/error.hpp"

namespace ase {
namespace {

constexpr double kPi = std::numbers::pi;

// x'' + 2 zeta w x' + w^2 x = f; outputs x and x'.
GustPlant oscillator(double w, double zeta) {
  GustPlant p;
  p.A.resize(2, 2);
  p.A << 0, 1, -w * w, -2 * zeta * w;
  p.g = Vector(2);
  p.g << 0, 1;
  p.C = Matrix::Identity(2, 2);
  p.d = Vector::Zero(2);
  p.output_names = {"x", "xdot"};
  p.output_units = {"m", "m/s"};
  return p;
}

// Two lightly damped modes driven together, with a feed-through output.
GustPlant two_modes() {
  GustPlant p;
  p.A = Matrix::Zero(4, 4);
  p.A(0, 1) = 1;
  p.A(1, 0) = -4.0;
  p.A(1, 1) = -0.08;
  p.A(2, 3) = 1;
  p.A(3, 2) = -81.0;
  p.A(3, 3) = -0.9;
  p.A(1, 2) = 0.5;
  p.g = Vector(4);
  p.g << 0, 1, 0, -0.7;
  p.C = Matrix::Zero(3, 4);
  p.C(0, 0) = 1;
  p.C(1, 2) = 1;
  p.C.row(2) = p.A.row(3);  // an acceleration: has feed-through
  p.d = Vector::Zero(3);
  p.d(2) = p.g(3);
  p.output_names = {"q1", "q2", "q2ddot"};
  p.output_units = {"m", "m", "m/s^2"};
  return p;
}

TEST(GustValidation, SingleOscillatorInNearWhiteDryden) {
  // Dryden with L/V = 1e-5 s is white to O((w L/V)^2) below 1e5 rad/s: G0 = sigma^2 L / (pi V).
  const double w = 2.0, zeta = 0.05;
  const Turbulence t{SpectrumKind::dryden, 1e-3, 3.0, 100.0};
  const double G0 = t.sigma * t.sigma * (t.scale_length / t.velocity) / kPi;
  const double var_exact = kPi * G0 / (4 * zeta * w * w * w);
  const auto r = gust_response(oscillator(w, zeta), t);
  for (const MethodResult* m : {&*r.lyapunov, &*r.frequency}) {
    SCOPED_TRACE(m->method);
    EXPECT_NEAR(m->outputs[0].rms * m->outputs[0].rms / var_exact, 1.0, 1e-6);
    EXPECT_NEAR(m->outputs[0].n0 / (w / (2 * kPi)), 1.0, 1e-6);
    EXPECT_NEAR(m->outputs[0].abar, m->outputs[0].rms / t.sigma, 1e-15);
    // x and x' are uncorrelated in stationary response.
    EXPECT_NEAR(m->correlation(0, 1), 0.0, 1e-6);
  }
  EXPECT_TRUE(r.frequency->converged);
}

TEST(GustValidation, SpectraIntegrateToSigmaSquared) {
  // A plant without states and y = w_g: the output variance is the integral of the spectrum.
  GustPlant p;
  p.A.resize(0, 0);
  p.g.resize(0);
  p.C.resize(1, 0);
  p.d = Vector::Ones(1);
  p.output_names = {"w"};
  p.output_units = {"m/s"};
  for (SpectrumKind k : {SpectrumKind::dryden, SpectrumKind::von_karman}) {
    const Turbulence t{k, 762.0, 2.5, 180.0};
    GustOptions o;
    o.method = Method::frequency;
    const auto r = gust_response(p, t, o);
    EXPECT_NEAR(r.frequency->outputs[0].rms / t.sigma, 1.0, 1e-8) << to_string(k);
    EXPECT_TRUE(std::isinf(r.frequency->outputs[0].n0));  // w' of both spectra is not finite
  }
  // Dryden's shaping filter is exact; the von Karman fit reproduces sigma^2 within the
  // accuracy stated in docs/gust.md (order 6: 0.3 %, order 4: 1.5 %).
  EXPECT_NEAR(rational_shape(SpectrumKind::dryden, 0).variance_ratio, 1.0, 1e-13);
  EXPECT_NEAR(rational_shape(SpectrumKind::von_karman, 6).variance_ratio, 1.0, 3e-3);
  EXPECT_NEAR(rational_shape(SpectrumKind::von_karman, 4).variance_ratio, 1.0, 1.5e-2);
  EXPECT_LT(rational_shape(SpectrumKind::von_karman, 6).max_log_error, 0.01);
}

TEST(GustValidation, LyapunovAndFrequencyAgreeForRationalSpectra) {
  const GustPlant p = two_modes();
  GustOptions o;
  o.relative_tolerance = 1e-10;
  {
    const auto r = gust_response(p, {SpectrumKind::dryden, 50.0, 1.0, 60.0}, o);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_LT(r.rms_relative_difference[i], 1e-6) << i;
      if (i < 2) {
        EXPECT_NEAR(r.lyapunov->outputs[i].n0 / r.frequency->outputs[i].n0, 1.0, 1e-6) << i;
      }
    }
    EXPECT_NEAR(r.lyapunov->covariance(0, 1), r.frequency->covariance(0, 1),
                1e-6 * std::sqrt(r.lyapunov->covariance(0, 0) * r.lyapunov->covariance(1, 1)));
    // The acceleration sees the gust directly: its rate is white.
    EXPECT_TRUE(std::isinf(r.lyapunov->outputs[2].n0));
    EXPECT_TRUE(std::isinf(r.frequency->outputs[2].n0));
  }
  {
    o.frequency_spectrum = FrequencySpectrum::rational;  // the same rational von Karman
    const auto r = gust_response(p, {SpectrumKind::von_karman, 50.0, 1.0, 60.0}, o);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_LT(r.rms_relative_difference[i], 1e-6) << i;
  }
}

TEST(GustValidation, VonKarmanFitAgreesWithTrueSpectrum) {
  // The Lyapunov path (rational fit) against the frequency path (true spectrum): the
  // difference is the fit error, within 1 % of RMS at order 6.
  const auto r = gust_response(two_modes(), {SpectrumKind::von_karman, 762.0, 1.0, 200.0});
  for (double d : r.rms_relative_difference) EXPECT_LT(d, 1e-2);
}

TEST(GustValidation, UnstableAndMarginalPlantsAreRefused) {
  GustPlant p = oscillator(2.0, -0.01);
  try {
    gust_response(p, {SpectrumKind::dryden, 100, 1, 50});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("0.02+1.99"), std::string::npos) << e.what();
  }
  p = oscillator(2.0, 0.05);
  p.A(1, 0) = 0;  // rigid body: eigenvalue 0
  EXPECT_THROW(gust_response(p, {SpectrumKind::dryden, 100, 1, 50}), InputError);
  // The Lyapunov-only path checks stability on the Schur form of its own solve.
  GustOptions lyapunov_only;
  lyapunov_only.method = Method::lyapunov;
  EXPECT_THROW(gust_response(p, {SpectrumKind::dryden, 100, 1, 50}, lyapunov_only), InputError);
  try {
    gust_response(oscillator(2.0, -0.01), {SpectrumKind::dryden, 100, 1, 50}, lyapunov_only);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("0.02+1.99"), std::string::npos) << e.what();
  }
}

TEST(GustValidation, MissingVelocityIsAClearError) {
  try {
    gust_response(oscillator(2, 0.05), {SpectrumKind::von_karman, 762, 1, 0});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("velocity"), std::string::npos);
  }
}

}  // namespace
}  // namespace ase
