#pragma once
/// @file
/// Balanced truncation and singular perturbation approximation (SPA) of stable and unstable
/// models. SPA is SLICOT AB09ND. Balanced truncation is SLICOT AB09MD's algorithm assembled
/// from its parts for speed (TB01KD split, SB03OU Gramian factors, the balancing projection of
/// reduce/balancing_projection.hpp); the unit tests check it against AB09MD itself.
///
/// The model G = Gu + Gs is split additively (TB01KD): Gu holds the poles with
/// Re(lambda) >= alpha and is kept exactly; Gs (the ALPHA-stable part, with the feed-through D) is
/// balanced, with Hankel singular values sigma_1 >= ... >= sigma_ns, and truncated (B&T) or
/// residualized (SPA) to order r. Guarantee (Glover; Liu and Anderson for SPA):
///
///     sigma_{r+1} <= ||G - Gr||_inf = ||Gs - Gsr||_inf <= 2 (sigma_{r+1} + ... + sigma_ns).
///
/// SPA also matches the DC gain exactly: Gr(0) = G(0) (when G has no pole at 0).
/// Poles on or near the imaginary axis (rigid-body modes, neutrally stable rotor modes) are
/// handled by alpha < 0: everything with Re(lambda) >= alpha goes to the exact part.

#include <array>
#include <optional>

#include "asekit/linalg/slicot_reduction.hpp"
#include "asekit/reduce/reduction_result.hpp"

namespace ase {

/// Which balancing method.
enum class BalancedMethod {
  truncation,             ///< balanced truncation (B&T), exact at s = infinity
  singular_perturbation,  ///< SPA, exact at s = 0
};

/// Choices of balanced_reduce(). Give exactly one of `order` and `tolerance`.
struct BalancedOptions {
  BalancedMethod method = BalancedMethod::truncation;
  /// square_root: reduced model balanced (Tombs-Postlethwaite); balancing_free (default): the
  /// Varga variant, better conditioned, same transfer function.
  Balancing balancing = Balancing::balancing_free;
  /// Total reduced order r (unstable part included). Must not exceed the minimal order.
  std::optional<int> order;
  /// Keep the stable-part states whose Hankel singular value exceeds this (> 0).
  std::optional<double> tolerance;
  /// Stability boundary, 1/s, <= 0: poles with Re(lambda) >= alpha are kept exactly.
  /// Default: default_alpha(A).
  std::optional<double> alpha;
  bool equilibrate = false;  ///< scale (A,B,C) first (SLICOT TB01ID)
  /// Truncation only: balance the frequency-limited Gramians of the band [w1, w2] rad/s
  /// (0 <= w1 < w2, w2 may be +inf; reduce/frequency_limited.hpp) instead of the ordinary ones.
  /// The result (method "balanced-band") has no a-priori bound (bound = NaN).
  std::optional<std::array<double, 2>> band_rad_s;
};

/// Default stability boundary: -100 sqrt(eps max(1, ||A||_1)). Rigid-body poles (defective
/// eigenvalues at 0) are computed within about sqrt(eps ||A||) of 0, so this puts them in the
/// exact part with a margin of 100.
double default_alpha(const Matrix& A);

/// Reduces `sys` with inputs [u w] (control inputs and disturbances both kept) and all outputs.
/// States of the reduced model: `unstable1..` (the exact part, Schur basis) then `hsv1..hsvR`
/// (balanced coordinates, described with their Hankel singular value).
/// @throws InputError when the model has no input/disturbance or no output, when neither or
///   both of order and tolerance are given, when tolerance <= 0, alpha > 0, order < 0, order >
///   the minimal order of the model, or order < the number of poles with Re >= alpha.
/// @throws NumericalError when SLICOT fails (Schur form, stable/unstable separation, HSV).
ReductionResult balanced_reduce(const StateSpace& sys, const BalancedOptions& options);

}  // namespace ase
