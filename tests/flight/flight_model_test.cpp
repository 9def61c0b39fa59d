// Free-flight model: rigid-body equations (gravity and attitude equilibrium, exact Jacobian),
// the bad inputs of issue 22 (mixing matrix size, inertia not positive definite, rotation
// direction, more trim targets than variables) and a hover trim with main and tail rotor.
#include <gtest/gtest.h>

#include <cmath>

#include "asekit/core/error.hpp"
#include "asekit/flight/flight_trim.hpp"
#include "flight/flight_fixtures.hpp"

namespace ase {
namespace {

TEST(FreeFlightRigidBody, WeightBalancedAtAnyAttitudeGivesNoAcceleration) {
  const FlightVehicle v = test::test_single_rotor_vehicle();
  for (const double phi : {0.0, 0.3, -0.2})
    for (const double theta : {0.0, 0.25, -0.4}) {
      FlightState x = FlightState::Zero();
      x(6) = phi;
      x(7) = theta;
      const BodyLoads lift = -gravity_loads(v.airframe, v.gravity, phi, theta);
      EXPECT_NEAR(lift.head<3>().norm(), v.airframe.mass * v.gravity, 1e-9);
      EXPECT_LT(rigid_body_rates(v.airframe, v.gravity, x, lift).norm(), 1e-12);
      // Without the lift the body falls at g along earth z, whatever its attitude.
      const FlightState d = rigid_body_rates(v.airframe, v.gravity, x, BodyLoads::Zero());
      const double c = std::cos(theta), s = std::sin(theta);
      const double down = -s * d(0) + std::sin(phi) * c * d(1) + std::cos(phi) * c * d(2);
      EXPECT_NEAR(down, v.gravity, 1e-12);
    }
}

TEST(FreeFlightRigidBody, JacobianMatchesCentralDifferences) {
  RigidBody b;
  b.mass = 1500;
  b.inertia << 1800, 0, -300, 0, 6000, 0, -300, 0, 5200;
  FlightState x;
  x << 30, -2, 3, 0.1, -0.05, 0.2, 0.15, 0.1, 0.3;
  BodyLoads l;
  l << 200, -100, -14000, 500, -300, 800;
  const RigidBodyJacobian J = rigid_body_jacobian(b, 9.81, x);
  for (int j = 0; j < 9; ++j) {
    FlightState xp = x, xm = x;
    const double h = 1e-6 * std::max(1.0, std::abs(x(j)));
    xp(j) += h;
    xm(j) -= h;
    const FlightState fd =
        (rigid_body_rates(b, 9.81, xp, l) - rigid_body_rates(b, 9.81, xm, l)) / (2 * h);
    EXPECT_LT((fd - J.A.col(j)).norm(), 1e-6 * std::max(1.0, fd.norm())) << "column " << j;
  }
  for (int j = 0; j < 6; ++j) {
    BodyLoads lp = l, lm = l;
    lp(j) += 1;
    lm(j) -= 1;
    const FlightState fd =
        (rigid_body_rates(b, 9.81, x, lp) - rigid_body_rates(b, 9.81, x, lm)) / 2;
    EXPECT_LT((fd - J.B.col(j)).norm(), 1e-9) << "load " << j;
  }
}

void expect_input_error(const FlightVehicle& v, const std::string& fragment) {
  try {
    FreeFlightModel m(v);
    ADD_FAILURE() << "no error, expected one naming '" << fragment << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(FreeFlightBadInput, MixingMatrixOfTheWrongSize) {
  FlightVehicle v = test::test_helicopter();
  v.mixing.gains = Matrix::Zero(3, 4);  // two rotors need 6 rows
  expect_input_error(v, "mixing matrix is 3 x 4, expected 6 x 4");
  v = test::test_helicopter();
  v.mixing.offsets = Vector::Zero(4);
  expect_input_error(v, "offsets have 4 entries, expected 6");
}

TEST(FreeFlightBadInput, InertiaNotPositiveDefinite) {
  FlightVehicle v = test::test_single_rotor_vehicle();
  v.airframe.inertia(0, 2) = v.airframe.inertia(2, 0) = 5000;  // I_xz^2 > I_xx I_zz
  expect_input_error(v, "expected a positive definite tensor");
  v = test::test_single_rotor_vehicle();
  v.airframe.inertia(0, 1) = 10;
  expect_input_error(v, "not symmetric");
  v = test::test_single_rotor_vehicle();
  v.airframe.mass = 0;
  expect_input_error(v, "airframe mass = 0");
}

TEST(FreeFlightBadInput, RotationDirectionNotPlusOrMinusOne) {
  FlightVehicle v = test::test_helicopter();
  v.rotors[1].direction = 2;
  expect_input_error(v, "rotor 'tail' direction = 2, expected +1");
  v.rotors[1].direction = 0;
  expect_input_error(v, "direction = 0");
  v = test::test_helicopter();
  v.rotors[1].azimuth_origin = Eigen::Vector3d(0, -2, 0);
  expect_input_error(v, "not parallel to the shaft");
}

TEST(FreeFlightBadInput, MoreTargetsThanVariables) {
  const FreeFlightModel m(test::test_helicopter());
  FlightTrimSpec s;
  s.variables = {"collective", "pitch"};
  try {
    trim_free_flight(m, s);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("6 targets"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2 variables"), std::string::npos) << e.what();
  }
  s.variables = {"collective", "yaw"};
  s.targets = {"Z"};
  EXPECT_THROW(trim_free_flight(m, s), InputError);
  s.variables = {"collective"};
  s.condition.speed = -1;
  EXPECT_THROW(trim_free_flight(m, s), InputError);
}

TEST(FreeFlightBadInput, TurnWithZeroSpeed) {
  const FreeFlightModel m(test::test_helicopter());
  FlightTrimSpec s;
  s.condition.turn_rate = 0.1;
  try {
    trim_free_flight(m, s);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("turn_rate = 0.1 rad/s with speed = 0"), std::string::npos)
        << e.what();
  }
}

TEST(FreeFlightMirror, ClockwiseRotorIsTheMirrorImage) {
  // The same rotor turning the other way: thrust and in-plane force along the flow are equal,
  // the side force and the torque reaction change sign.
  FlightRotor r;
  r.name = "main";
  r.rotor = test::test_main_rotor();
  const Eigen::Vector3d air(-20, 0, 1.0), controls(0.12, 0.0, -0.02);
  const FlightRotorLoads a = flight_rotor_loads(r, air, Eigen::Vector3d::Zero(), controls);
  r.direction = -1;
  const FlightRotorLoads b = flight_rotor_loads(r, air, Eigen::Vector3d::Zero(), controls);
  ASSERT_TRUE(a.converged && b.converged) << a.message << b.message;
  const double s = a.force.norm();
  EXPECT_NEAR(a.force(0), b.force(0), 1e-8 * s);
  EXPECT_NEAR(a.force(1), -b.force(1), 1e-8 * s);
  EXPECT_NEAR(a.force(2), b.force(2), 1e-8 * s);
  EXPECT_NEAR(a.moment(2), -b.moment(2), 1e-8 * std::abs(a.moment(2)));
  EXPECT_GT(a.moment(2), 0);  // counter-clockwise about the shaft (up): the body yaws nose right
}

TEST(FreeFlightTrim, HoverBalancesWeightAndMainRotorTorque) {
  const FreeFlightModel m(test::test_helicopter());
  FlightTrimSpec s;
  s.pilot_start << 0.15, 0, 0, 0.1;
  const FlightTrim t = trim_free_flight(m, s);
  ASSERT_TRUE(t.converged) << t.message;
  const double W = m.vehicle().airframe.mass * m.vehicle().gravity;
  EXPECT_LT(t.residual.head<3>().norm(), 1e-6 * W);
  // Yaw: the tail-rotor thrust times its arm balances the main-rotor torque (the tail rotor's
  // own torque acts about y, the main rotor's hub sits on the yaw axis).
  const double Q = t.loads.rotors[0].torque, T_tail = t.loads.rotors[1].thrust;
  EXPECT_NEAR(T_tail * 6.0, Q, 2e-3 * Q);
  // The tail-rotor thrust is a side force the main rotor balances by a small roll (Y = 0).
  EXPECT_NEAR(std::sin(t.state(6)) * W, -T_tail, 0.02 * T_tail);
}

}  // namespace
}  // namespace ase

namespace ase {
namespace {

TEST(FreeFlightTrim, LevelFlightAndClimbMeetTheFlightPathAndEquilibrium) {
  FlightVehicle v = test::test_helicopter();
  v.rotors[0].rotor.profile_drag = 0.01;  // the only drag: the main rotor's profile drag
  const FreeFlightModel m(v);
  FlightTrimSpec s;
  s.pilot_start << 0.15, 0, 0, 0.1;
  s.condition.speed = 30;
  const FlightTrim level = trim_free_flight(m, s);
  ASSERT_TRUE(level.converged) << level.message;
  const double W = m.vehicle().airframe.mass * m.vehicle().gravity;
  EXPECT_LT(level.residual.head<3>().norm(), 1e-6 * W);
  // Nose down to pull forward against the main rotor's drag (no airframe drag here).
  EXPECT_LT(level.state(7), 0);
  // The body velocity is horizontal in earth axes: the climb rate is zero.
  const FlightState& x = level.state;
  auto climb = [](const FlightState& z) {
    const double c = std::cos(z(7));
    return z(0) * std::sin(z(7)) - z(1) * std::sin(z(6)) * c - z(2) * std::cos(z(6)) * c;
  };
  EXPECT_NEAR(climb(x), 0, 1e-9);
  EXPECT_NEAR(x.head<3>().norm(), 30, 1e-9);
  s.condition.flight_path_angle = 0.1;
  s.pilot_start = level.pilot;
  s.pitch_start = level.state(7);
  s.roll_start = level.state(6);
  const FlightTrim up = trim_free_flight(m, s);
  ASSERT_TRUE(up.converged) << up.message;
  EXPECT_NEAR(climb(up.state), 30 * std::sin(0.1), 1e-9);
  // Climbing takes more power: more main-rotor torque and collective.
  EXPECT_GT(up.loads.rotors[0].torque, level.loads.rotors[0].torque);
  EXPECT_GT(up.pilot(0), level.pilot(0));
}

TEST(FreeFlightTrim, CoordinatedTurnBanksToTheCentripetalAcceleration) {
  // A level turn at V = 30 m/s, Omega = 0.1 rad/s with zero sideslip: the rotor force, nearly
  // along the body's -z, must supply the weight and m V Omega toward the turn's centre, so the
  // bank angle is atan(V Omega / g) (plus the level-flight roll that balances the tail rotor).
  const FreeFlightModel m(test::test_helicopter());
  FlightTrimSpec s;
  s.pilot_start << 0.15, 0, 0, 0.1;
  s.condition.speed = 30;
  const FlightTrim level = trim_free_flight(m, s);
  ASSERT_TRUE(level.converged) << level.message;
  s.condition.turn_rate = 0.1;
  s.pilot_start = level.pilot;
  s.pitch_start = level.state(7);
  s.roll_start = level.state(6) + 0.3;
  const FlightTrim turn = trim_free_flight(m, s);
  ASSERT_TRUE(turn.converged) << turn.message;
  const double g = m.vehicle().gravity, bank = std::atan(30 * 0.1 / g);
  EXPECT_NEAR(turn.state(6) - level.state(6), bank, 0.03);
  // The body rates are the turn rate about the vertical; a right turn yaws right.
  const double th = turn.state(7), ph = turn.state(6);
  EXPECT_NEAR(turn.state(5), 0.1 * std::cos(ph) * std::cos(th), 1e-12);
  EXPECT_GT(turn.state(5), 0);
  // Steady: all accelerations vanish (the residual includes omega x V and omega x I omega).
  const FlightState d = rigid_body_rates(m.vehicle().airframe, g, turn.state, turn.loads.total);
  EXPECT_LT(d.head<6>().norm(), 1e-5);
}

TEST(FreeFlightTrim, NonConvergenceNamesTheResidual) {
  const FreeFlightModel m(test::test_helicopter());
  FlightTrimSpec s;
  s.pilot_start << 0.15, 0, 0, 0.1;
  s.max_iterations = 1;
  const FlightTrim t = trim_free_flight(m, s);
  ASSERT_FALSE(t.converged);
  EXPECT_NE(t.message.find("did not converge in 1 iterations: residual "), std::string::npos)
      << t.message;
  EXPECT_NE(t.message.find(" remains ("), std::string::npos) << t.message;
}

}  // namespace
}  // namespace ase
