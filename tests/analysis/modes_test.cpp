// modal_analysis(): eigenvalues, frequency, damping and participation against closed forms.
#include "asekit/analysis/modes.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "asekit/core/error.hpp"

namespace ase {
namespace {

/// x'' + 2 z w x' + w^2 x = 0 as [x; x'].
Matrix oscillator(double w, double z) {
  Matrix A(2, 2);
  A << 0, 1, -w * w, -2 * z * w;
  return A;
}

Matrix block_diag(const Matrix& a, const Matrix& b) {
  Matrix m = Matrix::Zero(a.rows() + b.rows(), a.cols() + b.cols());
  m.topLeftCorner(a.rows(), a.cols()) = a;
  m.bottomRightCorner(b.rows(), b.cols()) = b;
  return m;
}

TEST(Modes, OscillatorFrequencyDampingAndEigenvalue) {
  const double w = 2 * std::numbers::pi * 1.5, z = 0.03;
  const ModalResult r = modal_analysis(oscillator(w, z));
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.modes.size(), 1u);  // one entry per conjugate pair
  const Mode& m = r.modes[0];
  EXPECT_NEAR(m.eigenvalue.real(), -z * w, 1e-12);
  EXPECT_NEAR(m.eigenvalue.imag(), w * std::sqrt(1 - z * z), 1e-12);  // the Im > 0 member
  EXPECT_NEAR(m.frequency_hz, 1.5, 1e-13);
  EXPECT_NEAR(m.damped_frequency_hz, 1.5 * std::sqrt(1 - z * z), 1e-13);
  EXPECT_NEAR(m.damping, z, 1e-13);
  EXPECT_NEAR(m.participation.sum(), 1.0, 1e-15);
  // For the oscillator, |l_k r_k| is the same for x and x' (both 1/2).
  EXPECT_NEAR(m.participation(0), 0.5, 1e-12);
}

TEST(Modes, SortedByFrequencyWithRealModesAndOnePairEach) {
  // Blocks: 3 Hz oscillator, real pole -5 (0.796 Hz), 1 Hz unstable oscillator, pole at 0.
  Matrix A = block_diag(block_diag(oscillator(2 * std::numbers::pi * 3, 0.1), Matrix::Constant(1, 1, -5.0)),
                        block_diag(oscillator(2 * std::numbers::pi, -0.02), Matrix::Zero(1, 1)));
  const ModalResult r = modal_analysis(A);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.modes.size(), 4u);
  EXPECT_EQ(r.modes[0].eigenvalue, std::complex<double>(0.0, 0.0));
  EXPECT_EQ(r.modes[0].damping, 0.0);  // neutral by convention
  EXPECT_NEAR(r.modes[1].frequency_hz, 5 / (2 * std::numbers::pi), 1e-13);
  EXPECT_DOUBLE_EQ(r.modes[1].damping, 1.0);
  EXPECT_EQ(r.modes[1].damped_frequency_hz, 0.0);
  EXPECT_NEAR(r.modes[2].frequency_hz, 1.0, 1e-12);
  EXPECT_NEAR(r.modes[2].damping, -0.02, 1e-12);
  EXPECT_NEAR(r.modes[3].frequency_hz, 3.0, 1e-12);
  // Decoupled blocks: each mode lives entirely in its own states.
  EXPECT_EQ(r.modes[1].dominant.size(), 1u);
  EXPECT_EQ(r.modes[1].dominant[0].state, 2);
  EXPECT_NEAR(r.modes[1].dominant[0].share, 1.0, 1e-14);
  EXPECT_NEAR(r.modes[3].participation.head(2).sum(), 1.0, 1e-12);
  EXPECT_EQ(r.modes[0].dominant[0].state, 5);
  for (const auto& m : r.modes) EXPECT_NEAR(m.participation.sum(), 1.0, 1e-14);
}

TEST(Modes, UnstableRealModeHasDampingMinusOne) {
  const ModalResult r = modal_analysis(Matrix::Constant(1, 1, 0.25));
  ASSERT_EQ(r.modes.size(), 1u);
  EXPECT_EQ(r.modes[0].damping, -1.0);
  EXPECT_NEAR(r.modes[0].frequency_hz, 0.25 / (2 * std::numbers::pi), 1e-16);
}

TEST(Modes, ParticipationOfCoupledSystemMatchesInverseEigenvectors) {
  // p_ki = |V(k,i) (V^-1)(i,k)| normalized: the textbook definition with V^-1 as left vectors.
  Matrix A(3, 3);
  A << -1, 2, 0.5, -3, -0.2, 1, 0.4, 0, -2;
  Eigen::EigenSolver<Matrix> es(A);
  const ComplexMatrix V = es.eigenvectors(), W = V.inverse();
  const ModalResult r = modal_analysis(A, {.max_dominant = 3, .dominant_fraction = 0.0, .eigenvectors = true});
  ASSERT_TRUE(r.ok());
  for (const Mode& m : r.modes) {
    int i = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(es.eigenvalues()(k) - m.eigenvalue) < std::abs(es.eigenvalues()(i) - m.eigenvalue)) i = k;
    ASSERT_LT(std::abs(es.eigenvalues()(i) - m.eigenvalue), 1e-12);
    const Eigen::ArrayXd p = (V.col(i).array() * W.row(i).transpose().array()).abs();
    EXPECT_LT((p / p.sum() - m.participation.array()).abs().maxCoeff(), 1e-12);
    // Kept right eigenvector: A r = lambda r, unit norm.
    ASSERT_EQ(m.right_vector.size(), 3);
    EXPECT_NEAR(m.right_vector.norm(), 1.0, 1e-14);
    EXPECT_LT((A.cast<std::complex<double>>() * m.right_vector - m.eigenvalue * m.right_vector).norm(), 1e-12);
  }
}

TEST(Modes, DefectiveMatrixGivesFiniteParticipation) {
  // A Jordan block: l^H r = 0, the textbook normalization would divide by zero.
  Matrix A(2, 2);
  A << -1, 1, 0, -1;
  const ModalResult r = modal_analysis(A);
  ASSERT_TRUE(r.ok());
  for (const auto& m : r.modes) {
    EXPECT_TRUE(m.participation.allFinite());
    EXPECT_NEAR(m.participation.sum(), 1.0, 1e-12);
  }
}

TEST(Modes, DominantStatesLimitAndText) {
  // Two identical lightly coupled oscillators: each mode shares all four states equally.
  Matrix A = block_diag(oscillator(2, 0.05), oscillator(2.2, 0.05));
  A(1, 2) = 0.3;
  A(3, 0) = 0.3;
  SignalList states = default_signals("s", 4);
  const ModalResult r = modal_analysis(A, {.max_dominant = 2});
  ASSERT_EQ(r.modes.size(), 2u);
  EXPECT_EQ(r.modes[0].dominant.size(), 2u);
  EXPECT_GE(r.modes[0].dominant[0].share, r.modes[0].dominant[1].share);
  const std::string text = dominant_states_text(r.modes[0], states);
  EXPECT_THAT(text, testing::MatchesRegex("s[12] \\([0-9]+%\\); s[12] \\([0-9]+%\\)"));
  EXPECT_THROW(dominant_states_text(r.modes[0], default_signals("s", 1)), DimensionError);
}

TEST(Modes, ModeTableHasTheSharedVocabulary) {
  // One table for ase-modes (docs/tools.md): freq_hz undamped, freq_damped_hz |Im|/2pi.
  const Matrix A = oscillator(2, 0.1);
  const ModalResult r = modal_analysis(A);
  const ResultTable t = mode_table(r, default_signals("s", 2));
  std::vector<std::string> names;
  for (const auto& c : t.columns) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"mode", "eigenvalue", "real", "imag", "freq_hz",
                                             "freq_damped_hz", "damping", "dominant_states"}));
  ASSERT_EQ(t.rows.size(), 1u);
  const double pi = 3.14159265358979323846;
  EXPECT_NEAR(std::get<double>(t.rows[0][t.column("freq_hz")]), 2 / (2 * pi), 1e-14);
  EXPECT_NEAR(std::get<double>(t.rows[0][t.column("freq_damped_hz")]),
              2 * std::sqrt(1 - 0.01) / (2 * pi), 1e-14);
  EXPECT_NEAR(std::get<double>(t.rows[0][t.column("damping")]), 0.1, 1e-14);
  EXPECT_EQ(std::get<long long>(t.rows[0][t.column("mode")]), 1);
  const StateSpace s = StateSpace::without_disturbances(A, Matrix(), Matrix(), Matrix());
  const ResultDocument d = modes_document(s, "osc");
  EXPECT_EQ(d.tool, "ase-modes");
  EXPECT_EQ(d.table("modes").rows.size(), 1u);
}

TEST(Modes, StateSpaceOverloadAndEmptyModel) {
  const StateSpace s = StateSpace::without_disturbances(oscillator(1, 0.5), Matrix(), Matrix(), Matrix());
  EXPECT_NEAR(modal_analysis(s).modes.at(0).damping, 0.5, 1e-14);
  EXPECT_TRUE(modal_analysis(Matrix(0, 0)).modes.empty());
}

TEST(Modes, BadInputThrows) {
  EXPECT_THROW(modal_analysis(Matrix::Zero(2, 3)), DimensionError);
  Matrix A = Matrix::Identity(2, 2);
  A(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(modal_analysis(A), InputError);
}

}  // namespace
}  // namespace ase
