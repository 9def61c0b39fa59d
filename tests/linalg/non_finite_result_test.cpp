// Overflow inside a Lyapunov or Riccati solve: SLICOT returns scale * X finite, X itself is
// not representable. The solve stops with NumericalError naming the step instead of returning
// an X of Inf that would reach an output file (docs/reliability.md).
#include <gtest/gtest.h>

#include <string>

#include "asekit/core/error.hpp"
#include "asekit/linalg/lyapunov.hpp"
#include "asekit/linalg/riccati.hpp"

namespace ase {
namespace {

// a x + x a = -q for a scalar: x = q / (2 |a|) = 1e300 / 2e-300 overflows.
TEST(NonFiniteResult, LyapunovOverflowIsANumericalErrorNamingTheStep) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Constant(1, 1, -1e-300);
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Constant(1, 1, 1e300);
  try {
    const auto r = solve_lyapunov(A, Q);
    FAIL() << "no exception; X = " << r.X(0, 0);
  } catch (const InputError& e) {
    FAIL() << "input was finite: " << e.what();
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("Lyapunov solve"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("X(1,1) is Inf"), std::string::npos) << e.what();
  }
  // The same equation scaled into range is solved: the guard does not fire on large finite X.
  const auto ok = solve_lyapunov(Eigen::MatrixXd::Constant(1, 1, -1e-5), Q);
  EXPECT_NEAR(ok.X(0, 0) / 5e304, 1.0, 1e-12);
}

TEST(NonFiniteResult, OutputCovarianceOverflowIsANumericalError) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Constant(1, 1, -1e-300);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Constant(1, 1, 1e150);
  const Eigen::MatrixXd C = Eigen::MatrixXd::Constant(1, 1, 1.0);
  EXPECT_THROW(output_covariance(A, B, C), NumericalError);
}

// x' = a x + u, cost q x^2 + u^2: x = a + sqrt(a^2 + q) (a = 1e200, q = 1e300), K = x; with
// g = 1e-200 the solution x = (a + sqrt(a^2 + g q)) / g = 2e400 overflows.
TEST(NonFiniteResult, RiccatiOverflowIsNotReturnedAsASolution) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Constant(1, 1, 1e200);
  const Eigen::MatrixXd G = Eigen::MatrixXd::Constant(1, 1, 1e-200);
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Constant(1, 1, 1.0);
  try {
    const auto r = solve_care(A, G, Q);
    // SB02MD may itself report the failure; then X must not be handed on as a solution.
    EXPECT_FALSE(r.ok()) << "X = " << r.X(0, 0);
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("Riccati solve"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ase
