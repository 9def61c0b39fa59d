#pragma once
/// @file
/// Fan (Campbell) diagram: modes of a rotating beam over a rotor-speed sweep, each branch
/// tracked from one speed to the next by the modal assurance criterion (MAC) so that it keeps
/// its number through frequency crossings.

#include <string>
#include <vector>

#include "asekit/structure/modal_analysis.hpp"

namespace ase {

/// One branch at one speed.
struct FanPoint {
  double rotor_speed = 0;   ///< rad/s
  int mode = 0;             ///< branch number, 1-based, fixed along the sweep
  double frequency = 0;     ///< rad/s
  double damping = 0;       ///< ratio
  std::string type;
  double mac = 1;           ///< MAC with the same branch at the previous speed (1 at the first)
};

struct FanPlot {
  std::vector<double> speeds;
  std::vector<FanPoint> points;   ///< speed-major, branch-minor
  int branches = 0;
  std::vector<std::string> warnings;  ///< low-confidence matches (MAC < 0.8) and solver notes
};

/// Computes options.count branches over `speeds`, the modes at each speed in parallel on
/// `threads` threads (0 = hardware concurrency). Each branch is matched among the lowest
/// 2 count + 4 modes of the next speed by the optimal MAC assignment of
/// analysis/mode_tracking.hpp (largest total MAC, pairs of MAC >= 0.5); a branch left without a
/// match has left that window and ends there (with a warning).
FanPlot fan_plot(const BeamMatrices& beam, const std::vector<double>& speeds,
                 const ModeOptions& options, int threads = 0);

}  // namespace ase
