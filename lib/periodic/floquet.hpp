#pragma once
/// @file
/// Floquet analysis of x' = A(psi) x, psi = Omega t, period T = 2 pi / Omega.
///
/// The monodromy matrix Phi(T, 0) = Phi_{p-1} ... Phi_0 is never formed: the periodic Schur
/// form of the product of the p step transition matrices (periodic_schur.hpp) gives the
/// characteristic multipliers mu_i as logarithms, so multipliers of 1e-60 or 1e-300 keep their
/// exact exponent. Characteristic exponents eta_i = log(mu_i) / T are defined modulo j Omega;
/// the ambiguity is resolved from the periodic eigenvector p_i(psi) = exp(-eta_i t) x_i(t):
/// its harmonics c_n (p_i(psi) = sum_n c_n e^{j n psi}) give the participation
///   phi_n = ||c_n|| / sum_m ||c_m||,
/// and the exponent is shifted by j n* Omega, n* the harmonic of largest participation
/// (Bottasso & Cacciola 2015), so that the resolved mode is the one whose periodic shape is
/// mostly constant in the coordinates of the model. Apply MBC first (mbc.hpp) to obtain
/// fixed-frame frequencies for a rotor.
///
/// Frequencies and damping of the resolved exponents: core/frequency_damping.hpp
/// (f = |eta| / (2 pi) Hz, the undamped natural frequency; zeta = -Re(eta) / |eta|).

#include <complex>
#include <vector>

#include "asekit/core/periodic_state_space.hpp"
#include "asekit/periodic/transition.hpp"

namespace ase {

struct FloquetOptions {
  TransitionOptions transition;  ///< azimuth steps and integration tolerance
  /// Harmonics -H..H examined for the participation: at least this many, raised to cover
  /// |lambda(A(0))| / Omega + 3, at most (steps - 1) / 2.
  int max_harmonic = 10;
  bool resolve_frequency = true; ///< shift by j n* Omega (false: principal branch of the log)
};

struct FloquetMode {
  std::complex<double> log_multiplier;  ///< log(mu) = log|mu| + j arg(mu), arg in (-pi, pi]
  std::complex<double> multiplier;      ///< mu (may underflow to 0; log_multiplier does not)
  std::complex<double> exponent;        ///< resolved eta (1/s)
  int harmonic = 0;                     ///< n*: eta = log(mu)/T + j n* Omega
  double frequency_hz = 0.0;
  double damping = 0.0;
  /// Participation of harmonics -H..H (index n + H), summing to 1.
  std::vector<double> participation;
  /// Harmonics of the periodic mode shape (after the shift): column n + H is c_n, so that
  /// p(psi) = sum_n c_n e^{j n psi} and x(t) = e^{eta t} p(psi). Unit max-norm of c_0... scale:
  /// the shape is normalized so that max_psi ||p(psi)||_2 ~ 1 at psi = 0.
  ComplexMatrix shape_harmonics;
};

struct FloquetResult {
  double period = 0.0;  ///< s
  double rotor_speed = 0.0;
  int steps = 0;
  int max_harmonic = 0;
  std::vector<FloquetMode> modes;  ///< ordered by increasing frequency, then damping
};

/// Floquet analysis of x' = A(psi) x with A given as a function of azimuth.
/// @throws NumericalError as step_transition_matrices(), and when a mode (exponent, shape,
/// participation) is not finite (a badly scaled model overflows): never modes of NaN.
FloquetResult floquet(const AzimuthFunction& A, int n, double omega, const FloquetOptions& options = {});

/// Floquet analysis of a sampled periodic model, A(psi) by Fourier interpolation of the samples
/// (fourier.hpp; throws InputError when the azimuths do not cover a revolution evenly).
FloquetResult floquet(const PeriodicStateSpace& model, const FloquetOptions& options = {});

/// Periodic mode shape p(psi) of a mode (sum of its shape harmonics).
ComplexVector periodic_mode_shape(const FloquetMode& mode, double psi);

/// For comparison only: eigenvalues of the explicitly formed monodromy matrix
/// Phi_{p-1} ... Phi_0 (loses strongly damped multipliers in round-off).
std::vector<std::complex<double>> naive_multipliers(const std::vector<Matrix>& steps);

}  // namespace ase
