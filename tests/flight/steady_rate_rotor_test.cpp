// The rotor on a steadily pitching shaft (lib/flight/detail/steady_rate_rotor.hpp): flapping
// and hub forces in hover against blade-element theory.
//
// The hovering flap equation of an articulated blade with zero hinge offset (Johnson, Helicopter
// Theory, 1980, ch. 5: flapping with hub angular velocity), psi = Omega t, shaft pitch rate q
// about the hub y axis (q_bar = q / Omega), Lock number gamma, uniform inflow lambda:
//   beta'' + (gamma/8) beta' + beta = -2 q_bar sin(psi) + (gamma/8) q_bar cos(psi)
// (the Coriolis moment of the turning shaft and the aerodynamic one of the blade's motion with
// it), whose periodic solution lags the shaft: beta_1c = 16 q_bar / gamma, beta_1s = q_bar.
// The hub forces follow from the section loads (lift normal to the blade, in-plane force
// -L U_P / U_T) averaged over the azimuth, with U_P = lambda - x beta_1c sin(psi):
//   H = -(T beta_1c / 2) (2 theta0/3 - 3 lambda/2) / (theta0/3 - lambda/2)   (along hub x),
//   Y = -(T / 2) (q_bar + beta_0 beta_1c / (3 (theta0/3 - lambda/2)))       (along hub y),
// T the thrust: half the tip-path-plane tilt comes through the lift's radial component, the rest
// of H from the first harmonic of the in-plane force, and Y has the coning's share. Assumptions:
// small angles, no twist, no tip loss, no profile drag; neglected: O(beta^2) terms (0.2 %).
#include <gtest/gtest.h>

#include "asekit/flight/detail/steady_rate_rotor.hpp"
#include "asekit/rotor/trim.hpp"
#include "flight/flight_fixtures.hpp"

namespace ase {
namespace {

TEST(SteadyRateRotor, HoverFlappingAndHubForcesOnAPitchingShaftMatchBladeElementTheory) {
  RotorParameters p = test::test_main_rotor();
  const double lambda = 0.05, theta0 = 0.15, q = 0.01;
  p.inflow_ratio = lambda;
  const detail::SteadyRateRotor m(p, 0.0, q);
  Vector u(3);
  u << theta0, 0, 0;
  const Vector w = Vector::Zero(3);
  TrimOptions o;
  o.steps_per_rev = 72;
  o.azimuth_stations = 36;
  const TrimResult t = trim_periodic(m, u, w, {}, {}, o);
  ASSERT_TRUE(t.converged) << t.message;
  Vector avg = Vector::Zero(m.num_outputs()), y;
  for (size_t k = 0; k < t.orbit.size(); ++k) {
    m.evaluate(m.period() * static_cast<double>(k) / 36.0, t.orbit[k], u, w, nullptr, &y);
    avg += y / 36.0;
  }
  auto out = [&](const char* n) { return avg(find_signal(m.outputs(), n)); };
  const double qb = q / p.rotor_speed, gamma = p.lock_number();
  const double b1c = 16 * qb / gamma, T = out("thrust"), b0 = out("beta_0");
  EXPECT_NEAR(out("beta_1c"), b1c, 0.005 * b1c);
  EXPECT_NEAR(out("beta_1s"), qb, 0.005 * qb);
  const double ct_part = theta0 / 3 - lambda / 2;
  const double H = -(T * b1c / 2) * (2 * theta0 / 3 - 1.5 * lambda) / ct_part;
  const double Y = -(T / 2) * (qb + b0 * b1c / (3 * ct_part));
  EXPECT_NEAR(out("hub_force_x"), H, 0.02 * std::abs(H));
  EXPECT_NEAR(out("hub_force_y"), Y, 0.02 * std::abs(Y));
  // Zero hinge offset and no spring: no hub moment.
  EXPECT_NEAR(out("hub_moment_x"), 0, 1e-9 * T);
  EXPECT_NEAR(out("hub_moment_y"), 0, 1e-9 * T);
}

}  // namespace
}  // namespace ase
