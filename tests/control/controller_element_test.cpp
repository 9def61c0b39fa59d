// Fixed-structure dynamic controller elements: each realization against its transfer function,
// the augmented-plant closed loop against core/interconnect dynamic_feedback, and the exact
// gradients of the H2 objective, damping and RMS constraints w.r.t. element parameters against
// central finite differences.
#include "asekit/control/tuning_problem.hpp"
#include "asekit/control/tuning_solvers.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/interconnect.hpp"
#include "oscillator_plant.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>

namespace {

using namespace ase;
using cd = std::complex<double>;

cd response(const Realization& r, cd s) {
  const auto n = r.A.rows();
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(n, n) - r.A.cast<cd>();
  if (n == 0) return r.D(0, 0);
  return (r.C.cast<cd>() * M.inverse() * r.B.cast<cd>())(0, 0) + r.D(0, 0);
}

TEST(ControllerElement, RealizationsMatchTransferFunctions) {
  const cd s(0.3, 2.0);
  auto tf = [&](ElementKind k, Eigen::VectorXd t) {
    return response(ControllerElement::siso("e", k, 0, 0, t).realize(t), s);
  };
  const double k = 1.7, T1 = 0.4, T2 = 0.09, tau = 1.3, w = 6.0, zz = 0.02, zp = 0.5;
  EXPECT_NEAR(std::abs(tf(ElementKind::gain, Eigen::VectorXd::Constant(1, k)) - k), 0, 1e-14);
  EXPECT_NEAR(std::abs(tf(ElementKind::lead_lag, Eigen::Vector3d(k, T1, T2)) -
                       k * (T1 * s + 1.0) / (T2 * s + 1.0)),
              0, 1e-12);
  EXPECT_NEAR(
      std::abs(tf(ElementKind::washout, Eigen::Vector2d(k, tau)) - k * tau * s / (tau * s + 1.0)),
      0, 1e-12);
  EXPECT_NEAR(std::abs(tf(ElementKind::first_order, Eigen::Vector2d(k, tau)) - k / (tau * s + 1.0)),
              0, 1e-12);
  EXPECT_NEAR(std::abs(tf(ElementKind::notch, Eigen::Vector3d(w, zz, zp)) -
                       (s * s + 2 * zz * w * s + w * w) / (s * s + 2 * zp * w * s + w * w)),
              0, 1e-12);
  EXPECT_NEAR(std::abs(tf(ElementKind::second_order, Eigen::Vector3d(k, w, zp)) -
                       k * w * w / (s * s + 2 * zp * w * s + w * w)),
              0, 1e-12);
}

TEST(ControllerElement, DerivativesMatchFiniteDifferences) {
  const std::vector<std::pair<ElementKind, Eigen::VectorXd>> cases = {
      {ElementKind::lead_lag, Eigen::Vector3d(1.7, 0.4, 0.09)},
      {ElementKind::washout, Eigen::Vector2d(-0.8, 1.3)},
      {ElementKind::first_order, Eigen::Vector2d(2.1, 0.7)},
      {ElementKind::notch, Eigen::Vector3d(6.0, 0.02, 0.5)},
      {ElementKind::second_order, Eigen::Vector3d(1.1, 4.0, 0.3)}};
  for (const auto& [kind, t] : cases) {
    const auto e = ControllerElement::siso("e", kind, 0, 0, t);
    const auto d = e.derivatives(t);
    for (Eigen::Index j = 0; j < t.size(); ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(t(j)));
      Eigen::VectorXd tp = t, tm = t;
      tp(j) += h;
      tm(j) -= h;
      const auto rp = e.realize(tp), rm = e.realize(tm);
      const auto& dj = d[static_cast<std::size_t>(j)];
      EXPECT_LT((dj.A - (rp.A - rm.A) / (2 * h)).norm(), 1e-6) << to_string(kind) << " " << j;
      EXPECT_LT((dj.C - (rp.C - rm.C) / (2 * h)).norm(), 1e-6) << to_string(kind) << " " << j;
      EXPECT_LT((dj.D - (rp.D - rm.D) / (2 * h)).norm(), 1e-6) << to_string(kind) << " " << j;
    }
  }
}

// The two-mode oscillator with RMS limits on the first displacement and on input 2.
H2Plant plant() {
  H2Plant p = test::two_mode_oscillator();
  p.Cr = Eigen::MatrixXd::Zero(2, 4);
  p.Cr(0, 0) = 1;
  p.Dr = Eigen::MatrixXd::Zero(2, 2);
  p.Dr(1, 1) = 1;
  p.rms_limits = Eigen::Vector2d(0.4, 0.2);
  p.rms_names = {"x1", "u2"};
  return p;
}

TuningProblem problem_with_elements() {
  TuningProblem pb;
  pb.plants = {plant()};
  Eigen::MatrixXd K(2, 3);
  K << -0.3, -0.5, 0.1, 0.2, -0.1, -0.4;
  pb.gain = StructuredGain::full(K);
  pb.gain.free(1, 2) = false;  // a fixed entry keeps its value
  pb.elements.push_back(
      ControllerElement::siso("ll", ElementKind::lead_lag, 0, 0, Eigen::Vector3d(-0.3, 0.5, 0.1)));
  pb.elements.push_back(
      ControllerElement::siso("wo", ElementKind::washout, 1, 1, Eigen::Vector2d(-0.2, 2.0)));
  pb.elements.push_back(
      ControllerElement::siso("nt", ElementKind::notch, 2, 1, Eigen::Vector3d(3.0, 0.05, 0.7)));
  pb.elements.push_back(ControllerElement::siso("so", ElementKind::second_order, 0, 1,
                                                Eigen::Vector3d(0.2, 5.0, 0.6)));
  pb.elements.push_back(
      ControllerElement::siso("g", ElementKind::gain, 2, 0, Eigen::VectorXd::Constant(1, 0.1)));
  Eigen::MatrixXd A(1, 1), B(1, 2), C(1, 1), D(1, 2);
  A << -2;
  B << 0.3, -0.1;
  C << 0.5;
  D << 0.05, 0;
  pb.elements.push_back(ControllerElement::state_space("ss", {1, 2}, {0}, A, B, C, D));
  pb.elements.back().free[0] = false;  // A fixed
  DampingRequirement d;
  d.zeta_min = 0.2;
  d.alpha = 0.05;
  d.rho = 10;
  pb.damping = d;
  return pb;
}

TEST(ControllerStructure, ClosedLoopEqualsInterconnectDynamicFeedback) {
  const auto pb = problem_with_elements();
  const auto ctrl = pb.controller();
  const Eigen::VectorXd p = pb.parameters();
  const H2Plant a = ctrl.augment(pb.plants[0]);
  EXPECT_EQ(a.A.rows(), 4 + 1 + 1 + 2 + 2 + 1);
  const Eigen::MatrixXd Acl = a.A + a.B * ctrl.augmented_gain(p) * a.C;
  const H2Plant& h = pb.plants[0];
  const ase::StateSpace plant_ss =
      ase::StateSpace::without_disturbances(h.A, h.B, h.C, Eigen::MatrixXd::Zero(3, 2), {}, {}, {});
  const ase::StateSpace c = controller_state_space(ctrl, p, {"y1", "y2", "y3"}, {"u1", "u2"});
  const ase::StateSpace cl = ase::dynamic_feedback(plant_ss, c);
  EXPECT_LT((cl.A() - Acl).norm(), 1e-12 * Acl.norm()) << cl.A() << "\n\n" << Acl;
}

TEST(ControllerStructure, GradientsMatchFiniteDifferences) {
  const auto pb = problem_with_elements();
  const Eigen::VectorXd p = pb.parameters();
  ASSERT_EQ(p.size(), 5 + 3 + 2 + 3 + 3 + 1 + 5);
  const auto e = evaluate(pb, p, true);
  ASSERT_TRUE(e.stable) << e.unstable_real;
  ASSERT_EQ(e.constraints.size(), 3);
  EXPECT_EQ(pb.constraint_names()[2], "osc: rms u2");
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(p(i)));
    Eigen::VectorXd pp = p, pm = p;
    pp(i) += h;
    pm(i) -= h;
    const auto ep = evaluate(pb, pp, false), em = evaluate(pb, pm, false);
    const double fd = (ep.objective - em.objective) / (2 * h);
    EXPECT_NEAR(e.gradient(i), fd, 1e-6 * std::max(1.0, std::abs(fd))) << "parameter " << i;
    for (int c = 0; c < 3; ++c) {
      const double fc = (ep.constraints(c) - em.constraints(c)) / (2 * h);
      EXPECT_NEAR(e.jacobian(c, i), fc, 1e-6 * std::max(1.0, std::abs(fc)))
          << "constraint " << c << " parameter " << i;
    }
  }
}

// Scalar plant x' = -x + u + w, z = x: a pure-gain element k is the static gain k, and the
// analytic cost is J = W / (2 (1 - k)) (variance of x' = (k - 1) x + w).
TEST(ControllerStructure, GainElementReproducesAnalyticScalarCost) {
  TuningProblem pb;
  H2Plant p;
  p.name = "scalar";
  p.A = -Eigen::MatrixXd::Identity(1, 1);
  p.B = p.C = p.G = p.Cz = Eigen::MatrixXd::Identity(1, 1);
  p.W = Eigen::MatrixXd::Constant(1, 1, 3.0);
  p.Dz = Eigen::MatrixXd::Zero(1, 1);
  p.Wz = Eigen::MatrixXd::Identity(1, 1);
  pb.plants = {p};
  pb.gain = StructuredGain::full(Eigen::MatrixXd::Zero(1, 1));
  pb.gain.free(0, 0) = false;
  pb.elements.push_back(
      ControllerElement::siso("k", ElementKind::gain, 0, 0, Eigen::VectorXd::Constant(1, -2.0)));
  const auto e = evaluate(pb, pb.parameters(), true);
  EXPECT_NEAR(e.objective, 3.0 / 6.0, 1e-12);
  EXPECT_NEAR(e.gradient(0), 3.0 / (2 * 9.0), 1e-12);  // d/dk W/(2(1-k)) = W/(2(1-k)^2)
}

TEST(ControllerStructure, BadElementIsAnInputError) {
  auto pb = problem_with_elements();
  pb.elements[0].inputs = {7};
  EXPECT_THROW(pb.check(), ase::InputError);
  EXPECT_THROW(element_kind_from_string("pid"), ase::InputError);
}

}  // namespace

namespace {

// Separation principle: the LQG closed loop has the eigenvalues of A + B K and of A - L C.
TEST(Lqg, ClosedLoopEigenvaluesAreRegulatorAndFilterEigenvalues) {
  Eigen::MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, -2, 0.1;  // unstable oscillator
  B << 0, 1;
  C << 1, 0;
  const auto r = ase::lqg_controller(
      A, B, C, Eigen::Matrix2d::Identity(), Eigen::MatrixXd::Identity(1, 1),
      Eigen::Matrix2d::Identity(), Eigen::MatrixXd::Constant(1, 1, 0.1));
  Eigen::MatrixXd Acl(4, 4);
  Acl << A, B * r.C, r.B * C, r.A;
  const Eigen::VectorXcd cl = Acl.eigenvalues();
  const Eigen::MatrixXd K = r.C, L = r.B;
  Eigen::VectorXcd expect(4);
  expect << Eigen::MatrixXd(A + B * K).eigenvalues(), Eigen::MatrixXd(A - L * C).eigenvalues();
  for (Eigen::Index i = 0; i < 4; ++i)
    EXPECT_LT((cl.array() - expect(i)).abs().minCoeff(), 1e-9) << expect(i);
  EXPECT_LT(cl.real().maxCoeff(), 0);
}

}  // namespace
