#pragma once
/// @file
/// Campbell specifications (docs/periodic.md, "Campbell spec"): a YAML or JSON file naming the
/// operating parameter, an optional MAC threshold and the points, each a `value` and the model
/// files of that point (relative to the spec file), read into the arguments of campbell().

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "asekit/periodic/campbell.hpp"

namespace ase {

struct CampbellSpec {
  std::string parameter = "wind_speed";  ///< name of the parameter column
  double mac_threshold = 0.7;            ///< CampbellOptions::mac_threshold
  std::vector<CampbellPoint> points;     ///< models read (io/model_file.hpp), in file order
};

/// Reads the spec and every point's models. `on_point(i, n)` (optional) is called after point
/// i (0-based) of n has been read, for progress. Cost: reading the model files. Throws
/// InputError naming the file and the key (`/points/2/value`) when the spec is malformed, and
/// the readers' InputError for a model file.
CampbellSpec read_campbell_spec(const std::filesystem::path& file,
                                const std::function<void(std::size_t, std::size_t)>& on_point = {});

}  // namespace ase
