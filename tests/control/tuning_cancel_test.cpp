// A progress hook that throws Cancelled (core/cancellation.hpp) stops the tuning optimizer
// (Ipopt, NLopt COBYLA multistart) after that iteration and reaches the caller of solve(); a
// study rethrows it instead of recording a failed case.
#include <gtest/gtest.h>

#include "asekit/analysis/study.hpp"
#include "asekit/control/tuning_solvers.hpp"
#include "asekit/core/cancellation.hpp"
#include "oscillator_plant.hpp"

namespace {

using namespace ase;

TuningProblem oscillator_problem() {
  TuningProblem pb;
  pb.plants = {ase::test::one_mode_oscillator(1.0, "osc")};
  Eigen::MatrixXd K(1, 2);
  K << -0.4, -0.6;
  pb.gain = StructuredGain::full(K);
  return pb;
}

TEST(TuningCancel, ProgressHookStopsTheSolver) {
  for (const SolverKind kind : {SolverKind::ipopt, SolverKind::multistart}) {
    SolverOptions o;
    o.kind = kind;
    o.max_iterations = 3000;
    int calls = 0;
    o.progress = [&](int, double) {
      if (++calls == 3) throw Cancelled();
    };
    EXPECT_THROW(solve(oscillator_problem(), o), Cancelled);
    EXPECT_EQ(calls, 3);  // no further iteration reported it: the optimizer stopped
    o.progress = {};
    EXPECT_TRUE(solve(oscillator_problem(), o).success);  // without the hook it converges
  }
}

TEST(TuningCancel, StudyRethrowsCancelledButRecordsOtherErrors) {
  const auto errors = run_study_cases(
      3,
      [](std::size_t i) {
        if (i == 1) throw InputError("bad case");
      },
      1);
  EXPECT_EQ(errors[1], "bad case");
  EXPECT_THROW(run_study_cases(
                   3,
                   [](std::size_t i) {
                     if (i == 1) throw Cancelled();
                   },
                   1),
               Cancelled);
  int after = 0;
  EXPECT_THROW(run_study_cases(
                   5, [](std::size_t) {}, 1,
                   [&](int done, int) {
                     if (done == 2) throw Cancelled();
                     ++after;
                   }),
               Cancelled);
  EXPECT_EQ(after, 1);  // no case after the cancelling hook
}

}  // namespace
