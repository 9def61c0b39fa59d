// An infeasible damping requirement (no gain within the bounds meets it) ends as infeasible with
// the constraint named and stops early (the violation stalls), for Ipopt and the COBYLA
// multistart; before, the multistart ran all 8 x 3000 evaluations and said "8/8 runs converged".
#include <gtest/gtest.h>

#include "asekit/control/tuning_solvers.hpp"
#include "oscillator_plant.hpp"

namespace {

using namespace ase;

TuningProblem unreachable_damping() {
  TuningProblem pb;
  pb.plants = {ase::test::one_mode_oscillator(1.0, "slow")};
  Eigen::MatrixXd K(1, 2);
  K << -0.4, -0.6;
  pb.gain = StructuredGain::full(K);
  pb.gain.lower = Eigen::MatrixXd::Constant(1, 2, -0.7);  // damping at most ~0.35 in the box
  pb.gain.upper = Eigen::MatrixXd::Constant(1, 2, -0.3);
  DampingRequirement d;
  d.zeta_min = 0.95;
  d.use_alpha = false;
  d.rho = 10;
  pb.damping = d;
  return pb;
}

TEST(TuningInfeasible, NamedAndStoppedEarly) {
  for (const SolverKind kind : {SolverKind::ipopt, SolverKind::multistart}) {
    SolverOptions o;
    o.kind = kind;
    o.max_iterations = 3000;
    const TuningResult r = solve(unreachable_damping(), o);
    EXPECT_FALSE(r.success) << r.status;
    EXPECT_TRUE(r.infeasible) << r.status;
    if (kind == SolverKind::multistart) {
      EXPECT_TRUE(r.stalled) << r.status;
    }
    EXPECT_EQ(r.violated_constraint, "slow: damping");
    EXPECT_GT(r.violation, kFeasibilityTolerance);
    EXPECT_EQ(r.violation, r.constraints.maxCoeff());
    EXPECT_NE(r.status.find("infeasible: constraint 'slow: damping'"), std::string::npos)
        << r.status;
    EXPECT_LT(r.evaluations, 3000) << r.status;
  }
}

}  // namespace
