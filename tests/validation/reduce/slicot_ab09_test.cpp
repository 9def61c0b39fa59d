// Validation of the balancing model reduction against the SLICOT 5.7 example programs
// (../shared/data/slicot/AB09AD, AB09BD, AB09ND .dat / .res): the same Hankel singular values
// (printed to 4 decimals) and a reduced model with the same transfer function as the printed
// Ar, Br, Cr (Dr) at several frequencies (state coordinates may differ), plus the a-priori
// bound sigma_{r+1} <= ||G - Gr||_inf <= 2 sum(discarded sigma).

#include <gtest/gtest.h>

#include <complex>

#include "asekit/linalg/hinf_norm.hpp"
#include "asekit/linalg/slicot_reduction.hpp"
#include "asekit/reduce/balanced.hpp"
#include "asekit/reduce/reduction_error.hpp"
#include "slicot_example_reader.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

namespace fs = std::filesystem;

fs::path slicot_dir() { return test::shared_data_dir() / "slicot"; }

ComplexMatrix tf(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D, double w) {
  const auto n = A.rows();
  ComplexMatrix sI = ComplexMatrix::Identity(n, n) * std::complex<double>(0.0, w);
  return C.cast<std::complex<double>>() *
             (sI - A.cast<std::complex<double>>()).partialPivLu().solve(B.cast<std::complex<double>>()) +
         D.cast<std::complex<double>>();
}

/// Max over frequencies of |G1(jw) - G2(jw)| / max|G1(jw)|.
double tf_mismatch(const Matrix& A1, const Matrix& B1, const Matrix& C1, const Matrix& D1,
                   const Matrix& A2, const Matrix& B2, const Matrix& C2, const Matrix& D2) {
  double worst = 0.0;
  for (double w : {0.0, 0.1, 0.5, 1.0, 2.0, 5.0, 20.0, 100.0}) {
    const ComplexMatrix g1 = tf(A1, B1, C1, D1, w), g2 = tf(A2, B2, C2, D2, w);
    worst = std::max(worst, (g1 - g2).cwiseAbs().maxCoeff() / g1.cwiseAbs().maxCoeff());
  }
  return worst;
}

#define REQUIRE_SLICOT_DATA(name) ASE_REQUIRE_SHARED(slicot_dir() / (std::string(name) + ".dat"))

TEST(SlicotAB09AD, HankelSingularValuesAndReducedModelMatchExample) {
  REQUIRE_SLICOT_DATA("AB09AD");
  const auto ex = test::read_slicot_dat(slicot_dir() / "AB09AD.dat", false);
  const fs::path res = slicot_dir() / "AB09AD.res";
  const Matrix hsv_ref = test::read_slicot_block(res, "Hankel singular values", 1);
  const Matrix Ar = test::read_slicot_block(res, "Ar is", 5), Br = test::read_slicot_block(res, "Br is", 5),
               Cr = test::read_slicot_block(res, "Cr is", 3);
  // Example data: N=7 M=2 P=3, TOL=0.1, DICO=C, JOB=N, EQUIL=N, ORDSEL=A.
  for (auto bal : {Balancing::balancing_free, Balancing::square_root}) {
    Ab09Request req;
    req.balancing = bal;
    req.fixed_order = false;
    req.tol1 = ex.header.at(4);
    const auto r = ab09ad(ex.A, ex.B, ex.C, req);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(r.order, 5);
    ASSERT_EQ(r.hsv.size(), 7);
    for (int k = 0; k < 7; ++k) EXPECT_NEAR(r.hsv(k), hsv_ref(0, k), 5e-5) << k;
    const Matrix D0 = Matrix::Zero(3, 2);
    // Printed to 4 decimals: transfer functions agree to about 1e-3.
    EXPECT_LT(tf_mismatch(Ar, Br, Cr, D0, r.A, r.B, r.C, r.D), 2e-3);
  }
  // The library path (AB09MD with the default alpha) gives the same reduced model.
  const StateSpace sys = StateSpace::without_disturbances(ex.A, ex.B, ex.C, ex.D);
  BalancedOptions o;
  o.tolerance = 0.1;
  const auto red = balanced_reduce(sys, o);
  EXPECT_EQ(red.model.num_states(), 5);
  EXPECT_EQ(red.num_unstable, 0);
  EXPECT_EQ(red.model.states()[0].name, "hsv1");
  EXPECT_LT(tf_mismatch(Ar, Br, Cr, Matrix::Zero(3, 2), red.model.A(), red.model.B(),
                        red.model.C(), red.model.D()),
            2e-3);
  // Glover's bound: sigma_6 <= ||G - Gr||_inf <= 2 (sigma_6 + sigma_7).
  const auto err = reduction_error(sys, red);
  ASSERT_TRUE(err.ok) << err.message;
  EXPECT_NEAR(red.bound, 2.0 * (red.hsv(5) + red.hsv(6)), 1e-14);
  EXPECT_LE(err.hinf, red.bound * (1 + 1e-9));
  EXPECT_GE(err.hinf, red.hsv(5) * (1 - 1e-9));
}

TEST(SlicotAB09BD, SpaMatchesExampleAndKeepsDcGain) {
  REQUIRE_SLICOT_DATA("AB09BD");
  const auto ex = test::read_slicot_dat(slicot_dir() / "AB09BD.dat", true);
  const fs::path res = slicot_dir() / "AB09BD.res";
  const Matrix hsv_ref = test::read_slicot_block(res, "Hankel singular values", 1);
  const Matrix Ar = test::read_slicot_block(res, "Ar is", 5), Br = test::read_slicot_block(res, "Br is", 5),
               Cr = test::read_slicot_block(res, "Cr is", 3), Dr = test::read_slicot_block(res, "Dr is", 3);
  // N=7 M=2 P=3, TOL1=0.1, TOL2=1e-14, DICO=C, JOB=N, EQUIL=N, ORDSEL=A.
  Ab09Request req;
  req.fixed_order = false;
  req.tol1 = ex.header.at(4);
  req.tol2 = ex.header.at(5);
  const auto r = ab09bd(ex.A, ex.B, ex.C, ex.D, req);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.order, 5);
  EXPECT_EQ(r.minimal_order, 7);
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(r.hsv(k), hsv_ref(0, k), 5e-5) << k;
  EXPECT_LT(tf_mismatch(Ar, Br, Cr, Dr, r.A, r.B, r.C, r.D), 2e-3);
  // SPA is exact at s = 0 (to round-off, not to the printed digits).
  EXPECT_LT((tf(ex.A, ex.B, ex.C, ex.D, 0.0) - tf(r.A, r.B, r.C, r.D, 0.0)).cwiseAbs().maxCoeff(),
            1e-12);
  const StateSpace sys = StateSpace::without_disturbances(ex.A, ex.B, ex.C, ex.D);
  BalancedOptions o;
  o.method = BalancedMethod::singular_perturbation;
  o.order = 5;
  o.balancing = Balancing::square_root;
  const auto red = balanced_reduce(sys, o);
  EXPECT_LT(tf_mismatch(Ar, Br, Cr, Dr, red.model.A(), red.model.B(), red.model.C(), red.model.D()),
            2e-3);
  const auto err = reduction_error(sys, red);
  ASSERT_TRUE(err.ok) << err.message;
  EXPECT_LE(err.hinf, red.bound * (1 + 1e-9));
  EXPECT_GE(err.hinf, red.hsv(5) * (1 - 1e-9));
}

TEST(SlicotAB09ND, AlphaStablePartReducedAndUnstablePartKept) {
  REQUIRE_SLICOT_DATA("AB09ND");
  const auto ex = test::read_slicot_dat(slicot_dir() / "AB09ND.dat", true);
  const fs::path res = slicot_dir() / "AB09ND.res";
  const Matrix hsv_ref = test::read_slicot_block(res, "ALPHA-stable part", 1);
  const Matrix Ar = test::read_slicot_block(res, "Ar is", 5), Br = test::read_slicot_block(res, "Br is", 5),
               Cr = test::read_slicot_block(res, "Cr is", 3), Dr = test::read_slicot_block(res, "Dr is", 3);
  // N=7 M=2 P=3 NR=0, ALPHA=-0.6, TOL1=0.1, TOL2=1e-14, DICO=C, JOB=N, EQUIL=N, ORDSEL=A.
  const double alpha = ex.header.at(4);
  ASSERT_DOUBLE_EQ(alpha, -0.6);
  Ab09Request req;
  req.fixed_order = false;
  req.alpha = alpha;
  req.tol1 = ex.header.at(5);
  req.tol2 = ex.header.at(6);
  const auto r = ab09nd(ex.A, ex.B, ex.C, ex.D, req);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.order, 5);
  EXPECT_EQ(r.num_unstable, 2);  // the pair -0.518 +- 3.12j lies right of -0.6
  ASSERT_EQ(r.hsv.size(), 5);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(r.hsv(k), hsv_ref(0, k), 5e-5) << k;
  EXPECT_LT(tf_mismatch(Ar, Br, Cr, Dr, r.A, r.B, r.C, r.D), 2e-3);

  // The library: the kept part holds exactly the poles right of alpha.
  const StateSpace sys = StateSpace::without_disturbances(ex.A, ex.B, ex.C, ex.D);
  BalancedOptions o;
  o.method = BalancedMethod::singular_perturbation;
  o.alpha = alpha;
  o.tolerance = 0.1;
  const auto red = balanced_reduce(sys, o);
  ASSERT_EQ(red.num_unstable, 2);
  EXPECT_EQ(red.model.states()[0].name, "unstable1");
  EXPECT_EQ(red.model.states()[2].name, "hsv1");
  Eigen::EigenSolver<Matrix> full(ex.A), kept(red.model.A().topLeftCorner(2, 2));
  int matched = 0;
  for (auto lf : full.eigenvalues())
    if (lf.real() > alpha)
      for (auto lk : kept.eigenvalues()) matched += std::abs(lf - lk) < 1e-12 * std::abs(lf);
  EXPECT_EQ(matched, 2);
  const auto err = reduction_error(sys, red);
  ASSERT_TRUE(err.ok) << err.message;
  EXPECT_LE(err.hinf, red.bound * (1 + 1e-9));
  EXPECT_GE(err.hinf, red.hsv(3) * (1 - 1e-9));
}

}  // namespace
}  // namespace ase
