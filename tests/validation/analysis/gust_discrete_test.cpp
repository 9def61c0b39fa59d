// Validation of the 1-cos discrete gust (CS-25.341(a), FAR 25.341(a)): the design gust
// velocity formula and the time response of a first-order plant against its closed-form
// solution.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "asekit/analysis/gust_discrete.hpp"
#include "asekit/core/error.hpp"

namespace ase {
namespace {

GustPlant first_order(double a) {
  GustPlant p;
  p.A = Matrix::Constant(1, 1, -a);
  p.g = Vector::Ones(1);
  p.C = Matrix::Ones(1, 1);
  p.d = Vector::Zero(1);
  p.output_names = {"x"};
  p.output_units = {"m"};
  return p;
}

// x' = -a x + (U/2)(1 - cos(W t)) on [0, T], x(0) = 0, W = 2 pi / T; free decay after T.
double exact(double a, double U, double T, double t) {
  const double W = 2 * std::numbers::pi / T;
  auto during = [&](double s) {
    return 0.5 * U *
           ((1 - std::exp(-a * s)) / a -
            (a * std::cos(W * s) + W * std::sin(W * s) - a * std::exp(-a * s)) / (a * a + W * W));
  };
  return t <= T ? during(t) : during(T) * std::exp(-a * (t - T));
}

TEST(DiscreteGustValidation, DesignGustVelocityFollowsCs25) {
  // CS-25.341(a)(5)(i): 17.07 m/s EAS at sea level, 13.41 at 4572 m, 6.36 at 18288 m.
  EXPECT_DOUBLE_EQ(cs25_reference_gust_velocity(0), 17.07);
  EXPECT_NEAR(cs25_reference_gust_velocity(4572), 13.41, 1e-12);
  EXPECT_NEAR(cs25_reference_gust_velocity(18288), 6.36, 1e-12);
  EXPECT_NEAR(cs25_reference_gust_velocity(2286), 0.5 * (17.07 + 13.41), 1e-12);
  EXPECT_THROW(cs25_reference_gust_velocity(20000), InputError);
  // U_ds = U_ref F_g (H/107)^(1/6), TAS = EAS / sqrt(sigma).
  DiscreteGustOptions o;
  o.gradients = {9.0, 107.0};
  o.velocity = 200;
  o.f_g = 0.8;
  o.density_ratio = 0.5;
  o.keep_histories = false;
  const auto r = discrete_gust_response(first_order(2.0), o);
  EXPECT_NEAR(r.cases[1].u_ds, 17.07 * 0.8 / std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(r.cases[0].u_ds, 17.07 * 0.8 * std::pow(9.0 / 107.0, 1.0 / 6.0) / std::sqrt(0.5),
              1e-12);
  EXPECT_NEAR(r.cases[0].duration, 2 * 9.0 / 200, 1e-15);
}

TEST(DiscreteGustValidation, FirstOrderResponseMatchesClosedForm) {
  const double a = 3.0, V = 100.0;
  DiscreteGustOptions o;
  o.gradients = {20.0, 60.0, 107.0};
  o.velocity = V;
  o.dt = 1e-3;
  o.t_end = 3.0;
  const auto r = discrete_gust_response(first_order(a), o);
  double best = 0, best_H = 0;
  for (const auto& c : r.cases) {
    double peak = 0;
    for (std::size_t k = 0; k < c.time.size(); ++k) {
      const double y = exact(a, c.u_ds, c.duration, c.time[k]);
      EXPECT_NEAR(c.outputs(static_cast<Eigen::Index>(k), 0), y, 1e-6 * c.u_ds)
          << c.H << " t=" << c.time[k];
      peak = std::max(peak, y);
    }
    EXPECT_NEAR(c.peak_max[0], peak, 1e-6 * c.u_ds);
    if (peak > best) {
      best = peak;
      best_H = c.H;
    }
  }
  // The slow plant responds most to the longest gust.
  EXPECT_EQ(r.peaks[0].critical_H, best_H);
  EXPECT_EQ(best_H, 107.0);
  EXPECT_NEAR(r.peaks[0].peak, best, 1e-6 * best);
}

TEST(DiscreteGustValidation, MissingVelocityIsAClearError) {
  try {
    discrete_gust_response(first_order(1.0), {});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("velocity"), std::string::npos);
  }
}

}  // namespace
}  // namespace ase
