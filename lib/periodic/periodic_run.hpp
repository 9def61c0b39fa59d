#pragma once
/// @file
/// What ase-periodic does, as two library calls (the tool and the Python package call them):
/// multi-blade coordinates, azimuth averaging and Floquet analysis of a model file (or the
/// OpenFAST .lin files of one operating point), and the Campbell table of a spec file
/// (docs/periodic.md).

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "asekit/core/result_table.hpp"
#include "asekit/io/model_file.hpp"

namespace ase {

/// ase-periodic FILES --mbc --average --floquet --blades N --steps S.
struct PeriodicRun {
  std::vector<std::filesystem::path> files;  ///< one model file or the .lin files of one point
  bool mbc = false, average = false, floquet = false;
  int blades = 0;   ///< 0: the largest blade index of the signals
  int steps = 360;  ///< azimuth steps of the Floquet transition matrix
};

struct PeriodicRunResult {
  /// The model ase-periodic -o writes: the averaged model with `average`, else the (MBC)
  /// periodic model; a time-invariant input (one file, parked rotor) gives its MBC form or itself.
  AnyModel model;
  /// With `average` or `floquet`: the mode table (periodic/mode_table.hpp; rows of the average
  /// first, then the Floquet rows).
  std::optional<ResultTable> modes;
  /// E.g. the arithmetic average of an MBC model on uneven azimuths.
  std::vector<std::string> warnings;
};

/// @throws InputError for no file, nothing to do (no mbc, average or floquet), unreadable files,
///   uneven azimuths for a rotating-frame average, signals without blade tags for mbc.
/// Cost: MBC O(samples n^2); Floquet `steps` steps of the transition matrix, O(steps n^3).
PeriodicRunResult run_periodic(const PeriodicRun& run);

/// ase-periodic --campbell SPEC [--blades N] [--floquet] [--steps S].
struct CampbellRun {
  std::filesystem::path spec;  ///< YAML spec of operating points (docs/periodic.md)
  int blades = 0;
  bool floquet = false;
  int steps = 360;
  /// Called after point i (0-based) of n has been read (may be empty); it may throw Cancelled
  /// (core/cancellation.hpp).
  std::function<void(std::size_t, std::size_t)> progress;
};

/// The table `campbell` (periodic/campbell.hpp campbell_table) with the spec's parameter column.
/// @throws InputError for a bad spec or model file, points with different states.
ResultTable run_campbell(const CampbellRun& run);

}  // namespace ase
