// Non-finite guards of the analysis family (docs/reliability.md): an eigenvalue sweep whose
// state matrix overflows stops with NumericalError naming the step instead of writing NaN; an
// identically zero gust output (n0 = 0/0) is named, its n0 left missing.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "asekit/analysis/gust_rms.hpp"
#include "asekit/analysis/sweep.hpp"
#include "asekit/analysis/tracked_sweep.hpp"
#include "asekit/core/error.hpp"

namespace ase {
namespace {

// First-order plant x' = -x + w: output 1 = x, output 2 = 0 x (the gust does not reach it).
GustPlant plant_with_dead_output() {
  GustPlant p;
  p.A = Matrix::Constant(1, 1, -1.0);
  p.g = Vector::Constant(1, 1.0);
  p.C = Matrix(2, 1);
  p.C << 1.0, 0.0;
  p.d = Vector::Zero(2);
  p.output_names = {"x", "dead"};
  p.output_units = {"m", "m"};
  p.state_names = {"x"};
  p.gust_input = "w";
  return p;
}

// n0 = sigma_y' / (2 pi sigma_y) is 0/0 for an output the gust does not reach (here a zero row
// of C; in practice the output of an excluded rigid-body state). It is left missing (NaN, an
// empty field in the tables) and named by zero_outputs(), while every other statistic stays
// finite; main at 41b1b67 wrote it as NaN without a word.
TEST(NonFiniteAnalysis, IdenticallyZeroGustOutputIsNamedNotComputed) {
  const Turbulence t{SpectrumKind::dryden, 100.0, 1.0, 50.0};
  for (const Method m : {Method::lyapunov, Method::frequency}) {
    GustOptions o;
    o.method = m;
    const GustResult r = gust_response(plant_with_dead_output(), t, o);
    const MethodResult& p = r.primary();
    EXPECT_EQ(zero_outputs(p), std::vector<std::string>{"dead"}) << to_string(m);
    EXPECT_EQ(p.outputs[1].rms, 0.0);
    EXPECT_TRUE(std::isnan(p.outputs[1].n0));
    // The live output: finite, positive n0.
    EXPECT_TRUE(std::isfinite(p.outputs[0].n0));
    EXPECT_GT(p.outputs[0].n0, 0.0);
  }
}

// A(k) = [[-1, k], [-1e310 k, -1]] (stable for every k): A(2,1) overflows at k = 1.
Matrix overflowing(double k) {
  Matrix A(2, 2);
  A << -1.0, k, -k * 1e300 * 1e10, -1.0;
  return A;
}

TEST(NonFiniteAnalysis, SweepOfAnOverflowingStateMatrixNamesTheParameter) {
  const std::vector<double> gains{0.0, 1e-20, 1.0};
  for (const bool tracked : {false, true}) {
    try {
      if (tracked)
        (void)track_eigenvalues(overflowing, gains);
      else
        (void)sweep_eigenvalues(overflowing, gains);
      FAIL() << "no exception";
    } catch (const InputError& e) {
      FAIL() << "a computed A(p) is not bad input: " << e.what();
    } catch (const NumericalError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("state matrix at parameter value 1: A(2,1) is Inf"), std::string::npos)
          << msg;
    }
  }
}

}  // namespace
}  // namespace ase
