#pragma once
/// @file
/// External mass and stiffness matrices (a Nastran or other FE export in Matrix Market form)
/// reduced to a modal model through the same eigen path as the beams.

#include <filesystem>

#include "asekit/structure/modal_model.hpp"

namespace ase {

/// Reads M and K (Matrix Market, general or symmetric), checks sizes and symmetry (relative
/// 1e-10; the message names the file and the worst entry), and builds the modal model.
/// Throws InputError on bad files or sizes.
ModalModel modal_model_from_matrix_market(const std::filesystem::path& mass,
                                          const std::filesystem::path& stiffness,
                                          const BeamModeSelection& select,
                                          const ModeOptions& options = {});

}  // namespace ase
