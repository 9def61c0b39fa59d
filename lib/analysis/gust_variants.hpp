#pragma once
/// @file
/// One plant, many turbulence variants (spectra, scale lengths, speeds, intensities): the plant
/// is decomposed once, A = X diag(lambda) X^-1, and every variant is solved in its modal
/// coordinates (docs/gust.md, "Many variants of one plant").
///
/// Lyapunov path of one variant, with the shaping filter (A_f, B_f, C_f) of order n_f: the
/// augmented covariance [P11 P12; P12^T P22] splits into
///   A_f P22 + P22 A_f^T + B_f B_f^T = 0                    (n_f x n_f),
///   A P12 + P12 A_f^T + g C_f P22 = 0                      (Sylvester, n x n_f: in modal
///       coordinates one triangular n_f x n_f solve per mode, Y_i = -g^_i c (lambda_i + A_f^T)^-1),
///   A P11 + P11 A^T + g s^T + s g^T = 0, s = P12 C_f^T    (rank two: Z_ij = -(g^_i conj(s^_j) +
///       s^_i conj(g^_j)) / (lambda_i + conj(lambda_j)) in modal coordinates).
/// The outputs O (y and y') see P11 through O^ Z O^H, whose variant-independent part (the
/// Cauchy matrix 1/(lambda_i + conj(lambda_j)) against O^ g^) is formed once, O(n^2 n_O); each
/// variant then costs O(n (n_O^2 + n_f^2)) (n_O = 2 x outputs). The frequency path evaluates
/// h(jw) = sum_i O^_i g^_i / (jw - lambda_i) + d in O(n) per output and frequency.
/// Accuracy: about log10(basis condition) digits fewer than the Schur-based single case
/// (gust_rms.hpp); plants whose basis is worse than GustOptions::max_basis_condition take the
/// single-case path for every variant.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "asekit/analysis/gust_rms.hpp"

namespace ase {

/// The plant in modal coordinates, ready for any number of variants. Holds a reference to
/// `plant`, which must outlive it. Thread-safe after construction (const members only).
class ModalGustPlant {
 public:
  /// One O(n^3) eigendecomposition and the O(n^2 n_O) variant-independent sums.
  /// @throws NumericalError when the eigendecomposition fails.
  explicit ModalGustPlant(const GustPlant& plant);
  ~ModalGustPlant();
  ModalGustPlant(const ModalGustPlant&) = delete;
  ModalGustPlant& operator=(const ModalGustPlant&) = delete;

  const GustPlant& plant() const;
  const ComplexVector& eigenvalues() const;
  double basis_condition() const;  ///< estimated 1-norm condition number of X

  /// The Lyapunov path of gust_rms.hpp for one variant (error_estimate: basis condition times
  /// the machine epsilon). The plant must be stable (not checked here).
  /// @throws InputError from shaping_filter() for bad turbulence parameters or order.
  MethodResult lyapunov(const Turbulence& turbulence, int von_karman_order) const;
  /// The frequency path of gust_rms.hpp with h(jw) from the modal form (O(n) per output).
  MethodResult frequency(const Turbulence& turbulence, const GustOptions& options) const;
  /// gust_response() of one variant (stability checked on the eigenvalues).
  GustResult response(const Turbulence& turbulence, const GustOptions& options) const;
  /// h(jw) = C (jw I - A)^-1 g + d, one entry per output.
  Eigen::VectorXcd frequency_response(double omega) const;
  /// output_psd() from the modal form.
  PsdTable psd(const Turbulence& turbulence, const std::vector<double>& omegas) const;

 private:
  struct Data;
  std::unique_ptr<const Data> d_;
};

/// How a set of variants was solved.
struct VariantsReport {
  bool modal = false;  ///< false: every variant took the single-case path
  double basis_condition = 0.0;
  std::string reason;  ///< why not modal
};

/// gust_response() for every variant of one plant: one decomposition, the variants in parallel
/// (`threads`, 0 = all cores). With options.modal_variants false, or an ill-conditioned basis
/// (> options.max_basis_condition), every variant runs gust_response() on its own.
/// @throws as gust_response() (an unstable plant: InputError before any variant runs).
std::vector<GustResult> gust_response_variants(const GustPlant& plant,
                                               const std::vector<Turbulence>& variants,
                                               const GustOptions& options, int threads = 0,
                                               VariantsReport* report = nullptr);

}  // namespace ase
