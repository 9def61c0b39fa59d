#include "asekit/structure/fan_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "asekit/analysis/mode_tracking.hpp"
#include "asekit/core/error.hpp"
#include "asekit/linalg/blas_threads.hpp"
#include "asekit/linalg/parallel_for.hpp"

namespace ase {

FanPlot fan_plot(const BeamMatrices& beam, const std::vector<double>& speeds,
                 const ModeOptions& options, int threads) {
  if (speeds.empty()) throw InputError("fan plot: no rotor speeds");
  FanPlot fp;
  fp.speeds = speeds;
  ModeOptions o = options;
  const int branches = std::min(options.count, beam.size());
  o.count = std::min(2 * options.count + 4, beam.size());
  std::vector<BeamModalResult> results(speeds.size());
  parallel_for(speeds.size(), threads,
               [&](std::size_t i) { results[i] = compute_modes(beam, speeds[i], o); });
  fp.branches = branches;
  std::vector<ComplexVector> prev;
  std::vector<bool> ended(static_cast<std::size_t>(branches), false);
  for (std::size_t s = 0; s < speeds.size(); ++s) {
    const auto& modes = results[s].modes;
    for (const auto& w : results[s].warnings)
      if (std::find(fp.warnings.begin(), fp.warnings.end(), w) == fp.warnings.end())
        fp.warnings.push_back(w);
    std::vector<int> pick(static_cast<std::size_t>(branches), -1);
    std::vector<double> score(static_cast<std::size_t>(branches), 1.0);
    if (s == 0) {
      for (int b = 0; b < branches && b < static_cast<int>(modes.size()); ++b)
        pick[static_cast<std::size_t>(b)] = b;
    } else {
      // Optimal assignment on the MAC matrix of the open branches (mode_tracking.hpp).
      std::vector<int> open;
      std::vector<ComplexVector> open_shapes, shapes;
      for (int b = 0; b < branches; ++b)
        if (!ended[static_cast<std::size_t>(b)]) {
          open.push_back(b);
          open_shapes.push_back(prev[static_cast<std::size_t>(b)]);
        }
      for (const BeamMode& md : modes) shapes.push_back(md.shape);
      const Matrix macs = mac_matrix(open_shapes, shapes);
      const TrackAssignment a = assign_tracks(macs, 0.5);
      for (std::size_t k = 0; k < open.size(); ++k) {
        const int m = a.mode_of_track[k];
        if (m < 0) continue;
        pick[static_cast<std::size_t>(open[k])] = m;
        score[static_cast<std::size_t>(open[k])] = macs(static_cast<Eigen::Index>(k), m);
      }
    }
    prev.resize(static_cast<std::size_t>(branches));
    for (int b = 0; b < branches; ++b) {
      const int m = pick[static_cast<std::size_t>(b)];
      if (m < 0) {
        if (!ended[static_cast<std::size_t>(b)]) {
          std::ostringstream os;
          os << "branch " << b + 1 << " ends at rotor_speed " << speeds[s]
             << ": no computed mode matches it (MAC < 0.5); raise --count to follow it";
          fp.warnings.push_back(os.str());
        }
        ended[static_cast<std::size_t>(b)] = true;
        continue;
      }
      const BeamMode& md = modes[static_cast<std::size_t>(m)];
      prev[static_cast<std::size_t>(b)] = md.shape;
      fp.points.push_back({speeds[s], b + 1, md.frequency, md.damping, md.type,
                           score[static_cast<std::size_t>(b)]});
      if (score[static_cast<std::size_t>(b)] < 0.8) {
        std::ostringstream os;
        os << "branch " << b + 1 << " at rotor_speed " << speeds[s]
           << ": low-confidence match (MAC " << score[static_cast<std::size_t>(b)] << ")";
        fp.warnings.push_back(os.str());
      }
    }
  }
  return fp;
}

}  // namespace ase
