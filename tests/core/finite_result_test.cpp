// The non-finite guard of computed results (core/finite_result.hpp): a NumericalError naming
// the step and the entry, distinct from the InputError of require_finite() for bad input.
#include "asekit/core/finite_result.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "asekit/core/error.hpp"

namespace ase {
namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const NumericalError& e) {
    return e.what();
  }
  return "";
}

TEST(FiniteResult, NamesStepMatrixAndEntry) {
  Matrix m = Matrix::Zero(3, 2);
  EXPECT_NO_THROW(require_finite_result(m, "step", "X"));
  m(2, 1) = std::numeric_limits<double>::infinity();
  const std::string msg = message_of([&] { require_finite_result(m, "Lyapunov solve", "X"); });
  EXPECT_EQ(msg.rfind("Lyapunov solve: X(3,2) is Inf (", 0), 0u) << msg;
  m(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message_of([&] { require_finite_result(m, "s", "X"); }).find("X(1,1) is NaN"),
            std::string::npos);
}

TEST(FiniteResult, IsANumericalErrorNotAnInputError) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  try {
    require_finite_result(nan, "gust response", "n0");
    FAIL() << "no exception";
  } catch (const InputError&) {
    FAIL() << "a computed NaN is not bad input";
  } catch (const NumericalError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("gust response: n0 is NaN", 0), 0u) << e.what();
  }
}

TEST(FiniteResult, ComplexEntriesAndScalars) {
  ComplexMatrix c = ComplexMatrix::Zero(2, 2);
  EXPECT_NO_THROW(require_finite_result(c, "s", "V"));
  c(1, 0) = {0.0, std::numeric_limits<double>::infinity()};
  EXPECT_NE(message_of([&] { require_finite_result(c, "s", "V"); }).find("V(2,1) is Inf"),
            std::string::npos);
  EXPECT_NO_THROW(require_finite_result(std::complex<double>(1, -1), "s", "z"));
  EXPECT_THROW(require_finite_result(std::complex<double>(std::nan(""), 0), "s", "z"),
               NumericalError);
  EXPECT_NO_THROW(require_finite_result(-1e308, "s", "v"));
}

}  // namespace
}  // namespace ase
