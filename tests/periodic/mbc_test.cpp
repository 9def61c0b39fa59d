#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../validation/periodic/isotropic_rotor.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/interconnect.hpp"
#include "asekit/periodic/mbc.hpp"

namespace ase {
namespace {

constexpr double kPi = std::numbers::pi;

Signal rot(const std::string& name, int blade, int order = 1, StateKind k = StateKind::none) {
  return {name, "", "", Frame::rotating, blade, order, k};
}

TEST(MbcMatrix, InverseIsWeightedTranspose) {
  for (int n : {1, 2, 3, 4, 5, 6, 7}) {
    const Matrix t = mbc_matrix(n, 0.7);
    Matrix w = Matrix::Zero(n, n);
    for (int i = 0; i < n; ++i) {
      const auto c = mbc_coordinate(n, i);
      w(i, i) = (c == MbcCoordinate::collective || c == MbcCoordinate::differential) ? 1.0 / n : 2.0 / n;
    }
    EXPECT_LT((w * t.transpose() * t - Matrix::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-14) << n;
    // Derivative against a central difference.
    const Matrix d = (mbc_matrix(n, 0.7 + 1e-6) - mbc_matrix(n, 0.7 - 1e-6)) / 2e-6;
    EXPECT_LT((mbc_matrix(n, 0.7, 1) - d).cwiseAbs().maxCoeff(), 1e-8);
  }
  // Blade 1 row of N = 4 at psi = 0: collective, cos, sin, differential (-1)^1.
  const Matrix t4 = mbc_matrix(4, 0.0);
  EXPECT_DOUBLE_EQ(t4(0, 3), -1.0);
  EXPECT_DOUBLE_EQ(t4(1, 3), 1.0);
  EXPECT_EQ(mbc_suffix(4, 3), ".diff");
  EXPECT_EQ(mbc_suffix(5, 3), ".cos2");
  EXPECT_EQ(mbc_suffix(5, 2), ".sin1");
  EXPECT_EQ(mbc_suffix(5, 0), ".collective");
}

// Independent first-order blades x_b' = -a x_b (LTI in the rotating frame): the MBC model is
// collective -a, cyclic [[-a, -Omega], [Omega, -a]] (Johnson, Helicopter Theory, sec. 8.5).
TEST(Mbc, IndependentFirstOrderBladesAnalytic) {
  const double a = 0.7, om = 2.5;
  SignalList xs = {rot("x of blade 1", 1), rot("x of blade 2", 2), rot("x of blade 3", 3)};
  const StateSpace r = StateSpace::without_disturbances(-a * Matrix::Identity(3, 3), Matrix::Identity(3, 3),
                                                        Matrix::Identity(3, 3), Matrix::Zero(3, 3), xs,
                                                        {rot("u of blade 1", 1, 0), rot("u of blade 2", 2, 0), rot("u of blade 3", 3, 0)},
                                                        {rot("y of blade 1", 1, 0), rot("y of blade 2", 2, 0), rot("y of blade 3", 3, 0)});
  const StateSpace m = mbc(r, 1.1, om);
  Matrix expected(3, 3);
  expected << -a, 0, 0, 0, -a, -om, 0, om, -a;
  EXPECT_LT((m.A() - expected).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((m.B() - Matrix::Identity(3, 3)).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((m.C() - Matrix::Identity(3, 3)).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_EQ(m.states()[0].name, "x.collective");
  EXPECT_EQ(m.states()[1].name, "x.cos1");
  EXPECT_EQ(m.states()[2].name, "x.sin1");
  EXPECT_EQ(m.states()[1].frame, Frame::fixed);
  EXPECT_EQ(m.states()[1].blade, 0);
}

// Independent second-order blades q'' + w^2 q = 0, N = 4: MBC eigenvalues are +-j w for the
// collective and differential and +-j (w +- Omega) for the cyclic pair.
TEST(Mbc, IndependentSecondOrderBladesShiftByOmega) {
  const int n = 4;
  const double w = 3.0, om = 1.2;
  SignalList xs;
  for (int b = 1; b <= n; ++b) xs.push_back(rot("flap of blade " + std::to_string(b), b, 2, StateKind::displacement));
  for (int b = 1; b <= n; ++b) xs.push_back(rot("flap rate of blade " + std::to_string(b), b, 2, StateKind::rate));
  Matrix A = Matrix::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -w * w * Matrix::Identity(n, n);
  const StateSpace r = StateSpace::without_disturbances(A, Matrix::Zero(2 * n, 0), Matrix::Zero(0, 2 * n),
                                                        Matrix::Zero(0, 0), xs);
  const StateSpace m = mbc(r, 0.4, om);
  Eigen::VectorXcd ev = Eigen::EigenSolver<Matrix>(m.A()).eigenvalues();
  std::vector<double> im;
  for (auto e : ev) {
    EXPECT_NEAR(e.real(), 0.0, 1e-12);
    if (e.imag() > 0) im.push_back(e.imag());
  }
  std::sort(im.begin(), im.end());
  ASSERT_EQ(im.size(), 4u);
  EXPECT_NEAR(im[0], w - om, 1e-12);
  EXPECT_NEAR(im[1], w, 1e-12);
  EXPECT_NEAR(im[2], w, 1e-12);
  EXPECT_NEAR(im[3], w + om, 1e-12);
  EXPECT_EQ(m.states()[3].name, "flap.diff");
  EXPECT_EQ(m.states()[5].name, "flap rate.cos1");
}

// Issue 15: the MBC names were "flap_moment_*, collective", which a comma-separated selection
// cannot address. Now each coordinate is one name without ',' or '*': select() picks exactly
// one signal by name, one set by "base.*" and every collective by "*.collective".
TEST(Mbc, NamesAreSelectableOneByOne) {
  const int n = 3;
  SignalList xs, us, ys;
  for (int b = 1; b <= n; ++b) {
    xs.push_back(rot("flap_" + std::to_string(b), b));
    us.push_back(rot("pitch_" + std::to_string(b), b, 0));
    ys.push_back(rot("flap_moment_" + std::to_string(b), b, 0));
  }
  ys.push_back({"blade_1_root_shear", "", "", Frame::rotating, 1, 0, StateKind::none});
  ys.push_back({"blade_2_root_shear", "", "", Frame::rotating, 2, 0, StateKind::none});
  ys.push_back({"blade_3_root_shear", "", "", Frame::rotating, 3, 0, StateKind::none});
  Matrix c = Matrix::Zero(2 * n, n);
  c.topRows(n) = Matrix::Identity(n, n);
  c.bottomRows(n) = 2.0 * Matrix::Identity(n, n);
  const StateSpace r = StateSpace::without_disturbances(
      -Matrix::Identity(n, n), Matrix::Identity(n, n), c, Matrix::Zero(2 * n, n), xs, us, ys);
  const StateSpace m = mbc(r, 0.3, 2.0);
  std::vector<std::string> names;
  for (const Signal& s : m.outputs()) names.push_back(s.name);
  const std::vector<std::string> expected = {
      "flap_moment.collective",      "flap_moment.cos1",      "flap_moment.sin1",
      "blade_root_shear.collective", "blade_root_shear.cos1", "blade_root_shear.sin1"};
  EXPECT_EQ(names, expected);
  EXPECT_EQ(m.inputs()[1].name, "pitch.cos1");
  for (const std::string& name : expected) {
    const StateSpace one = select(m, "", name);
    ASSERT_EQ(one.outputs().size(), 1u) << name;
    EXPECT_EQ(one.outputs()[0].name, name);
  }
  EXPECT_EQ(select(m, "", "flap_moment.*").outputs().size(), 3u);
  EXPECT_EQ(select(m, "", "*.collective").outputs().size(), 2u);
  const StateSpace two = select(m, "pitch.collective", "flap_moment.cos1,flap_moment.sin1");
  EXPECT_EQ(two.inputs().size(), 1u);
  EXPECT_EQ(two.outputs().size(), 2u);
}

TEST(Mbc, UntaggedOrderTwoStatesFollowOpenFastOrder) {
  // OpenFAST .lin order: displacements, then rates; kind not tagged.
  test::RotorParameters p;
  StateSpace r = test::isotropic_rotor(p, 0.3);
  SignalList xs = r.states();
  for (auto& s : xs) s.kind = StateKind::none;
  r.set_states(xs);
  const StateSpace tagged = mbc(test::isotropic_rotor(p, 0.3), 0.3, p.omega);
  const StateSpace untagged = mbc(r, 0.3, p.omega);
  EXPECT_LT((tagged.A() - untagged.A()).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Mbc, InverseOutputsRecoverBladeValues) {
  test::RotorParameters p;
  const StateSpace r = test::isotropic_rotor(p, 0.0);
  const MbcTransform t(r);
  Matrix y_blade(4, 2);
  y_blade << 0.5, -1.0, 1.0, 2.0, 3.0, 0.1, -2.0, 0.7;
  const std::vector<double> psi = {0.2, 1.3};
  Matrix y_mbc(4, 2);
  for (int k = 0; k < 2; ++k) y_mbc.col(k) = t.output_matrix(psi[k]).partialPivLu().solve(y_blade.col(k));
  EXPECT_LT((mbc_inverse_outputs(t, psi, y_mbc) - y_blade).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(y_mbc(0, 0), 0.5, 1e-14);  // hub output untouched
  EXPECT_NEAR(y_mbc(1, 0), (1.0 + 3.0 - 2.0) / 3.0, 1e-14);  // collective = blade mean
}

TEST(MbcErrors, RotatingWithoutBladeIndex) {
  SignalList xs = {rot("x of blade 1", 1), rot("x mystery", 0)};
  const StateSpace r = StateSpace::without_disturbances(Matrix::Identity(2, 2), Matrix::Zero(2, 0),
                                                        Matrix::Zero(0, 2), Matrix::Zero(0, 0), xs);
  try {
    mbc_layout(r);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x mystery"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no blade index"), std::string::npos) << e.what();
  }
}

TEST(MbcErrors, InconsistentBladeCountBetweenStatesAndInputs) {
  SignalList xs = {rot("x of blade 1", 1), rot("x of blade 2", 2), rot("x of blade 3", 3)};
  SignalList us = {rot("pitch of blade 1", 1, 0), rot("pitch of blade 2", 2, 0), rot("pitch of blade 3", 3, 0),
                   rot("pitch of blade 4", 4, 0)};
  const StateSpace r = StateSpace::without_disturbances(Matrix::Identity(3, 3), Matrix::Zero(3, 4),
                                                        Matrix::Zero(0, 3), Matrix::Zero(0, 4), xs, us);
  try {
    blade_count(r);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pitch of blade 4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("N inconsistent"), std::string::npos) << e.what();
  }
}

TEST(MbcErrors, BladeWithoutPartner) {
  SignalList xs = {rot("x of blade 1", 1), rot("x of blade 2", 2), rot("x of blade 3", 3), rot("z of blade 1", 1)};
  const StateSpace r = StateSpace::without_disturbances(Matrix::Identity(4, 4), Matrix::Zero(4, 0),
                                                        Matrix::Zero(0, 4), Matrix::Zero(0, 0), xs);
  try {
    mbc_layout(r);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("z of blade 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ase
