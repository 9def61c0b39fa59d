#include "asekit/reduce/balanced.hpp"

#include <gtest/gtest.h>

#include "asekit/core/error.hpp"
#include "asekit/reduce/reduction_error.hpp"
#include "reduce_test_models.hpp"

namespace ase {
namespace {

// Glover's bound sigma_{r+1} <= ||G - Gr||_inf <= 2 sum_{k>r} sigma_k, for every order and both
// methods and variants.
TEST(BalancedReduce, ErrorWithinTheAPrioriBoundAtEveryOrder) {
  const StateSpace sys = test::random_stable(10, 2, 2, 7);
  for (auto method : {BalancedMethod::truncation, BalancedMethod::singular_perturbation})
    for (auto bal : {Balancing::square_root, Balancing::balancing_free})
      for (int r = 1; r <= 8; ++r) {
        BalancedOptions o;
        o.method = method;
        o.balancing = bal;
        o.order = r;
        const auto red = balanced_reduce(sys, o);
        ASSERT_EQ(red.model.num_states(), r);
        const auto err = reduction_error(sys, red);
        ASSERT_TRUE(err.ok) << err.message;
        EXPECT_LE(err.hinf, red.bound * (1 + 1e-8)) << r;
        EXPECT_GE(err.hinf, red.hsv(r) * (1 - 1e-8)) << r;
      }
}

TEST(BalancedReduce, SpaKeepsTheDcGainExactly) {
  const StateSpace sys = test::random_stable(12, 2, 3, 11);
  BalancedOptions o;
  o.method = BalancedMethod::singular_perturbation;
  o.order = 3;
  const auto red = balanced_reduce(sys, o);
  const ComplexMatrix g0 = test::tf_at(sys, 0.0), gr0 = test::tf_at(red.model, 0.0);
  EXPECT_LT((g0 - gr0).cwiseAbs().maxCoeff(), 1e-11 * g0.cwiseAbs().maxCoeff());
  // Balanced truncation does not (this is what distinguishes the two).
  o.method = BalancedMethod::truncation;
  const auto bt = balanced_reduce(sys, o);
  EXPECT_GT((g0 - test::tf_at(bt.model, 0.0)).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(BalancedReduce, KeepsDisturbancesAndSignalNames) {
  const StateSpace s0 = test::random_stable(8, 2, 2, 3);
  Matrix G = Matrix::Ones(8, 1);
  SignalList in = default_signals("u", 2), w = default_signals("gust", 1),
             out = default_signals("y", 2);
  in[0].unit = "rad";
  const StateSpace sys(s0.A(), s0.B(), G, s0.C(), s0.D(), Matrix::Zero(2, 1), {}, in, w, out);
  BalancedOptions o;
  o.order = 4;
  const auto red = balanced_reduce(sys, o);
  EXPECT_EQ(red.model.inputs(), sys.inputs());
  EXPECT_EQ(red.model.disturbances(), sys.disturbances());
  EXPECT_EQ(red.model.outputs(), sys.outputs());
  EXPECT_EQ(red.model.states()[3].name, "hsv4");
  EXPECT_EQ(red.model.num_disturbances(), 1);
}

// A flutter-like model: an unstable pair 0.2 +- 5j among stable modes, mixed by a similarity.
TEST(BalancedReduce, UnstablePolesKeptExactlyAndStablePartWithinBound) {
  const StateSpace st = test::random_stable(9, 2, 2, 5);
  Matrix A = Matrix::Zero(11, 11);
  A.topLeftCorner(9, 9) = st.A();
  A(9, 9) = A(10, 10) = 0.2;
  A(9, 10) = 5.0;
  A(10, 9) = -5.0;
  Matrix T = Matrix::Identity(11, 11);
  for (int i = 0; i < 11; ++i) T(i, (i + 4) % 11) += 0.5;
  Matrix B = Matrix::Ones(11, 2), C = Matrix::Ones(2, 11);
  B.topRows(9) = st.B();
  C.leftCols(9) = st.C();
  const StateSpace sys = StateSpace::without_disturbances(T * A * T.inverse(), T * B,
                                                          C * T.inverse(), st.D());
  for (auto method : {BalancedMethod::truncation, BalancedMethod::singular_perturbation}) {
    BalancedOptions o;
    o.method = method;
    o.order = 6;
    const auto red = balanced_reduce(sys, o);
    ASSERT_EQ(red.num_unstable, 2);
    Eigen::EigenSolver<Matrix> es(red.model.A().topLeftCorner(2, 2));
    for (auto l : es.eigenvalues())
      EXPECT_LT(std::abs(l - std::complex<double>(0.2, l.imag() > 0 ? 5.0 : -5.0)), 1e-11);
    const auto err = reduction_error(sys, red);
    ASSERT_TRUE(err.ok) << err.message;
    EXPECT_TRUE(std::isfinite(err.hinf));
    EXPECT_LE(err.hinf, red.bound * (1 + 1e-8));
  }
  BalancedOptions o;
  o.order = 1;  // below the two poles kept exactly
  EXPECT_THROW(balanced_reduce(sys, o), InputError);
}

// A free-free structure: rigid-body heave and pitch (double poles at 0) and flexible modes.
TEST(BalancedReduce, RigidBodyModesReduceWithATolerance) {
  const int nd = 5;
  Matrix K = Matrix::Zero(nd, nd), Cd = Matrix::Zero(nd, nd);
  for (int i = 2; i < nd; ++i) {
    K(i, i) = std::pow(10.0 * i, 2);
    Cd(i, i) = 2 * 0.02 * 10.0 * i;
  }
  Matrix A = Matrix::Zero(2 * nd, 2 * nd);
  A.topRightCorner(nd, nd).setIdentity();
  A.bottomLeftCorner(nd, nd) = -K;
  A.bottomRightCorner(nd, nd) = -Cd;
  Matrix B = Matrix::Zero(2 * nd, 1);
  B.bottomRows(nd).setOnes();
  Matrix C = Matrix::Zero(1, 2 * nd);
  C.leftCols(nd).setOnes();
  const StateSpace sys = StateSpace::without_disturbances(A, B, C, Matrix::Zero(1, 1));
  BalancedOptions o;
  o.tolerance = 0.01;  // HSV of the flexible part: 0.0318 0.0305 0.0140 0.0134 0.0078 0.0075
  ReductionResult red;
  ASSERT_NO_THROW(red = balanced_reduce(sys, o));
  EXPECT_EQ(red.num_unstable, 4);  // two double poles at 0
  EXPECT_EQ(red.model.num_states(), 4 + 4) << red.hsv.transpose();
  const auto err = reduction_error(sys, red);
  ASSERT_TRUE(err.ok) << err.message;
  EXPECT_LE(err.hinf, red.bound * (1 + 1e-8) + 1e-12);
  // Without the split AB09AD refuses: the plain stable routine sees an unstable A.
  Ab09Request req;
  req.fixed_order = false;
  req.tol1 = 1e-4;
  EXPECT_FALSE(ab09ad(A, B, C, req).status.ok());
}

TEST(BalancedReduce, ClearErrors) {
  const StateSpace sys = test::random_stable(6, 1, 1, 2);
  // Make it non-minimal: an uncontrollable extra state.
  Matrix A = Matrix::Zero(7, 7);
  A.topLeftCorner(6, 6) = sys.A();
  A(6, 6) = -3.0;
  Matrix B = Matrix::Zero(7, 1);
  B.topRows(6) = sys.B();
  Matrix C = Matrix::Ones(1, 7);
  C.leftCols(6) = sys.C();
  const StateSpace nm = StateSpace::without_disturbances(A, B, C, sys.D());
  BalancedOptions o;
  o.order = 7;
  try {
    balanced_reduce(nm, o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("minimal order 6"), std::string::npos) << e.what();
  }
  o.order.reset();
  for (double tol : {0.0, -1.0}) {
    o.tolerance = tol;
    EXPECT_THROW(balanced_reduce(sys, o), InputError);
  }
  o.tolerance.reset();
  EXPECT_THROW(balanced_reduce(sys, o), InputError);  // neither order nor tolerance
  o.order = 2;
  o.alpha = 0.5;
  EXPECT_THROW(balanced_reduce(sys, o), InputError);
  o.alpha.reset();
  const StateSpace no_out = StateSpace::without_disturbances(sys.A(), sys.B(), Matrix(0, 6),
                                                             Matrix(0, 1));
  EXPECT_THROW(balanced_reduce(no_out, o), InputError);
  const StateSpace no_in = StateSpace::without_disturbances(sys.A(), Matrix(6, 0), sys.C(),
                                                            Matrix(1, 0));
  EXPECT_THROW(balanced_reduce(no_in, o), InputError);
}

}  // namespace
}  // namespace ase
