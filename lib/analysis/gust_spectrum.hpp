#pragma once
/// @file
/// Continuous-turbulence spectra (Dryden, von Karman) and their rational shaping filters.
///
/// Conventions (docs/gust.md): every PSD here is ONE-SIDED, per rad/s, normalized so that
/// sigma^2 = integral over 0..inf of Phi. Spatial frequency Omega (rad/m), temporal
/// omega = V Omega (rad/s), Phi_t(omega) = Phi_s(omega / V) / V. Vertical (transverse) component:
///   Dryden      Phi_s(Omega) = sigma^2 (L/pi) (1 + 3 (L Omega)^2) / (1 + (L Omega)^2)^2
///   von Karman  Phi_s(Omega) = sigma^2 (L/pi) (1 + (8/3)(a L Omega)^2) / (1 + (a L
///   Omega)^2)^(11/6)
/// with a = Gamma(1/3) / (sqrt(pi) Gamma(5/6)) = 1.33904 (the "1.339" of the literature; this
/// value makes the von Karman integral exactly sigma^2). Shaping filters are driven by unit
/// white noise n with E[n(t) n(t')] = delta(t - t'), whose one-sided PSD is 1/pi, so
/// |H(j omega)|^2 = pi Phi_t(omega).

#include <string>
#include <string_view>
#include <vector>

#include "asekit/core/state_space.hpp"

namespace ase {

enum class SpectrumKind { dryden, von_karman };

std::string_view to_string(SpectrumKind k);
/// "dryden" or "vonkarman" / "von-karman" / "von_karman"; InputError otherwise.
SpectrumKind spectrum_from_string(std::string_view text);

/// The von Karman constant a = Gamma(1/3) / (sqrt(pi) Gamma(5/6)) = 1.33904.
double von_karman_a();

/// One gust field seen by a vehicle flying at `velocity`.
struct Turbulence {
  SpectrumKind kind = SpectrumKind::von_karman;
  double scale_length = 762.0;  ///< L, m (CS/FAR 25.341: 2500 ft = 762 m)
  double sigma = 1.0;           ///< RMS gust velocity, m/s
  double velocity = 0.0;        ///< true airspeed V, m/s (required: the spectra are spatial)
};

/// Throws InputError when L, sigma or V is not positive and finite (names the field and value).
void validate(const Turbulence& t);

/// Phi_t(omega): one-sided temporal PSD, (m/s)^2 per rad/s, omega >= 0 in rad/s.
double temporal_psd(const Turbulence& t, double omega);

/// Dimensionless spectrum shape F(u), u = L omega / V: Phi_t = sigma^2 (L / (pi V)) F(u),
/// integral of F over 0..inf = pi.
double spectrum_shape(SpectrumKind kind, double u);

/// Rational approximation of the dimensionless shape: F(u) ~ |R(j u)|^2 with
/// R(s) = prod_i (1 + s / z_i) / prod_k (1 + s / p_k), real positive zeros and poles.
struct RationalShape {
  std::vector<double> zeros, poles;
  /// max over the fit band of |ln |R|^2 - ln F| (0 for Dryden, which is exact).
  double max_log_error = 0.0;
  double fit_band_max = 0.0;  ///< upper end of the fitted band in u (lower end 1e-3)
  /// integral of |R(ju)|^2 over 0..inf divided by pi: filter variance / sigma^2.
  double variance_ratio = 1.0;
  std::string description;
};

/// Dryden: exact (zeros {1/sqrt 3}, poles {1, 1}). von Karman: a least-squares fit of order
/// `order` (poles; order - 1 zeros) of ln F on u in [1e-3, 10^min(order, 4)], 60 points per
/// decade, by Levenberg-Marquardt in the log of the corner frequencies; the result is computed
/// once per order and cached (thread-safe). @throws InputError for order outside 1..12.
const RationalShape& rational_shape(SpectrumKind kind, int order);

/// Shaping filter x_f' = A x_f + B n, w_g = C x_f (no feed-through), with
/// H(s) = sigma sqrt(L/V) R(s L / V), driven by unit white noise (see file comment), built as a
/// cascade of first-order sections (well conditioned for widely spread corners).
struct ShapingFilter {
  Matrix A;  ///< order x order
  Matrix B;  ///< order x 1
  Matrix C;  ///< 1 x order
  const RationalShape* shape = nullptr;
};

/// @throws InputError from validate() or rational_shape().
ShapingFilter shaping_filter(const Turbulence& t, int von_karman_order);

}  // namespace ase
