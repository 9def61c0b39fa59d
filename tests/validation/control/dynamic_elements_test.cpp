// Dynamic controller elements tuned by both solver families (issue 9 validation: "both solver
// families reach the same optimum on a smooth problem"): a lightly damped two-mass chain with
// force noise on mass 2, collocated displacement feedback through a lead-lag and a washout on
// the velocity of mass 1, H2 cost
// of the displacement plus effort over two plants. Ipopt (exact gradients through the
// augmented plant) and COBYLA (no gradients) must agree on the optimum; Ipopt uses fewer
// evaluations.
#include "asekit/control/tuning_solvers.hpp"

#include <gtest/gtest.h>

namespace {

using namespace ase;

H2Plant chain(double k, const std::string& name) {
  H2Plant p;
  p.name = name;
  p.A.resize(4, 4);
  p.A << 0, 0, 1, 0, 0, 0, 0, 1, -2 * k, k, -0.02, 0, k, -k, 0, -0.02;
  p.B = Eigen::Vector4d(0, 0, 1, 0);
  p.C.resize(2, 4);
  p.C << 1, 0, 0, 0, 0, 0, 1, 0;  // displacement and velocity of mass 1 (collocated)
  p.G = Eigen::Vector4d(0, 0, 0, 1);
  p.W = Eigen::MatrixXd::Identity(1, 1);
  p.Cz.resize(2, 4);
  p.Cz << 0, 1, 0, 0, 0, 0, 0, 0;
  p.Dz = Eigen::Vector2d(0, 1);
  p.Wz = Eigen::Vector2d(1, 0.1).asDiagonal();
  return p;
}

TuningProblem problem() {
  TuningProblem pb;
  pb.plants = {chain(1.0, "soft"), chain(1.5, "stiff")};
  pb.gain = StructuredGain::full(Eigen::MatrixXd::Zero(1, 2));
  pb.gain.free.setConstant(false);  // the elements carry the whole law
  pb.elements.push_back(
      ControllerElement::siso("lead", ElementKind::lead_lag, 0, 0, Eigen::Vector3d(-0.2, 1, 0.3)));
  pb.elements.back().lower(1) = pb.elements.back().lower(2) = 0.05;
  pb.elements.back().upper(1) = pb.elements.back().upper(2) = 5;
  pb.elements.push_back(
      ControllerElement::siso("wash", ElementKind::washout, 1, 0, Eigen::Vector2d(-0.2, 2)));
  pb.elements.back().lower(1) = 0.1;
  pb.elements.back().upper(1) = 10;
  for (auto& e : pb.elements) {
    e.lower(0) = -5;
    e.upper(0) = 5;
  }
  return pb;
}

TEST(DynamicElements, IpoptAndCobylaReachTheSameOptimum) {
  const auto pb = problem();
  SolverOptions oi;
  oi.tolerance = 1e-10;
  const auto ri = solve(pb, oi);
  ASSERT_TRUE(ri.success) << ri.status;
  SolverOptions on;
  on.kind = SolverKind::cobyla;
  on.tolerance = 1e-12;
  on.max_iterations = 6000;
  const auto rn = solve(pb, on);
  const double start = evaluate(pb, pb.parameters(), false).objective;
  EXPECT_LT(ri.objective, 0.9 * start);
  EXPECT_NEAR(rn.objective, ri.objective, 1e-5 * ri.objective) << rn.status;
  EXPECT_LT((rn.parameters - ri.parameters).cwiseAbs().maxCoeff(), 1e-2)
      << ri.parameters.transpose() << "\n"
      << rn.parameters.transpose();
  EXPECT_LT(ri.evaluations, rn.evaluations);
  // The optimum is stationary: the exact gradient vanishes on the free (inactive-bound) entries.
  const auto e = evaluate(pb, ri.parameters, true);
  for (Eigen::Index i = 0; i < e.gradient.size(); ++i) {
    const double lo = pb.lower_bounds()(i), up = pb.upper_bounds()(i), x = ri.parameters(i);
    if (x > lo + 1e-6 && x < up - 1e-6) {
      EXPECT_NEAR(e.gradient(i), 0.0, 1e-5) << i;
    }
  }
}

}  // namespace
