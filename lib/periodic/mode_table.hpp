#pragma once
/// @file
/// Mode tables of periodic-system analyses: one row per mode (complex pairs once, with the
/// eigenvalue of positive imaginary part), with frequency, damping, the method that found it
/// and its dominant degrees of freedom.
///
/// dominant_dofs: the states whose share |v_i|^2 / sum_j |v_j|^2 of the mode shape is largest
/// (rate states of second-order DOFs are left out; their share follows the displacement), as
/// "name 62%; name 20%". MBC cyclic cos/sin states of one set are combined into one entry
/// named "<base>.cyclic<k> progressive" or "regressive". For the mode e^{lambda t} v with
/// Im(lambda) = omega > 0 the pair whirls forward (with the rotor) when Im(v_sin conj(v_cos)) < 0,
/// at the signed whirl rate W = omega (forward) or -omega (backward). A blade pattern of
/// rotating-frame frequency omega_r >= 0 appears in harmonic k as the progressive whirl
/// W = k Omega + omega_r and the regressive whirl W = k Omega - omega_r, so with the rotor speed
/// known the pair is progressive when W >= k Omega (a soft in-plane rotor, omega_r < Omega, has a
/// regressive lag mode that whirls forward); without it, progressive means a forward whirl.

#include <complex>
#include <string>
#include <vector>

#include "asekit/core/result_table.hpp"
#include "asekit/core/state_space.hpp"
#include "asekit/periodic/floquet.hpp"

namespace ase {

struct ModeRow {
  int mode = 0;  ///< 1-based, in order of increasing frequency
  std::complex<double> eigenvalue;  ///< 1/s (Floquet: resolved exponent)
  double freq_hz = 0.0;             ///< |lambda| / (2 pi)
  double damping = 0.0;             ///< -Re(lambda) / |lambda|
  std::string method;               ///< "eigen", "mbc-average", "floquet", ...
  std::string dominant_dofs;
  ComplexVector shape;              ///< eigenvector (Floquet: periodic shape at psi = 0)
};

/// Shares of the dominant DOFs of a shape, formatted as documented above (at most `count`
/// entries, entries below 5 % dropped). `frequency` = Im(lambda) (rad/s) and `rotor_speed`
/// (rad/s) name the cyclic whirls as documented above (0: by whirl direction only).
std::string dominant_dofs(const ComplexVector& shape, const SignalList& states, int count = 3,
                          double frequency = 0.0, double rotor_speed = 0.0);

/// Eigen-analysis of a time-invariant model (rotor speed for the whirl names from its operating
/// point, op::rotor_speed).
std::vector<ModeRow> eigen_modes(const StateSpace& model, const std::string& method);

/// Rows of a Floquet result; `states` names the coordinates of the analysed model.
std::vector<ModeRow> floquet_modes(const FloquetResult& result, const SignalList& states,
                                   const std::string& method);

/// The rows as the result table `modes` (core/result_table.hpp; written by
/// io/result_writer.hpp as text, CSV or JSON): columns mode, freq_hz (Hz), damping, method,
/// dominant_dofs, real, imag (1/s), the vocabulary of docs/tools.md. Cost O(rows); no throws.
ResultTable mode_table(const std::vector<ModeRow>& rows);

}  // namespace ase
