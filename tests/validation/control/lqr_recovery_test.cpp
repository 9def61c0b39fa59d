// Validation of the tuning solvers against the LQR solution (Kalman 1960; Levine & Athans,
// IEEE TAC 15(1), 1970, eq. 14: the optimal full-state gain of the trace-form LQ cost is the
// LQR gain for any positive definite initial covariance), and agreement of both solver families.
#include "asekit/control/tuning_solvers.hpp"
#include "asekit/core/error.hpp"

#include <gtest/gtest.h>

namespace {

using namespace ase;

struct Plant {
  Eigen::MatrixXd A, B, Q, R;
};

// Unstable 3-state plant with 2 inputs.
Plant plant3() {
  Plant p;
  p.A.resize(3, 3);
  p.A << 0, 1, 0, 2, -0.5, 1, 0, 0, -1;
  p.B.resize(3, 2);
  p.B << 0, 0, 1, 0, 0.3, 1;
  p.Q = Eigen::Vector3d(1, 0.5, 2).asDiagonal();
  p.R = Eigen::Vector2d(0.4, 1.0).asDiagonal();
  return p;
}

TuningProblem lq_problem(const Plant& p, const Eigen::MatrixXd& K0) {
  TuningProblem pb;
  pb.plants.push_back(lq_plant(p.A, p.B, p.Q, p.R, Eigen::MatrixXd::Identity(3, 3)));
  pb.gain = StructuredGain::full(K0);
  return pb;
}

Eigen::MatrixXd stabilizing_start() {
  Eigen::MatrixXd K(2, 3);
  K << -6, -3, 0, 0, 0, -1;
  return K;
}

TEST(LqrRecovery, IpoptConvergesToLqrGain) {
  const Plant p = plant3();
  const Eigen::MatrixXd Klqr = lqr_gain(p.A, p.B, p.Q, p.R);
  const auto pb = lq_problem(p, stabilizing_start());
  ASSERT_TRUE(evaluate(pb, pb.gain.parameters(), false).stable);
  SolverOptions o;
  o.tolerance = 1e-12;
  const auto r = solve(pb, o);
  EXPECT_TRUE(r.success) << r.status;
  EXPECT_LT((r.gain - Klqr).cwiseAbs().maxCoeff(), 1e-6) << r.gain << "\n" << Klqr;
  EXPECT_GT(r.gradient_evaluations, 0);
}

TEST(LqrRecovery, UnstableStartSaysSoAndOffersLqr) {
  const auto pb = lq_problem(plant3(), Eigen::MatrixXd::Zero(2, 3));
  try {
    solve(pb);
    FAIL() << "expected NumericalError";
  } catch (const ase::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("unstable"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("LQR"), std::string::npos);
  }
}

// Structured (masked) gain: both families must find the same optimum of the same smooth problem.
TEST(SolverAgreement, IpoptAndNloptReachTheSameStructuredOptimum) {
  Plant p = plant3();
  auto pb = lq_problem(p, stabilizing_start());
  pb.gain.free(1, 0) = false;  // structure: input 2 does not read state 1
  pb.gain.value(1, 0) = 0;
  SolverOptions ip;
  ip.tolerance = 1e-12;
  const auto ri = solve(pb, ip);
  ASSERT_TRUE(ri.success) << ri.status;
  EXPECT_EQ(ri.gain(1, 0), 0.0);
  for (SolverKind kind : {SolverKind::cobyla, SolverKind::bobyqa}) {
    SolverOptions nl;
    nl.kind = kind;
    nl.tolerance = 1e-12;
    nl.max_iterations = 5000;
    const auto rn = solve(pb, nl);
    EXPECT_TRUE(rn.success) << rn.status;
    EXPECT_NEAR(rn.objective, ri.objective, 1e-7 * ri.objective) << rn.status;
    EXPECT_LT((rn.gain - ri.gain).cwiseAbs().maxCoeff(), 1e-3) << rn.status;
    // Derivative-free methods need more objective evaluations than Ipopt with gradients.
    EXPECT_GT(rn.evaluations, ri.evaluations) << rn.status;
  }
}

// A damping requirement the LQR gain violates becomes active and is met at the optimum.
TEST(DampingConstraint, ActiveAtOptimumForBothFamilies) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, -1, -0.02;  // lightly damped oscillator, omega = 1 rad/s
  B << 0, 1;
  TuningProblem pb;
  pb.plants.push_back(lq_plant(A, B, Eigen::Matrix2d::Identity() * 0.01,
                               Eigen::MatrixXd::Identity(1, 1), Eigen::Matrix2d::Identity()));
  pb.plants.front().name = "osc";
  Eigen::MatrixXd K0(1, 2);
  K0 << 0, -1.2;
  pb.gain = StructuredGain::full(K0);
  DampingRequirement req;
  req.zeta_min = 0.5;
  req.use_alpha = false;
  req.omega_min = 0.01;
  req.rho = 200;
  pb.damping = req;
  // The unconstrained optimum (LQR) is less damped than required, so the constraint binds.
  ASSERT_LT(
      evaluate_damping(
          pb.plants[0],
          lqr_gain(A, B, Eigen::Matrix2d::Identity() * 0.01, Eigen::MatrixXd::Identity(1, 1)), req)
          .min_zeta,
      0.45);
  const auto ri = solve(pb);
  ASSERT_TRUE(ri.success) << ri.status;
  const auto d = evaluate_damping(pb.plants[0], ri.gain, req);
  EXPECT_NEAR(ri.constraints(0), 0.0, 1e-5);  // active (interior point stops just inside)
  EXPECT_GE(d.min_zeta, 0.5 - 1e-6);
  EXPECT_LE(d.min_zeta, 0.5 + std::log(2.0) / req.rho + 1e-6);
  SolverOptions nl;
  nl.kind = SolverKind::multistart;
  nl.starts = 4;
  nl.tolerance = 1e-10;
  nl.max_iterations = 3000;
  const auto rn = solve(pb, nl);
  EXPECT_TRUE(rn.success) << rn.status;
  EXPECT_NEAR(rn.objective, ri.objective, 1e-5 * ri.objective) << rn.status;
}

}  // namespace
