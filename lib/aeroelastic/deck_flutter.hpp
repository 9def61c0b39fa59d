#pragma once
/// @file
/// Flutter of a Nastran bulk-data deck's own flutter cases (docs/panel.md, "ase-flutter on a
/// deck"): the deck's doublet-lattice model (panel/nastran_aero_model.hpp) with the modes of a
/// modes file, the GAFs at every MKAERO1/MKAERO2 pair, and for each FLUTTER card (METHOD PK)
/// and each of its density ratios and Mach numbers a p-k sweep (pk_flutter.hpp) over the FLFACT
/// velocities, with the GAF table interpolated linearly to the card's Mach number between the
/// deck's Mach numbers and in k by the card's IMETH (L linear, S spline), as Nastran's PK does.
/// The structure is the modes file's: M = diag(generalized mass), K = diag(m (2 pi f)^2), no
/// damping (Nastran's case control, SDAMP included, is not read).

#include <filesystem>
#include <string>
#include <vector>

#include "asekit/aeroelastic/aeroelastic_model.hpp"
#include "asekit/aeroelastic/flutter_result.hpp"
#include "asekit/aeroelastic/pk_flutter.hpp"
#include "asekit/core/result_table.hpp"
#include "asekit/io/mode_shapes.hpp"
#include "asekit/panel/nastran_aero_model.hpp"

namespace ase {

/// The modal structure of a modes file: M = diag(m_i), K = diag(m_i (2 pi f_i)^2), C = 0,
/// coordinates "mode<id>". @throws InputError naming the file and mode for a generalized mass
/// <= 0 or a negative frequency.
ModalStructure modal_structure_from_modes(const ModeShapes& modes);

/// One flutter case of the deck (one FLUTTER card at one density and Mach) and its sweep.
struct DeckFlutterCase {
  NastranFlutterCase card;
  FlutterSweep sweep;  ///< over velocity (m/s or the deck's unit), branches = modes
};

struct DeckFlutterOptions {
  DlmOptions dlm;        ///< kernel, integrals, threads of the doublet lattice
  PkOptions pk;          ///< iteration settings; the interpolation in k is the card's IMETH
  DlmProgress progress;  ///< after each (Mach, k) pair of the GAF computation
};

struct DeckFlutter {
  std::string deck, modes;             ///< the files read
  int num_boxes = 0;                   ///< of the lattice
  std::vector<DeckFlutterCase> cases;  ///< in the order of the FLUTTER cards
  std::vector<std::string> warnings;   ///< the deck model's and the modes file's
};

/// Runs every FLUTTER case of `deck` with the modes of `modes` (.f06, .pch or CSV). Cost: the
/// doublet lattice at every MKAERO pair (dlm_gaf_set), then one p-k sweep per case.
/// @throws InputError naming the file for a deck without FLUTTER or MKAERO1/MKAERO2 cards, a
///   case Mach outside the MKAERO Mach numbers, and the errors of read_nastran_aero_model,
///   read_mode_shapes, nastran_dlm_model and pk_flutter; NumericalError from the solves.
DeckFlutter deck_flutter(const std::filesystem::path& deck, const std::filesystem::path& modes,
                         const DeckFlutterOptions& options = {});

/// The cases as result tables: `points` and `crossings` of flutter_tables with three leading
/// columns flutter_id (FLUTTER SID), mach and density (kg/m^3 or the deck's unit), the cases
/// one after the other. Cost linear in the rows; throws nothing but std::bad_alloc.
std::vector<ResultTable> deck_flutter_tables(const DeckFlutter& result);

}  // namespace ase
