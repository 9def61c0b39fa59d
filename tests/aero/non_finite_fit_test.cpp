// A rational fit whose coefficients leave the double range although every tabulated value is
// finite: Q(k) = s (1 + 2 k / k0 + i (k / k0)^2) on k = 0 .. 4 k0 has A1 ~ 2 s / k0 and
// A2 ~ s / k0^2, beyond 1.8e308 for s = 1e300, k0 = 1e-10. The fit stops with NumericalError
// naming the step instead of writing Inf/NaN coefficients (docs/reliability.md).
#include <gtest/gtest.h>

#include <complex>
#include <string>

#include "asekit/aero/rational_fit.hpp"
#include "asekit/core/error.hpp"

namespace ase {
namespace {

GafTable steep_table(double s, double k0) {
  GafTable t;
  for (int i = 0; i <= 4; ++i) {
    const double k = i * k0, x = k / k0;
    t.k.push_back(k);
    t.qhh.push_back(ComplexMatrix::Constant(1, 1, s * std::complex<double>(1 + 2 * x, x * x)));
  }
  t.validate();
  return t;
}

TEST(NonFiniteFit, OverflowingCoefficientsAreANumericalError) {
  FitOptions o;
  o.num_lags = 1;
  try {
    const RationalFit f = fit_rational(steep_table(1e300, 1e-10), o);
    FAIL() << "no exception; A1 = " << f.A1(0, 0) << ", A2 = " << f.A2(0, 0);
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("rational fit (roger"), std::string::npos) << e.what();
  }
  // In range (s = 1, k0 = 1): A0 = Q(0) = 1 exactly.
  const RationalFit f = fit_rational(steep_table(1.0, 1.0), o);
  EXPECT_NEAR(f.A0(0, 0), 1.0, 1e-12);
}

}  // namespace
}  // namespace ase
