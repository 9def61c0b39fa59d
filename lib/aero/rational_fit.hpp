#pragma once
/// @file
/// Rational s-plane approximations of GAF tables (Roger; Karpel's minimum state) and the type the
/// aeroelastic assembly builds aerodynamic lag states from (docs/aero.md).
///
/// With the nondimensional Laplace variable p = s b / V (b = semichord of the table's k,
/// p = i k on the imaginary axis) every fit has the form
/// @f[ Q(p) \approx A_0 + A_1 p + A_2 p^2 + D\,(pI - R)^{-1} E\,p @f]
/// over all columns [modes | controls | gusts]. Roger's form
/// Q = A0 + A1 p + A2 p^2 + sum_i A_{i+2} p/(p + b_i) is the special case D = [A_3 A_4 ...],
/// R = blockdiag(-b_i I), E = [I; I; ...] (one block per lag and column group), so the
/// aeroelastic helper needs only lag_realization(): with x_a the aero states,
/// @f[ \dot x_a = \tfrac{V}{b} R\,x_a + E\,\dot u, \qquad
///     f_h = q_\infty\,[A_0 u + \tfrac{b}{V} A_1 \dot u + (\tfrac{b}{V})^2 A_2 \ddot u + D x_a] @f]
/// where u = [xi; delta; w_g / V] (the gust column is per unit gust angle) and f_h the
/// generalized aerodynamic force in the table's (Nastran) sign convention.

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "asekit/aero/gaf_table.hpp"

namespace ase {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

enum class FitMethod { roger, minimum_state };
std::string to_string(FitMethod m);
FitMethod fit_method_from_string(const std::string& s);  ///< "roger" | "minstate"; InputError

/// Fitting choices. Every option has a default that works for typical tables.
struct FitOptions {
  FitMethod method = FitMethod::roger;
  /// Lag roots b_i (> 0, nondimensional like k). Empty: placed by `lag_rule` with `num_lags`.
  std::vector<double> lags;
  int num_lags = 4;
  enum class LagRule {
    roger,
    karpel
  } lag_rule = LagRule::roger;  ///< k_max/i or 1.7 k_max (i/(n+1))^2
  /// Separate lags for the gust columns (Roger only; ZAERO AEROLAG). Empty: same as `lags`.
  std::vector<double> gust_lags;
  bool exact_at_zero = true;  ///< A0 (+ lag terms) equal Q(0) exactly (static aeroelasticity)
  double exact_at_k = -1.0;   ///< > 0: fit also exact at this k (must be a table point)
  bool use_a1 = true;         ///< false: A1 = 0 (e.g. R. T. Jones' form of C(k))
  bool use_a2 = true;         ///< false: A2 = 0 (apparent-mass term dropped)
  /// Weight each element by 1 / max(max_k |Q_ij(k)|, normalization_floor * max_ijk |Q|): small
  /// elements count as much as large ones, but numerical noise (Nastran's 1e-17 entries of
  /// antisymmetric couplings) is not fitted as data.
  bool normalize_elements = true;
  double normalization_floor = 1e-3;
  Matrix element_weights;                 ///< modes x columns extra weights (empty: 1)
  std::vector<double> frequency_weights;  ///< one per table k (empty: 1)
  /// Minimum state: iterations of the alternating D / E least squares and relative tolerance
  /// on the weighted error between iterations.
  int max_iterations = 200;
  double tolerance = 1e-9;
};

/// Places n lag roots by rule: Roger b_i = k_max / i, Karpel b_i = 1.7 k_max (i/(n+1))^2.
std::vector<double> lag_roots_by_rule(FitOptions::LagRule rule, int n, double k_max);

/// A rational approximation of one GAF table.
struct RationalFit {
  FitMethod method = FitMethod::roger;
  double mach = 0.0;
  double semichord = 1.0;  ///< b (m): p = s b / V, k = omega b / V
  std::vector<std::string> mode_names, control_names, gust_names;
  Matrix A0, A1, A2;  ///< modes x columns

  // Roger: lag roots and their coefficient matrices, motion (modes + controls) and gust columns
  // separately.
  std::vector<double> lags;
  std::vector<Matrix> lag_matrices;  ///< per lag: modes x (modes + controls)
  std::vector<double> gust_lags;
  std::vector<Matrix> gust_lag_matrices;  ///< per gust lag: modes x gusts

  // Minimum state: Q_lag = D (pI - R)^-1 E p with R = diag(-lags).
  Matrix D, E;

  int num_modes() const { return static_cast<int>(mode_names.size()); }
  int num_controls() const { return static_cast<int>(control_names.size()); }
  int num_gusts() const { return static_cast<int>(gust_names.size()); }
  int num_columns() const { return num_modes() + num_controls() + num_gusts(); }

  /// Uniform form D (pI - R)^-1 E p of the lag terms (see the file comment).
  struct LagRealization {
    Matrix D;  ///< modes x n_aero
    Matrix R;  ///< n_aero x n_aero, diagonal, negative
    Matrix E;  ///< n_aero x columns
  };
  LagRealization lag_realization() const;
  int num_aero_states() const;

  /// Q at complex p (modes x columns).
  ComplexMatrix evaluate(std::complex<double> p) const;
  /// Q at p = i k.
  ComplexMatrix at_k(double k) const { return evaluate({0.0, k}); }

  /// Checks sizes and that every lag is > 0 and finite; InputError naming `where`.
  void validate(const std::string& where = "rational fit") const;
};

/// Fits one table. Roger fits are linear least squares per element with equality constraints;
/// minimum-state fits alternate between D and E (Karpel 1982; Tiffany & Adams, NASA TP-2776).
/// @throws InputError for lag roots <= 0, an exact_at_k that is not a table k, or a singular
///   fit (too few reduced frequencies for the unknowns); the message gives the counts;
///   NumericalError when a fitted coefficient is not finite (an ill-conditioned fit).
RationalFit fit_rational(const GafTable& table, const FitOptions& options);

/// Weighted fit error J = sum_ij w_ij^2 sum_l w_l^2 |Q_fit(ik_l) - Q(ik_l)|^2 (the objective of
/// both fits and of the lag optimization), with the weights of `options`.
double weighted_fit_error(const GafTable& table, const RationalFit& fit, const FitOptions& options);

/// Bounds and budget of the lag optimization.
struct LagOptimizationOptions {
  double lower = 0.0;  ///< lag lower bound; 0: 0.01 * k_max
  double upper = 0.0;  ///< lag upper bound; 0: 2 * k_max
  int max_evaluations = 400;
  double relative_tolerance = 1e-6;
};

/// Result of optimize_lags: the fit at the best lags and what the optimizer did.
struct LagOptimizationResult {
  RationalFit fit;
  FitOptions options;  ///< the options with the optimized lags filled in
  double initial_error = 0.0, final_error = 0.0;
  int evaluations = 0;
  std::string status;  ///< NLopt's result code as text
};

/// Optimizes the lag roots (and the gust lags when separate) within bounds with NLopt
/// (derivative-free BOBYQA on log b_i), minimizing weighted_fit_error, starting from the lags of
/// `options` (or the rule). Tiffany & Adams, NASA TP-2776.
LagOptimizationResult optimize_lags(const GafTable& table, const FitOptions& options,
                                    const LagOptimizationOptions& bounds = {});

}  // namespace ase
