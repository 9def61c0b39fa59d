// A (nearly) singular mass matrix: K x = omega^2 M x has an eigenvalue beyond the double
// range. The modal analysis stops with NumericalError naming the step and the mode instead of
// returning an infinite frequency that would reach an output file (docs/reliability.md).
#include <gtest/gtest.h>

#include <string>

#include "asekit/core/error.hpp"
#include "asekit/structure/modal_analysis.hpp"

namespace ase {
namespace {

SparseMatrix diagonal(double a, double b) {
  SparseMatrix m(2, 2);
  m.insert(0, 0) = a;
  m.insert(1, 1) = b;
  m.makeCompressed();
  return m;
}

TEST(NonFiniteModes, NearlySingularMassMatrixIsANumericalError) {
  // omega_2^2 = K_22 / M_22 = 1e300 / 1e-300.
  const SparseMatrix M = diagonal(1.0, 1e-300), K = diagonal(1.0, 1e300), G(2, 2);
  ModeOptions dense;
  dense.count = 2;
  dense.method = EigenMethod::dense;
  try {
    const BeamModalResult r = compute_modes(M, G, K, {}, dense);
    FAIL() << "no exception; frequency of mode 2: " << r.modes.at(1).frequency;
  } catch (const InputError& e) {
    FAIL() << "the matrices are finite: " << e.what();
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("modal analysis"), std::string::npos) << e.what();
  }
  // The same problem in range: both modes, exact frequencies.
  ModeOptions o;
  o.count = 2;
  const BeamModalResult r = compute_modes(diagonal(1.0, 1e-100), G, diagonal(1.0, 1e100), {}, o);
  ASSERT_EQ(r.modes.size(), 2u);
  EXPECT_NEAR(r.modes[1].frequency / 1e100, 1.0, 1e-12);
}

}  // namespace
}  // namespace ase
