#include "asekit/rotor/rotor_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "asekit/core/error.hpp"
#include "asekit/core/linearize.hpp"
#include "asekit/periodic/mbc.hpp"
#include "rotor_fixtures.hpp"

namespace ase {
namespace {

// The forward-flight flap-lag rotor on the anisotropic hub, with a flap damper as well: every
// DOF, damper and coupling of the rigid-blade model is active.
RotorParameters coupled_rotor() {
  RotorParameters p = test::on_anisotropic_hub(test::forward_flight_flap_lag_rotor());
  p.flap_damper = 50.0;
  return p;
}

// A state away from the trim (every DOF and rate displaced) and all three pitch controls set.
Vector displaced_state(int n) {
  Vector x(n);
  for (int i = 0; i < n; ++i) x(i) = 0.02 * std::sin(1.3 * i + 0.4);
  return x;
}
Vector pitched_controls() { return (Vector(3) << 0.12, 0.02, -0.03).finished(); }

TEST(RotorModel, SignalsAreTaggedForMbc) {
  RotorModel m(coupled_rotor());
  ASSERT_EQ(m.num_dofs(), 10);
  ASSERT_EQ(m.num_states(), 20);
  EXPECT_EQ(m.states()[2].name, "beta_3");
  EXPECT_EQ(m.states()[2].frame, Frame::rotating);
  EXPECT_EQ(m.states()[2].blade, 3);
  EXPECT_EQ(m.states()[2].kind, StateKind::displacement);
  EXPECT_EQ(m.states()[5].name, "zeta_2");
  EXPECT_EQ(m.states()[8].name, "hub_x");
  EXPECT_EQ(m.states()[8].frame, Frame::fixed);
  EXPECT_EQ(m.states()[12].name, "beta_3_dot");
  EXPECT_EQ(m.states()[12].kind, StateKind::rate);
  EXPECT_EQ(m.states()[12].derivative_order, 2);
}

// The issue asks that AD and finite-difference Jacobians agree to 1e-6 relative.
TEST(RotorModel, AutoDiffAndFiniteDifferenceJacobiansAgree) {
  RotorModel m(coupled_rotor());
  const Vector x = displaced_state(20);
  const Vector u = pitched_controls();
  Vector w(3);
  w << 1.0, -0.5, 2.0;
  const double t = 0.037;
  Jacobians ad, fd;
  ASSERT_TRUE(m.exact_jacobians(t, x, u, w, &ad));
  fd = finite_difference_jacobians(m, t, x, u, w);
  test::expect_jacobians_agree(ad, fd, 1e-6);
}

// The load outputs agree with one another at an arbitrary state of the coupled rotor: the
// rotating-frame root forces of the blades, turned to hub axes by psi_b, sum to hub_force_x/y;
// the fixed-frame flap coordinates are the multiblade sums of the flap states; the wind-axis
// lift and propulsive force are the hub forces turned by the shaft angle; lag_moment_b is the lag
// hinge spring and damper moment.
TEST(RotorModel, LoadOutputsAreConsistent) {
  RotorParameters p = coupled_rotor();
  p.shaft_angle = 0.07;
  RotorModel m(p);
  const int N = p.num_blades;
  const Vector x = displaced_state(20);
  const Vector u = pitched_controls();
  Vector y;
  const double t = 0.037;
  m.evaluate(t, x, u, Vector::Zero(3), nullptr, &y);
  auto out = [&](const std::string& name) {
    return y(require_signal(m.outputs(), name, "output"));
  };
  double fx = 0, fy = 0, b0 = 0, b1c = 0, b1s = 0;
  for (int b = 1; b <= N; ++b) {
    const double psi = p.rotor_speed * t + 2 * std::numbers::pi * (b - 1) / N;
    const std::string k = std::to_string(b);
    const double radial = out("root_radial_force_" + k), inplane = out("root_inplane_shear_" + k);
    fx += radial * std::cos(psi) + inplane * std::sin(psi);
    fy += radial * std::sin(psi) - inplane * std::cos(psi);
    const double beta = x(b - 1);
    b0 += beta / N;
    b1c += 2.0 * beta * std::cos(psi) / N;
    b1s += 2.0 * beta * std::sin(psi) / N;
    const double zeta = x(N + b - 1), zeta_d = x(10 + N + b - 1);
    EXPECT_NEAR(out("lag_moment_" + k), p.lag_spring * zeta + p.lag_damper * zeta_d, 1e-9);
    EXPECT_GT(radial, 0.0);  // centrifugal
  }
  const double scale = std::abs(out("thrust")) + 1.0;
  EXPECT_NEAR(out("hub_force_x"), fx, 1e-10 * scale);
  EXPECT_NEAR(out("hub_force_y"), fy, 1e-10 * scale);
  EXPECT_NEAR(out("beta_0"), b0, 1e-15);
  EXPECT_NEAR(out("beta_1c"), b1c, 1e-15);
  EXPECT_NEAR(out("beta_1s"), b1s, 1e-15);
  double fz = 0;
  for (int b = 1; b <= N; ++b) fz += out("root_vertical_shear_" + std::to_string(b));
  const double ca = std::cos(p.shaft_angle), sa = std::sin(p.shaft_angle);
  EXPECT_NEAR(out("lift"), fz * ca + out("hub_force_x") * sa, 1e-10 * scale);
  EXPECT_NEAR(out("propulsive_force"), fz * sa - out("hub_force_x") * ca, 1e-10 * scale);
  EXPECT_EQ(out("inflow_ratio"), p.inflow_ratio);
}

// Finite-difference steps per variable (the issue's "a step per variable, user-set, with a
// sensible default"): an entry of 0 takes the relative default, a given step changes only its
// own column, and a negative step is an error.
TEST(RotorModel, FiniteDifferenceStepsPerVariable) {
  RotorModel m(coupled_rotor());
  const Vector x = displaced_state(20);
  const Vector u = pitched_controls();
  const Vector w = Vector::Zero(3);
  LinearizationOptions o;
  const Jacobians base = finite_difference_jacobians(m, 0.01, x, u, w, o);
  o.steps.assign(26, 0.0);
  const Jacobians zeros = finite_difference_jacobians(m, 0.01, x, u, w, o);
  EXPECT_EQ(zeros.A, base.A);
  EXPECT_EQ(zeros.D, base.D);
  o.steps[20] = 0.05;  // theta0: a coarse step
  const Jacobians coarse = finite_difference_jacobians(m, 0.01, x, u, w, o);
  EXPECT_EQ(coarse.A, base.A);  // the state columns are untouched
  EXPECT_EQ(coarse.B.rightCols(2), base.B.rightCols(2));
  // The theta0 column is the central difference with exactly that step.
  Vector up = u, um = u, fp, fm;
  up(0) += 0.05;
  um(0) -= 0.05;
  m.evaluate(0.01, x, up, w, &fp, nullptr);
  m.evaluate(0.01, x, um, w, &fm, nullptr);
  const Vector expected = (fp - fm) / (up(0) - um(0));
  EXPECT_LT((coarse.B.col(0) - expected).norm(), 1e-12 * expected.norm());
  EXPECT_GT((coarse.B.col(0) - base.B.col(0)).norm(), 0.0);
  o.steps[20] = -1e-6;
  EXPECT_THROW(finite_difference_jacobians(m, 0.01, x, u, w, o), InputError);
}

// Individual blade pitch: blade pitches pitch_b = theta0 + theta1c cos psi_b + theta1s sin psi_b
// give the swashplate's motion and loads exactly; the linearization's pitch_b columns combine
// into the swashplate columns; and after MBC the collective and cyclic individual-pitch inputs
// are the swashplate inputs (same columns of B).
TEST(RotorModel, IndividualPitchIsTheSwashplateBladeByBlade) {
  RotorParameters p = coupled_rotor();
  p.individual_pitch = true;
  RotorModel m(p);
  const int N = p.num_blades;
  ASSERT_EQ(m.num_inputs(), 3 + N);
  EXPECT_EQ(m.inputs()[3].name, "pitch_1");
  EXPECT_EQ(m.inputs()[3].frame, Frame::rotating);
  EXPECT_EQ(m.inputs()[3 + N - 1].blade, N);
  const Vector x = displaced_state(20);
  const double t = 0.037, th0 = 0.12, th1c = 0.02, th1s = -0.03;
  Vector swash = Vector::Zero(3 + N), blade = Vector::Zero(3 + N);
  swash << th0, th1c, th1s, Vector::Zero(N);
  for (int b = 0; b < N; ++b) {
    const double psi = p.rotor_speed * t + 2 * std::numbers::pi * b / N;
    blade(3 + b) = th0 + th1c * std::cos(psi) + th1s * std::sin(psi);
  }
  Vector f1, y1, f2, y2;
  m.evaluate(t, x, swash, Vector::Zero(3), &f1, &y1);
  m.evaluate(t, x, blade, Vector::Zero(3), &f2, &y2);
  EXPECT_LT((f1 - f2).norm(), 1e-12 * f1.norm());
  EXPECT_LT((y1 - y2).norm(), 1e-12 * y1.norm());

  Jacobians ad;
  ASSERT_TRUE(m.exact_jacobians(t, x, swash, Vector::Zero(3), &ad));
  test::expect_jacobians_agree(ad, finite_difference_jacobians(m, t, x, swash, Vector::Zero(3)),
                               1e-6);
  Vector sum = Vector::Zero(20), cos_sum = Vector::Zero(20);
  for (int b = 0; b < N; ++b) {
    const double psi = p.rotor_speed * t + 2 * std::numbers::pi * b / N;
    sum += ad.B.col(3 + b);
    cos_sum += std::cos(psi) * ad.B.col(3 + b);
  }
  EXPECT_LT((sum - ad.B.col(0)).norm(), 1e-12 * ad.B.col(0).norm());
  EXPECT_LT((cos_sum - ad.B.col(1)).norm(), 1e-12 * ad.B.col(1).norm());

  // After MBC at 8 azimuths (states on the orbit-free point x, enough for the identity).
  std::vector<Vector> orbit(8, x);
  const PeriodicStateSpace rotating = linearize_periodic(m, orbit, swash, Vector::Zero(3));
  const PeriodicStateSpace fixed = mbc(rotating);
  const SignalList& in = fixed.reference().inputs();
  const int collective = require_signal(in, "pitch.collective", "input");
  const int cyclic_cos = require_signal(in, "pitch.cos1", "input");
  for (int k = 0; k < fixed.num_samples(); ++k) {
    const Matrix& B = fixed.sample(k).B();
    EXPECT_LT((B.col(collective) - B.col(0)).norm(), 1e-10 * B.col(0).norm()) << k;
    EXPECT_LT((B.col(cyclic_cos) - B.col(1)).norm(), 1e-10 * B.col(1).norm()) << k;
  }
}

// CAMRAD's second-order matrices (A2, A1, A0) give the same first-order model as the direct
// linearization when the point has zero acceleration terms consistent with the residual.
TEST(RotorModel, SecondOrderLinearizationMatchesFirstOrder) {
  RotorModel m(coupled_rotor());
  const int n = m.num_dofs();
  Vector q = Vector::Zero(n), qd = Vector::Zero(n);
  for (int i = 0; i < n; ++i) {
    q(i) = 0.01 * std::cos(0.7 * i);
    qd(i) = 0.05 * std::sin(0.9 * i);
  }
  Vector u(3);
  u << 0.1, 0.0, 0.01;
  const Vector w = Vector::Zero(3);
  Vector x(2 * n);
  x << q, qd;
  Vector xdot;
  m.evaluate(0.01, x, u, w, &xdot, nullptr);
  const Vector qdd = xdot.tail(n);
  const SecondOrderModel so = m.second_order_linearization(0.01, q, qd, qdd, u, w);
  // A2 dq'' + A1 dq' + A0 dq = F du: solve for dq'' and compare with the first-order Jacobian.
  Jacobians J;
  ASSERT_TRUE(m.exact_jacobians(0.01, x, u, w, &J));
  const Matrix Minv = so.M.inverse();
  const Matrix A21 = -Minv * so.K, A22 = -Minv * so.Cd;
  EXPECT_LT((J.A.bottomLeftCorner(n, n) - A21).norm(), 1e-9 * std::max(1.0, A21.norm()));
  EXPECT_LT((J.A.bottomRightCorner(n, n) - A22).norm(), 1e-9 * std::max(1.0, A22.norm()));
  EXPECT_LT((J.B.bottomRows(n) - Minv * so.F).norm(), 1e-9 * std::max(1.0, J.B.norm()));
  EXPECT_LT((J.G.bottomRows(n) - Minv * so.Fw).norm(), 1e-9 * std::max(1.0, J.G.norm()));
}

TEST(RotorModel, BadParametersAreNamed) {
  RotorParameters p = coupled_rotor();
  p.hinge_offset = -0.1;
  try {
    RotorModel m(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hinge_offset = -0.1"), std::string::npos) << e.what();
  }
  p = coupled_rotor();
  p.rotor_speed = -3;
  EXPECT_THROW(RotorModel{p}, InputError);
}

}  // namespace
}  // namespace ase
