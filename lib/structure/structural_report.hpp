#pragma once
/// @file
/// The structural path of `ase-modes` / `ase-beam`: modes of a structure model file at one
/// rotor speed or over a sweep (fan plot) as a result table, and the modal model exported in
/// any writable model format (.mat, .yaml, .json, ...). docs/structure.md "Tool".

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "asekit/core/result_table.hpp"

namespace ase {

struct StructuralRun {
  std::filesystem::path model;        ///< YAML structure model
  std::string sweep;                  ///< "rotor_speed=START:STEP:STOP" or empty
  std::optional<double> rotor_speed;  ///< overrides the file's rotation speed (rad/s)
  std::optional<int> count;           ///< modes (branches); default from the file's modes: block
  std::string method = "auto";        ///< auto, dense or sparse
  std::filesystem::path export_path;  ///< modal model file (extension picks the format)
  int threads = 0;                    ///< sweep threads (0 = all cores)
};

struct StructuralModes {
  /// Tool "ase-beam"; metadata model, source, method, dofs; one table "modes" with the columns
  /// rotor_speed (rad/s), mode, freq_hz, freq_rad_s, damping, type, mac and, at one rotor
  /// speed, part_axial, part_lag, part_flap, part_torsion
  /// (fractions in [0, 1]). docs/structure.md "Tool".
  ResultDocument document;
  std::vector<std::string> warnings;  ///< rigid-body modes, low-confidence MAC matches
};

/// Reads and assembles the model, computes its modes at one speed (with participation) or the
/// fan plot over `run.sweep` (modes tracked by MAC, `run.threads` workers) and writes the
/// modal model to `run.export_path` when given. Cost: one eigen-solution per rotor speed
/// (dense O(n^3) or sparse Lanczos). @throws InputError on bad input (sweep syntax, step 0,
/// count < 1, unknown method) naming the option and value; the reader's errors for the file.
StructuralModes structural_modes(const StructuralRun& run);

}  // namespace ase
