// Balanced truncation of several plants in one state basis (summed Gramians).
#include "asekit/reduce/common_basis.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "asekit/core/error.hpp"
#include "asekit/reduce/balanced.hpp"
#include "asekit/reduce/reduction_error.hpp"
#include "reduce_test_models.hpp"

namespace ase {
namespace {

/// Chain of 6 masses on springs, stiffness scaled by (1 + p): A(p) = A0 + p A1 (affine in p).
/// Inputs: a force on mass 1 and a gust on every mass; outputs: displacement of mass 6 and
/// velocity of mass 3. Named signals so that plants can be checked against each other.
StateSpace chain(double p) {
  const int nd = 6;
  Matrix K = Matrix::Zero(nd, nd), Cd = Matrix::Zero(nd, nd);
  for (int i = 0; i < nd; ++i) {
    const double k = (1.0 + p) * (100.0 + 40.0 * i);
    K(i, i) += k;      // spring to ground
    if (i + 1 < nd) {  // spring to the next mass
      K(i, i) += k;
      K(i + 1, i + 1) += k;
      K(i, i + 1) -= k;
      K(i + 1, i) -= k;
    }
  }
  Cd = 0.02 * K / (1.0 + p) + 0.05 * Matrix::Identity(nd, nd);
  Matrix A = Matrix::Zero(2 * nd, 2 * nd);
  A.topRightCorner(nd, nd).setIdentity();
  A.bottomLeftCorner(nd, nd) = -K;
  A.bottomRightCorner(nd, nd) = -Cd;
  Matrix B = Matrix::Zero(2 * nd, 1), G = Matrix::Zero(2 * nd, 1);
  B(nd, 0) = 1.0;
  G.bottomRows(nd).setConstant(0.3);
  Matrix C = Matrix::Zero(2, 2 * nd);
  C(0, nd - 1) = 1.0;
  C(1, nd + 2) = 1.0;
  return StateSpace(A, B, G, C, Matrix::Zero(2, 1), Matrix::Zero(2, 1), default_signals("q", 12),
                    default_signals("force", 1), default_signals("gust", 1),
                    default_signals("y", 2));
}

StateSpace transformed(const StateSpace& s, const Matrix& T) {
  const Matrix Ti = T.inverse();
  return StateSpace(T * s.A() * Ti, T * s.B(), T * s.G(), s.C() * Ti, s.D(), s.H(), s.states(),
                    s.inputs(), s.disturbances(), s.outputs());
}

double max_tf_difference(const StateSpace& a, const StateSpace& b) {
  double d = 0.0;
  for (double w : {0.0, 1.0, 8.0, 15.0, 22.0, 30.0, 60.0, 200.0})
    d = std::max(d, (test::tf_at(a, {0.0, w}) - test::tf_at(b, {0.0, w})).norm() /
                        test::tf_at(a, {0.0, w}).norm());
  return d;
}

// With one plant the common basis is balanced truncation: same HSV, same transfer function,
// Glover's bound flagged as guaranteed.
TEST(CommonBasis, OnePlantIsBalancedTruncation) {
  const StateSpace sys = chain(0.0);
  for (auto bal : {Balancing::square_root, Balancing::balancing_free}) {
    CommonBasisOptions co;
    co.balancing = bal;
    co.order = 5;
    const auto c = common_basis_reduce({sys}, co);
    BalancedOptions bo;
    bo.balancing = bal;
    bo.order = 5;
    const auto b = balanced_reduce(sys, bo);
    EXPECT_LT((c.hsv - b.hsv).norm(), 1e-10 * b.hsv(0));
    EXPECT_TRUE(c.bound_guaranteed);
    EXPECT_NEAR(c.bound, b.bound, 1e-10 * b.bound);
    EXPECT_LT(max_tf_difference(b.model, c.models[0].model), 1e-8);
  }
}

// Three operating points: one shared projection (Wt V = I, every reduced plant is
// Wt A_i V ...), each reduced plant stable and within the common indicator 2 sum(sigma_k>r)
// (tested here, not a theorem), and the midpoint reduced with the same basis equals the
// average of the reduced end points (interpolation) and is accurate too.
TEST(CommonBasis, SharedProjectionAccurateAtEveryPointAndInterpolates) {
  const std::vector<StateSpace> plants{chain(-0.2), chain(0.0), chain(0.25)};
  CommonBasisOptions o;
  o.order = 6;
  const auto c = common_basis_reduce(plants, o);
  ASSERT_EQ(c.models.size(), 3u);
  ASSERT_EQ(c.V.cols(), 6);
  EXPECT_FALSE(c.bound_guaranteed);
  EXPECT_LT((c.Wt * c.V - Matrix::Identity(6, 6)).norm(), 1e-10);
  for (std::size_t i = 0; i < plants.size(); ++i) {
    const StateSpace& r = c.models[i].model;
    EXPECT_LT((r.A() - c.Wt * plants[i].A() * c.V).norm(), 1e-12 * plants[i].A().norm());
    EXPECT_LT((r.C() - plants[i].C() * c.V).norm(), 1e-12);
    EXPECT_EQ(r.states()[0].name, "common1");
    EXPECT_EQ(r.disturbances()[0].name, "gust1");
    EXPECT_LT(c.max_real_part[i], 0.0) << i;
    const auto err = reduction_error(plants[i], c.models[i]);
    ASSERT_TRUE(err.ok) << err.message;
    EXPECT_LE(err.hinf, c.bound) << i;
    // A real reduction: the error is of the order of the discarded values, not zero.
    EXPECT_GT(err.hinf, 0.1 * c.hsv(6)) << i;
  }
  // Interpolation between p = -0.2 and p = 0.25 at the midpoint p = 0.025.
  const StateSpace mid = chain(0.025);
  const StateSpace mid_r = project(mid, c.V, c.Wt, c.models[0].model.states());
  const Matrix avg = 0.5 * (c.models[0].model.A() + c.models[2].model.A());
  EXPECT_LT((mid_r.A() - avg).norm(), 1e-11 * avg.norm());
  ReductionResult mr;
  mr.model = mid_r;
  EXPECT_LE(reduction_error(mid, mr).hinf, c.bound);
}

// The basis depends on the plants, not on their (common) coordinates: a state transformation
// applied to every plant leaves the common Hankel singular values and the reduced transfer
// functions unchanged.
TEST(CommonBasis, IndependentOfTheCommonCoordinates) {
  const std::vector<StateSpace> plants{chain(-0.2), chain(0.25)};
  Matrix T = Matrix::Identity(12, 12);
  for (int i = 0; i < 12; ++i) T(i, (i + 3) % 12) += 0.6, T(i, (i + 7) % 12) -= 0.3;
  const std::vector<StateSpace> moved{transformed(plants[0], T), transformed(plants[1], T)};
  CommonBasisOptions o;
  o.order = 5;
  const auto a = common_basis_reduce(plants, o), b = common_basis_reduce(moved, o);
  EXPECT_LT((a.hsv - b.hsv).norm(), 1e-9 * a.hsv(0));
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_LT(max_tf_difference(a.models[i].model, b.models[i].model), 1e-7) << i;
}

// Plants that excite disjoint state subspaces: the common Hankel singular values are the
// union of the plants' own, and each plant's error is within the common bound.
TEST(CommonBasis, DisjointPlantsGiveTheUnionOfTheirHankelSingularValues) {
  const StateSpace g1 = test::random_stable(6, 1, 1, 3), g2 = test::random_stable(6, 1, 1, 4);
  auto embed = [&](const StateSpace& g, bool first) {
    Matrix A = Matrix::Zero(12, 12), B = Matrix::Zero(12, 1), C = Matrix::Zero(1, 12);
    A.topLeftCorner(6, 6) = g1.A();
    A.bottomRightCorner(6, 6) = g2.A();
    (first ? B.topRows(6) : B.bottomRows(6)) = g.B();
    (first ? C.leftCols(6) : C.rightCols(6)) = g.C();
    return StateSpace::without_disturbances(A, B, C, g.D());
  };
  const std::vector<StateSpace> plants{embed(g1, true), embed(g2, false)};
  CommonBasisOptions o;
  o.order = 5;
  const auto c = common_basis_reduce(plants, o);
  BalancedOptions bo;
  bo.order = 1;
  std::vector<double> own;
  for (const auto& g : {g1, g2}) {
    const auto r = balanced_reduce(g, bo);
    own.insert(own.end(), r.hsv.data(), r.hsv.data() + r.hsv.size());
  }
  std::sort(own.rbegin(), own.rend());
  for (int k = 0; k < 12; ++k) EXPECT_NEAR(c.hsv(k), own[static_cast<size_t>(k)], 1e-9 * own[0]);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto err = reduction_error(plants[i], c.models[i]);
    ASSERT_TRUE(err.ok);
    EXPECT_LE(err.hinf, c.bound * (1 + 1e-9)) << i;
  }
}

TEST(CommonBasis, ClearErrors) {
  const StateSpace a = chain(0.0), b = chain(0.1);
  CommonBasisOptions o;
  o.order = 4;
  auto message = [&](const std::vector<StateSpace>& plants, const CommonBasisOptions& opt) {
    try {
      common_basis_reduce(plants, opt);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no InputError");
  };
  EXPECT_NE(message({}, o).find("no plant"), std::string::npos);
  // An unstable second plant: named, with the reason.
  StateSpace unstable(b.A() + 50.0 * Matrix::Identity(12, 12), b.B(), b.G(), b.C(), b.D(), b.H(),
                      b.states(), b.inputs(), b.disturbances(), b.outputs());
  EXPECT_NE(message({a, unstable}, o).find("plant 2 has 12 poles"), std::string::npos)
      << message({a, unstable}, o);
  // Different output names.
  const StateSpace renamed(b.A(), b.B(), b.G(), b.C(), b.D(), b.H(), b.states(), b.inputs(),
                           b.disturbances(), default_signals("z", 2));
  EXPECT_NE(message({a, renamed}, o).find("outputs 1 is 'z1'"), std::string::npos)
      << message({a, renamed}, o);
  o.order = 13;
  EXPECT_NE(message({a, b}, o).find("outside 0..12"), std::string::npos);
  o.order.reset();
  for (double tol : {0.0, -1.0}) {
    o.tolerance = tol;
    EXPECT_NE(message({a, b}, o).find("must be positive"), std::string::npos);
  }
  o.tolerance.reset();
  EXPECT_NE(message({a, b}, o).find("either an order or a tolerance"), std::string::npos);
  // Order above the minimal order: an uncontrollable and unobservable extra state.
  Matrix A = Matrix::Zero(13, 13);
  A.topLeftCorner(12, 12) = a.A();
  A(12, 12) = -2.0;
  Matrix B = Matrix::Zero(13, 1), C = Matrix::Zero(2, 13);
  B.topRows(12) = a.B();
  C.leftCols(12) = a.C();
  const StateSpace nm = StateSpace::without_disturbances(A, B, C, Matrix::Zero(2, 1));
  o.order = 13;
  EXPECT_NE(message({nm, nm}, o).find("minimal order 12"), std::string::npos)
      << message({nm, nm}, o);
  const StateSpace no_out =
      StateSpace::without_disturbances(a.A(), a.B(), Matrix(0, 12), Matrix(0, 1));
  o.order = 2;
  EXPECT_NE(message({no_out}, o).find("no outputs selected"), std::string::npos);
}

}  // namespace
}  // namespace ase
