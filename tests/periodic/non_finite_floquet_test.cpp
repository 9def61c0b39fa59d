// Floquet analysis of a badly scaled model: x' = [[a, 1], [0, -a]] x with a = 200. Every
// azimuth step is finite, but the monodromy matrix has exp(a T) = exp(1257) beyond the double
// range, and the modes came out as NaN (main at 41b1b67 wrote two rows of empty fields, exit 0).
// The analysis stops with NumericalError naming the step and the mode (docs/reliability.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "asekit/core/error.hpp"
#include "asekit/periodic/floquet.hpp"

namespace ase {
namespace {

FloquetResult triangular(double a) {
  FloquetOptions o;
  o.transition.steps = 36;
  Matrix A(2, 2);
  A << a, 1.0, 0.0, -a;
  return floquet([A](double) { return A; }, 2, 1.0, o);
}

TEST(NonFiniteFloquet, OverflowingMonodromyIsANumericalError) {
  try {
    const FloquetResult r = triangular(200.0);
    FAIL() << "no exception; " << r.modes.size() << " modes, exponent "
           << (r.modes.empty() ? 0.0 : r.modes[0].exponent.real());
  } catch (const InputError& e) {
    FAIL() << "the model is finite: " << e.what();
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("Floquet analysis"), std::string::npos) << e.what();
  }
  // In range (a T = 20 pi): the exponents of a constant A are its eigenvalues, +-a.
  const FloquetResult r = triangular(10.0);
  ASSERT_EQ(r.modes.size(), 2u);
  std::vector<double> re{r.modes[0].exponent.real(), r.modes[1].exponent.real()};
  std::sort(re.begin(), re.end());
  EXPECT_NEAR(re[0], -10.0, 1e-8);
  EXPECT_NEAR(re[1], 10.0, 1e-8);
}

}  // namespace
}  // namespace ase
