#pragma once
/// @file
/// A plant driven by continuous turbulence instead of white noise, so that the H2 cost of the
/// tuning problem is the RMS response under Dryden or von Karman turbulence.
///
/// The shaping filter x_f' = A_f x_f + B_f n, w_g = C_f x_f (analysis/gust_spectrum.hpp, unit
/// white noise n, |H|^2 = pi Phi_t) feeds the plant's gust disturbance `g`. When the plant also
/// has the gust's derivatives `g_rate` and `g_accel` (aeroelastic plants, docs/aeroelastic.md),
/// they are folded first by the rule ase-gust uses, fold_gust_derivatives()
/// (analysis/gust_plant.hpp): exact when no output feeds through w_g' or w_g'', else through
/// first-order roll-offs 1/(1 + s/omega_r) (default omega_r = 10 x the largest |eigenvalue| of
/// the plant), which leave the spectrum unchanged below omega_r.
/// The result has the plant's states, then the roll-off states ("gust_rolloff.x1", ...), then
/// the filter's ("gust_filter.x1", ...), the plant's inputs and outputs, and one disturbance
/// `g_white` (unit white noise); the plant's other disturbances are dropped (they are not part
/// of the turbulence model).

#include "asekit/analysis/gust_plant.hpp"
#include "asekit/analysis/gust_spectrum.hpp"
#include "asekit/core/state_space.hpp"

#include <string>

namespace ase {

struct GustShaping {
  std::string input = "gust";   ///< the plant's gust-velocity disturbance
  Turbulence turbulence;  ///< velocity 0 = take V from the plant's operating point
  int order = 3;                ///< von Karman fit order (Dryden is exact, order 2)
  double rolloff = 0;           ///< omega_r in rad/s (0 = automatic)
};

/// Cost: O((n + nf)^2) to assemble, plus fold_gust_derivatives().
/// @throws SignalError when the plant has no disturbance named `input`; InputError when V is
/// neither given nor in the operating point, or from shaping_filter.
StateSpace shape_gust(const StateSpace& plant, const GustShaping& shaping);

}  // namespace ase
