// Model reduction whose result overflows: residualizing a state with a tiny (well-conditioned,
// 1 x 1) A22 = -1e-300 and large couplings gives Ar = A11 - A12 A22^-1 A21 beyond the double
// range. The reduction stops with NumericalError naming the step instead of the InputError
// "A(1,1) is Inf" of a model built from it (docs/reliability.md).
#include <gtest/gtest.h>

#include <string>

#include "asekit/core/error.hpp"
#include "asekit/reduce/residualize.hpp"

namespace ase {
namespace {

StateSpace coupled(double coupling) {
  Matrix A(2, 2), B(2, 1), C(1, 2);
  A << -1.0, coupling, coupling, -1e-300;
  B << 1.0, 0.0;
  C << 1.0, 0.0;
  SignalList x(2);
  x[0].name = "slow";
  x[1].name = "fast";
  return StateSpace(A, B, Matrix(), C, Matrix(), Matrix(), x, {}, {}, {});
}

TEST(NonFiniteReduction, OverflowingResidualizationIsANumericalError) {
  try {
    const ReductionResult r = residualize_states(coupled(1e200), "fast");
    FAIL() << "no exception; Ar = " << r.model.A()(0, 0);
  } catch (const InputError& e) {
    FAIL() << "the model is finite: " << e.what();
  } catch (const NumericalError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("model reduction: the reduced model: A(1,1) is Inf"), std::string::npos)
        << msg;
  }
  // In range (c = 1e-150): Ar = -1 - c (c / -1e-300) = -1 + 1 = 0.
  const ReductionResult r = residualize_states(coupled(1e-150), "fast");
  EXPECT_NEAR(r.model.A()(0, 0), 0.0, 1e-12);
}

}  // namespace
}  // namespace ase
