// Hover heave damping Z_w and thrust control derivative Z_theta0 of the quasistatic rotor
// against the closed forms of momentum and blade-element theory.
//
// Primary reference: W. Johnson, Helicopter Theory, Princeton University Press, 1980, sec. 2.4
// (blade-element thrust in axial flight) and sec. 15.3 (vertical-flight stability derivatives);
// the same forms are Padfield, Helicopter Flight Dynamics, 2nd ed., 2007, eqs. 4.101, 4.102.
//
// Assumptions of the closed forms: uniform inflow from momentum theory responding
// quasistatically; linear lift (cl = a alpha) over the whole blade from the shaft (no hinge
// offset, no tip loss, no root cutout), small inflow angles; no profile drag in the thrust.
// With the blade-element thrust C_T = (sigma a / 2) (theta0 / 3 + theta_tw / 4 - lambda / 2) and
// the momentum balance C_T = 2 lambda_i (lambda_c + lambda_i), lambda = lambda_c + lambda_i, at
// hover (lambda_c = 0, lambda = lambda_h = sqrt(C_T / 2)):
//   dC_T/dlambda_c = -2 sigma a lambda_h / (16 lambda_h + sigma a),
//   dC_T/dtheta0   = (8 / 3) sigma a lambda_h / (16 lambda_h + sigma a).
// With body z down, w = -V_c and Z = -T for an upright shaft:
//   Z_w = rho pi R^2 (Omega R) dC_T/dlambda_c,  Z_theta0 = -rho pi R^2 (Omega R)^2 dC_T/dtheta0,
// and the torque's control derivative from C_Q = lambda C_T (the induced torque; no profile
// drag): dC_Q/dtheta0 = (3/2) lambda_h dC_T/dtheta0.
// Departures of the model from the assumptions: the blade cones (beta_0 ~ 0.05 rad here), which
// turns the section lift by cos(beta_0) and the inflow seen by the blade by cos(beta_0):
// O(beta_0^2) = 0.3 %; the tolerance is 1.5 %.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "asekit/flight/flight_dynamics.hpp"
#include "flight/flight_fixtures.hpp"

namespace ase {
namespace {

TEST(HoverDerivativesValidation, HeaveDampingAndCollectiveDerivativeMatchMomentumBladeElement) {
  const FreeFlightModel m(test::test_single_rotor_vehicle());
  FlightTrimSpec s;
  s.variables = {"collective"};
  s.targets = {"Z"};
  s.pilot_start(0) = 0.15;
  const FlightTrim t = trim_free_flight(m, s);
  ASSERT_TRUE(t.converged) << t.message;
  const StabilityDerivatives d = stability_derivatives(m, t);

  const RotorParameters& p = m.vehicle().rotors[0].rotor;
  const double pi = std::numbers::pi, R = p.radius, vt = p.rotor_speed * R;
  const double A = pi * R * R, sigma = p.num_blades * p.chord / (pi * R), a = p.lift_slope;
  const double W = m.vehicle().airframe.mass * m.vehicle().gravity;
  const double CT = W / (p.air_density * A * vt * vt), lh = std::sqrt(CT / 2);
  const double dct_dlc = -2 * sigma * a * lh / (16 * lh + sigma * a);
  const double dct_dth = (8.0 / 3.0) * sigma * a * lh / (16 * lh + sigma * a);
  const double Zw = p.air_density * A * vt * dct_dlc;
  const double Zth = -p.air_density * A * vt * vt * dct_dth;

  EXPECT_NEAR(d.state(2, 2), Zw, 0.015 * std::abs(Zw)) << "Z_w (N/(m/s))";
  EXPECT_NEAR(d.control(2, 0), Zth, 0.015 * std::abs(Zth)) << "Z_theta0 (N/rad)";
  // Torque: in hover with uniform inflow and no profile drag C_Q = lambda C_T, and with
  // dlambda = dC_T / (4 lambda_h) from momentum, dC_Q/dtheta0 = (3/2) lambda_h dC_T/dtheta0;
  // Q = rho A (Omega R)^2 R C_Q.
  const double Qth = p.air_density * A * vt * vt * R * 1.5 * lh * dct_dth;
  EXPECT_NEAR(d.rotor_torque(0, 6), Qth, 0.015 * Qth) << "Q_theta0 (N m/rad)";
  // The heave mode of the 6-DOF model is the real root Z_w / m.
  const StateSpace ss = flight_dynamics_model(m, t, d);
  EXPECT_NEAR(ss.A()(2, 2), Zw / m.vehicle().airframe.mass,
              0.015 * std::abs(Zw) / m.vehicle().airframe.mass);
  std::printf(
      "hover: Z_w = %.6g N/(m/s) (closed form %.6g), Z_theta0 = %.6g N/rad (%.6g), Q_theta0 = "
      "%.6g N m/rad (%.6g)\n",
      d.state(2, 2), Zw, d.control(2, 0), Zth, d.rotor_torque(0, 6), Qth);
}

}  // namespace
}  // namespace ase

namespace ase {
namespace {

// Heave damping in forward flight, the high-speed form of the same theory: with the Glauert
// inflow lambda_i = C_T / (2 sqrt(mu^2 + lambda^2)) ~ C_T / (2 mu) for lambda << mu and the
// blade-element dC_T = -(sigma a / 4) dlambda (uniform inflow; the reverse-flow terms are
// O(mu^4)),
//   dC_T/dlambda_c = -2 sigma a mu / (8 mu + sigma a),  Z_w = rho pi R^2 (Omega R) dC_T/dlambda_c
// (Johnson, Helicopter Theory, 1980, ch. 15; Padfield, Helicopter Flight Dynamics, 2007, ch. 4).
// Neglected: (lambda/mu)^2 in the inflow's sensitivity (about 1 % at mu = 0.3), coning
// (0.3 %), the body pitch between w and the shaft (cos theta, 0.1 %); tolerance 3 %.
TEST(ForwardFlightDerivativesValidation, HeaveDampingAtMu03MatchesTheHighSpeedForm) {
  const FreeFlightModel m(test::test_single_rotor_vehicle());
  FlightTrimSpec s;
  s.condition.speed = 60;  // mu = 0.3
  s.variables = {"collective", "longitudinal_cyclic", "pitch"};
  s.targets = {"X", "Z", "M"};
  s.pilot_start(0) = 0.12;
  const FlightTrim t = trim_free_flight(m, s);
  ASSERT_TRUE(t.converged) << t.message;
  DerivativeSteps steps;
  const StabilityDerivatives d = stability_derivatives(m, t, steps);
  const RotorParameters& p = m.vehicle().rotors[0].rotor;
  const double pi = std::numbers::pi, R = p.radius, vt = p.rotor_speed * R;
  const double sigma = p.num_blades * p.chord / (pi * R), a = p.lift_slope;
  const double mu = t.loads.rotors[0].advance_ratio;
  const double Zw = p.air_density * pi * R * R * vt * (-2 * sigma * a * mu / (8 * mu + sigma * a));
  EXPECT_NEAR(mu, 0.3, 0.01);
  EXPECT_NEAR(d.state(2, 2), Zw, 0.03 * std::abs(Zw)) << "Z_w (N/(m/s)) at mu = " << mu;
  std::printf("mu = %.4f: Z_w = %.6g N/(m/s) (high-speed form %.6g)\n", mu, d.state(2, 2), Zw);
}

}  // namespace
}  // namespace ase
