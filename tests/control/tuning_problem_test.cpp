// Gradients of the aggregated multi-plant objective (sum and smooth max) and of the per-plant
// damping constraints of a structured gain, against central finite differences.
#include "asekit/control/tuning_problem.hpp"
#include "asekit/core/error.hpp"

#include <gtest/gtest.h>

#include "oscillator_plant.hpp"

namespace {

using namespace ase;

H2Plant oscillator(double stiffness, const std::string& name) {
  return ase::test::one_mode_oscillator(stiffness, name);
}

TuningProblem two_plants(Aggregate agg) {
  TuningProblem pb;
  pb.plants = {oscillator(1.0, "slow"), oscillator(3.0, "fast")};
  pb.weights = {1.0, 2.0};
  pb.aggregate = agg;
  pb.max_rho = 5;
  Eigen::MatrixXd K(1, 2);
  K << -0.4, -0.6;
  pb.gain = StructuredGain::full(K);
  DampingRequirement d;
  d.zeta_min = 0.3;
  d.alpha = 0.1;
  d.rho = 10;
  pb.damping = d;
  return pb;
}

void check_gradients(const TuningProblem& pb) {
  const Eigen::VectorXd p = pb.gain.parameters();
  const auto e = evaluate(pb, p, true, 2.0);
  ASSERT_TRUE(e.stable);
  ASSERT_EQ(e.constraints.size(), 2);
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    Eigen::VectorXd pp = p, pm = p;
    pp(i) += h;
    pm(i) -= h;
    const auto ep = evaluate(pb, pp, false, 2.0), em = evaluate(pb, pm, false, 2.0);
    EXPECT_NEAR(e.gradient(i), (ep.objective - em.objective) / (2 * h), 1e-7);
    for (int c = 0; c < 2; ++c)
      EXPECT_NEAR(e.jacobian(c, i), (ep.constraints(c) - em.constraints(c)) / (2 * h), 1e-7);
  }
}

TEST(TuningProblem, SumGradientsMatchFiniteDifferences) {
  check_gradients(two_plants(Aggregate::sum));
}
TEST(TuningProblem, SmoothMaxGradientsMatchFiniteDifferences) {
  check_gradients(two_plants(Aggregate::smooth_max));
}

TEST(TuningProblem, SmoothMaxBoundsTheMax) {
  const auto pb = two_plants(Aggregate::smooth_max);
  const auto e = evaluate(pb, pb.gain.parameters(), false);
  const double m = std::max(e.plant_costs[0], 2.0 * e.plant_costs[1]);
  EXPECT_GE(e.objective, m);
  EXPECT_LE(e.objective, m + std::log(2.0) / pb.max_rho + 1e-12);
}

TEST(TuningProblem, InconsistentPlantIsRejected) {
  auto pb = two_plants(Aggregate::sum);
  pb.plants[1].B = Eigen::MatrixXd::Zero(2, 2);
  pb.plants[1].Dz = Eigen::MatrixXd::Zero(2, 2);
  EXPECT_THROW(pb.check(), ase::DimensionError);
}

}  // namespace
