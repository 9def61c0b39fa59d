#pragma once
/// @file
/// The structural path of `ase-modes` / `ase-beam`: modes of a structure model file at one
/// rotor speed or over a sweep (fan plot), written as a table, CSV or JSON, and the modal model
/// exported in any writable model format (.mat, .yaml, .json, ...). docs/structure.md.

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace ase::structure {

struct StructuralRun {
  std::filesystem::path model;       ///< YAML structure model
  std::string sweep;                 ///< "rotor_speed=START:STEP:STOP" or empty
  std::optional<double> rotor_speed; ///< overrides the file's rotation speed (rad/s)
  std::string format = "table";      ///< table, csv or json
  std::optional<int> count;          ///< modes (branches); default from the file's modes: block
  std::string method = "auto";       ///< auto, dense or sparse
  std::filesystem::path export_path; ///< modal model file (extension picks the format)
  int threads = 0;                   ///< sweep threads (0 = all cores)
};

/// Runs the analysis and writes the report to `out`. Throws InputError on bad input (sweep
/// syntax, step 0, unknown format or method) naming the option and value.
/// Returns the warnings (rigid-body modes, low-confidence MAC matches) for the tool's stderr.
std::vector<std::string> run_structural_modes(const StructuralRun& run, std::ostream& out);

}  // namespace ase::structure
