#pragma once
/// @file
/// Aeroelastic model files (YAML, `kind: aeroelastic`, docs/aeroelastic.md): a structural beam
/// model, the strip-theory settings that give its GAF table, and the rational-fit settings.

#include <filesystem>
#include <string>

#include "aero/gaf_table.hpp"
#include "aero/rational_fit.hpp"
#include "aeroelastic/aeroelastic_model.hpp"

namespace ase {

/// Everything an analysis needs: modal structure, tabulated GAFs, their rational fit.
struct AeroelasticSetup {
  std::string name;
  ModalStructure structure;
  GafTable gaf;
  FitOptions fit_options;
  RationalFit fit;
  double density = 1.225;  ///< default density of flutter sweeps (kg/m^3), key `density`
};

/// True when the YAML/JSON file's top level has `kind: aeroelastic`.
bool is_aeroelastic_file(const std::filesystem::path& path);

/// Reads the file, builds the beam's modes, the strip-theory GAF table and the fit.
/// @throws InputError with file, line and key.
AeroelasticSetup read_aeroelastic_file(const std::filesystem::path& path);

}  // namespace ase
