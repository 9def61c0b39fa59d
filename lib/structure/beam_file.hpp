#pragma once
/// @file
/// Structure model files: YAML (docs/structure.md, "Model file") and, as a convenience, RCAS
/// property data files (Bir, NREL/TP-500-35328, 2005, Appendix A). Errors name the file, line and
/// column, the key, the value found and what was expected.

#include <filesystem>
#include <string>

#include "asekit/structure/beam_model.hpp"
#include "asekit/structure/modal_model.hpp"

namespace ase {

/// A beam model file with the analysis defaults it may carry (`modes:` block).
struct BeamFile {
  BeamModel beam;
  BeamModeSelection selection;  ///< modes: {count, types, min_frequency, max_frequency}
};

/// True when a YAML/JSON file is a structure model by the one kind rule of io/document.hpp
/// (`kind: structure`, or no `kind:` and a top-level `structure` key): an aeroelastic model file,
/// which has a `structure:` block, is not one.
bool is_structure_file(const std::filesystem::path& path);

/// Reads a YAML structure model. Throws InputError (file, line, column, key, value, expected).
BeamFile read_beam_file(const std::filesystem::path& path);

/// Reads an RCAS property data file into `props` (and reference_length into `lref` when the
/// file has REFLENGTH). Keys: REFLENGTH BSTRUCTW BMPL BEIYY BEIZZ BEIYZ BGJ BEA BKMYY BKMZZ
/// BKMYZ BCGOFF BCGOFFZ BTOFFY BTOFFZ BYMODUL BSMODUL BMISC (NREL/TP-500-35328). BTOFFY/Z set both
/// the tension-centre and elastic-axis offsets. Unknown keys and a non-zero BKMYZ throw.
void read_rcas_properties(const std::filesystem::path& path, SectionTables& props, double& lref);

}  // namespace ase
