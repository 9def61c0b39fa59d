#pragma once
/// @file
/// The setup of ase-dlm as one library call (the tool and the Python package call it): the
/// Nastran deck's panels, splines and control surfaces with the mode shapes as a DlmModel, the
/// (Mach, k) pairs (the deck's MKAERO cards, or given) and the kernel options. The forces are
/// then dlm_gaf_set / dlm_generalized_forces (panel/dlm_gaf.hpp).

#include <filesystem>
#include <string>
#include <vector>

#include "asekit/aero/gaf_file.hpp"
#include "asekit/panel/aic.hpp"
#include "asekit/panel/dlm_gaf.hpp"

namespace ase {

/// What ase-dlm's options say.
struct DlmRun {
  std::filesystem::path deck;      ///< Nastran bulk data (INCLUDE files followed)
  std::filesystem::path modes;     ///< mode shapes: .f06, .pch or .csv (io/mode_shapes.hpp)
  std::vector<double> machs, ks;   ///< together: replace the deck's MKAERO pairs (mkaero_pairs)
  std::string kernel = "quartic";  ///< quartic or parabolic
  std::string integrals = "desmarais";  ///< desmarais or laschka
  int threads = 0;                      ///< 0: all cores
  bool gust = true;                     ///< the gust column of the deck's GUST card
};

struct DlmSetup {
  DlmModel model;  ///< its warnings: unknown or ignored cards
  std::vector<MachK> pairs;
  DlmOptions options;
};

/// @throws InputError for a bad deck or mode file (file, card and field named), machs without
///   ks or the reverse, no pairs at all (no MKAERO card and none given), an unknown kernel or
///   integral rule. Cost: reading the files and building the splines.
DlmSetup dlm_setup(const DlmRun& run);

}  // namespace ase
