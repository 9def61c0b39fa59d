// Frequency-limited balancing (Gawronski-Juang Gramians): the Gramian formula against direct
// quadrature, the full band [0, inf) giving back ordinary balancing, and a model with a strong
// mode outside the band of interest, where full-band truncation of the same order fails inside
// the band and frequency-limited truncation does not.
#include "asekit/reduce/frequency_limited.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "asekit/core/error.hpp"
#include "asekit/linalg/lyapunov.hpp"
#include "asekit/reduce/balanced.hpp"
#include "reduce_test_models.hpp"

namespace ase {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Scalar A = -a: S(w) = arctan(w / a) / pi (P(w) = 2 S(w) P = b^2 arctan(w/a) / (pi a)).
TEST(GawronskiJuang, ScalarAndLimits) {
  const Matrix A = Matrix::Constant(1, 1, -2.0);
  for (double w : {0.5, 2.0, 30.0})
    EXPECT_NEAR(gawronski_juang_s(A, w)(0, 0), std::atan(w / 2.0) / std::numbers::pi, 1e-14);
  EXPECT_EQ(gawronski_juang_s(A, 0.0)(0, 0), 0.0);
  EXPECT_EQ(gawronski_juang_s(A, kInf)(0, 0), 0.5);
  EXPECT_THROW(gawronski_juang_s(A, -1.0), InputError);
}

// P_band = (1/pi) Re int_{w1}^{w2} H B B^T H^* dv, H = (jv I - A)^-1, by composite Simpson.
TEST(GawronskiJuang, BandGramiansMatchQuadrature) {
  const StateSpace sys = test::random_stable(6, 2, 2, 61);
  const Matrix& A = sys.A();
  const double w1 = 0.7, w2 = 4.0;
  const int steps = 4000;
  using C = std::complex<double>;
  Matrix Pq = Matrix::Zero(6, 6), Qq = Matrix::Zero(6, 6);
  for (int k = 0; k <= steps; ++k) {
    const double v = w1 + (w2 - w1) * k / steps;
    const double wt = (k == 0 || k == steps) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    const ComplexMatrix H = (C(0.0, v) * ComplexMatrix::Identity(6, 6) - A.cast<C>()).inverse();
    const ComplexMatrix HB = H * sys.B().cast<C>(), CH = sys.C().cast<C>() * H;
    Pq += wt * (HB * HB.adjoint()).real();
    Qq += wt * (CH.adjoint() * CH).real();
  }
  Pq *= (w2 - w1) / (3.0 * steps) / std::numbers::pi;
  Qq *= (w2 - w1) / (3.0 * steps) / std::numbers::pi;
  const Matrix Sb = gawronski_juang_s(A, w2) - gawronski_juang_s(A, w1);
  const auto p = solve_lyapunov(A, sys.B() * sys.B().transpose());
  const auto q =
      solve_lyapunov(A, sys.C().transpose() * sys.C(), LyapunovForm::observability);
  ASSERT_TRUE(p.ok() && q.ok());
  const Matrix &P = p.X, &Q = q.X;
  const Matrix Pb = Sb * P + P * Sb.transpose(), Qb = Sb.transpose() * Q + Q * Sb;
  EXPECT_LT((Pb - Pq).norm(), 1e-8 * Pq.norm());
  EXPECT_LT((Qb - Qq).norm(), 1e-8 * Qq.norm());
  // The factors the reduction uses reproduce them.
  Matrix S = P.llt().matrixL(), R = Matrix(Q.llt().matrixU());
  band_limited_factors(A, w1, w2, S, R);
  EXPECT_LT((S * S.transpose() - Pq).norm(), 1e-8 * Pq.norm());
  EXPECT_LT((R.transpose() * R - Qq).norm(), 1e-8 * Qq.norm());
  EXPECT_THROW(band_limited_factors(A, 3.0, 1.0, S, R), InputError);
}

TEST(FrequencyLimitedBalancing, FullBandIsOrdinaryBalancedTruncation) {
  const StateSpace sys = test::random_stable(10, 2, 2, 67);
  BalancedOptions o;
  o.order = 4;
  const auto plain = balanced_reduce(sys, o);
  o.band_rad_s = std::array<double, 2>{0.0, kInf};
  const auto band = balanced_reduce(sys, o);
  EXPECT_EQ(band.method, "balanced-band");
  EXPECT_TRUE(std::isnan(band.bound));
  EXPECT_LT((plain.hsv - band.hsv).norm(), 1e-9 * plain.hsv(0));
  for (double w : {0.0, 1.0, 5.0, 30.0}) {
    const ComplexMatrix g = test::tf_at(plain.model, {0.0, w});
    EXPECT_LT((g - test::tf_at(band.model, {0.0, w})).norm(), 1e-8 * g.norm()) << w;
  }
}

/// Three lightly damped modes, velocity outputs: 1 and 2 rad/s (weak) and 20 rad/s (strong),
/// mixed by a similarity. Full-band truncation to order 4 keeps the 20 rad/s mode and drops the
/// 2 rad/s one; the band [0.5, 3] rad/s keeps the two modes inside it.
TEST(FrequencyLimitedBalancing, BandOfInterestKeptWhereFullBandTruncationFails) {
  const double w[3] = {1.0, 2.0, 20.0}, zeta[3] = {0.05, 0.05, 0.02}, bc[3] = {1.0, 1.0, 40.0};
  Matrix A = Matrix::Zero(6, 6), B = Matrix::Zero(6, 1), C = Matrix::Zero(1, 6);
  for (int k = 0; k < 3; ++k) {
    A(2 * k, 2 * k + 1) = 1.0;
    A(2 * k + 1, 2 * k) = -w[k] * w[k];
    A(2 * k + 1, 2 * k + 1) = -2.0 * zeta[k] * w[k];
    B(2 * k + 1, 0) = 1.0;
    C(0, 2 * k + 1) = bc[k];
  }
  Matrix T = Matrix::Identity(6, 6);
  for (int i = 0; i < 6; ++i) T(i, (i + 2) % 6) += 0.3;
  const StateSpace sys = StateSpace::without_disturbances(T * A * T.inverse(), T * B,
                                                          C * T.inverse(), Matrix::Zero(1, 1));
  BalancedOptions o;
  o.order = 4;
  const auto full_band = balanced_reduce(sys, o);
  o.band_rad_s = std::array<double, 2>{0.5, 3.0};
  const auto band = balanced_reduce(sys, o);
  auto peak_error = [&](const StateSpace& r, double lo, double hi) {
    double e = 0.0;
    for (int k = 0; k <= 400; ++k) {
      const double v = lo * std::pow(hi / lo, k / 400.0);
      e = std::max(e, std::abs((test::tf_at(sys, {0.0, v}) - test::tf_at(r, {0.0, v}))(0, 0)));
    }
    return e;
  };
  const double in_full = peak_error(full_band.model, 0.5, 3.0),
               in_band = peak_error(band.model, 0.5, 3.0);
  // Full band drops the 2 rad/s mode (peak |G| = bc / (2 zeta w) = 5 there).
  EXPECT_GT(in_full, 2.0);
  EXPECT_LT(in_band, 0.1 * in_full) << in_band << " vs " << in_full;
  // The price: the 20 rad/s mode (peak 50) is what the band-limited model leaves out.
  EXPECT_LT(peak_error(full_band.model, 15.0, 25.0), 0.1 * peak_error(band.model, 15.0, 25.0));
  const Eigen::EigenSolver<Matrix> es(band.model.A(), false);
  EXPECT_LT(es.eigenvalues().real().maxCoeff(), 0.0);
  o.method = BalancedMethod::singular_perturbation;
  EXPECT_THROW(balanced_reduce(sys, o), InputError);
}

}  // namespace
}  // namespace ase
