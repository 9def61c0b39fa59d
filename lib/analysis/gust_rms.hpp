#pragma once
/// @file
/// RMS response to continuous turbulence by two independent methods (docs/gust.md):
///  - lyapunov: the plant in series with the rational shaping filter, augmented state
///    covariance P from A_a P + P A_a^T + B_a B_a^T = 0 (SLICOT SB03MD); exact for Dryden,
///    von Karman through the rational fit of the chosen order;
///  - frequency: sigma_ij = integral over 0..inf of Re(H_i(jw) conj(H_j(jw))) Phi(w) dw with the
///    true spectrum, adaptive Gauss-Kronrod (7/15) with a global error estimate.
/// Statistics per output y: rms sigma_y (unit of y), A-bar = sigma_y / sigma_w (unit of y per
/// m/s), N0 = sigma_y' / (2 pi sigma_y) (Rice: zero up-crossings per second, Hz). N0 is +inf
/// when y' has a white component (gust feed-through d != 0 with a relative-degree-1 filter, or
/// a spectrum whose omega^2 moment diverges).

#include <optional>
#include <string>
#include <vector>

#include "asekit/analysis/gust_plant.hpp"
#include "asekit/analysis/gust_spectrum.hpp"

namespace ase {

enum class Method { lyapunov, frequency, both };
std::string_view to_string(Method m);
Method method_from_string(std::string_view text);  ///< InputError otherwise

/// Spectrum the frequency method integrates against.
enum class FrequencySpectrum {
  exact,     ///< the true Dryden / von Karman formula (default)
  rational,  ///< |H_filter|^2 / pi of the Lyapunov path's filter (cross-checks the two paths)
};

struct GustOptions {
  Method method = Method::both;
  int von_karman_order = 6;          ///< order of the rational fit used by the Lyapunov path
  double relative_tolerance = 1e-9;  ///< frequency path: target relative quadrature error
  int max_evaluations = 200000;      ///< frequency path: cap on frequency-response evaluations
  FrequencySpectrum frequency_spectrum = FrequencySpectrum::exact;
  /// Studies (gust_study.hpp): decompose each plant once and solve its variants in modal
  /// coordinates (gust_variants.hpp); false: every case on its own (gust_response()).
  bool modal_variants = true;
  /// Plants whose estimated eigenvector-basis condition number exceeds this take the single-case
  /// path for every variant (the modal form loses about log10(condition) digits).
  double max_basis_condition = 1e6;
};

struct OutputStatistics {
  std::string name, unit;
  double rms = 0;       ///< sigma_y
  double abar = 0;      ///< sigma_y / sigma_w
  double rate_rms = 0;  ///< sigma_y' (unit of y per s); +inf when y' is white
  double n0 = 0;        ///< Hz; +inf when y' is white; NaN (missing) when rms = 0
};

struct MethodResult {
  std::string method;  ///< "lyapunov" or "frequency"
  std::vector<OutputStatistics> outputs;
  Matrix covariance;   ///< ny x ny, output covariance (unit_i unit_j)
  Matrix correlation;  ///< ny x ny, covariance_ij / (rms_i rms_j)
  /// lyapunov: relative residual of the Lyapunov equation; frequency: estimated relative
  /// quadrature error of the variances (max over outputs).
  double error_estimate = 0;
  int evaluations = 0;    ///< frequency-response evaluations (frequency path)
  bool converged = true;  ///< frequency path reached the tolerance
};

/// Outputs the gust does not reach (rms exactly 0: the row of an excluded state, an unexcited
/// channel): their n0 and correlations are 0/0 and left missing; tools name them in a note.
/// Any other non-finite statistic is a NumericalError naming the step (core/finite_result.hpp).
std::vector<std::string> zero_outputs(const MethodResult& r);

struct GustResult {
  Turbulence turbulence;
  std::optional<MethodResult> lyapunov, frequency;
  /// Per output |rms_lyapunov - rms_frequency| / rms_frequency (both methods only).
  std::vector<double> rms_relative_difference;
  const RationalShape* filter = nullptr;  ///< shape used by the Lyapunov path
  /// The result reported as `rms`, `abar`, `n0`: the method run when only one was; with both,
  /// lyapunov for Dryden (exact) and frequency for von Karman (true spectrum, not a fit).
  const MethodResult& primary() const {
    if (lyapunov && frequency)
      return turbulence.kind == SpectrumKind::dryden ? *lyapunov : *frequency;
    return lyapunov ? *lyapunov : *frequency;
  }
};

/// Runs the requested methods on a plant (stability checked first).
/// @throws InputError for an unstable plant, bad turbulence parameters or a bad option.
GustResult gust_response(const GustPlant& plant, const Turbulence& turbulence,
                         const GustOptions& options = {});

/// The Lyapunov path alone.
MethodResult gust_response_lyapunov(const GustPlant& plant, const Turbulence& turbulence,
                                    int von_karman_order);
/// The frequency path alone.
MethodResult gust_response_frequency(const GustPlant& plant, const Turbulence& turbulence,
                                     const GustOptions& options);

/// One-sided output PSDs |H_i(jw)|^2 Phi(w) (unit^2 per rad/s) on the given grid (rad/s).
struct PsdTable {
  std::vector<double> omega;
  std::vector<double> gust;  ///< Phi(w)
  Matrix outputs;            ///< omega.size() x ny
};
PsdTable output_psd(const GustPlant& plant, const Turbulence& turbulence,
                    const std::vector<double>& omegas);

/// A log-spaced grid covering the plant's modes and the gust corner V/L: from 1e-2 of the
/// lowest to 1e2 of the highest characteristic frequency.
std::vector<double> default_psd_grid(const GustPlant& plant, const Turbulence& turbulence,
                                     int points);

}  // namespace ase
