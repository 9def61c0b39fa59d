#pragma once
/// @file
/// GAF sources (docs/aero.md, "GAF sources"): asekit GAF files (YAML + long-format CSV),
/// strip-theory definitions (YAML), Nastran decks' MKAERO1 / AERO cards, and the conversion of
/// a list of Nastran QHH matrices in MKAERO order into tables.

#include <filesystem>
#include <string>
#include <vector>

#include "aero/gaf_table.hpp"
#include "aero/strip_theory.hpp"

namespace ase {

/// Reads a GAF source: a YAML file with `asekit_gaf: 1` and one of `data:` (CSV table),
/// `strip_theory:` or `op4:`. Paths inside are relative to the YAML file.
/// @throws InputError with file, line and key.
GafSet read_gaf_source(const std::filesystem::path& path);

/// Writes `set` as YAML (metadata) plus `<stem>_data.csv` beside it with columns
/// mach,k,row,column,re,im (row and column by name), shortest round-trip numbers.
void write_gaf_set(const GafSet& set, const std::filesystem::path& yaml_path);

/// The reduced frequencies and Mach numbers of a Nastran deck's MKAERO1 cards (following
/// INCLUDE files), and REFC of its AERO card (0 when absent).
struct NastranAeroCards {
  std::vector<double> mach;  ///< distinct, in order of appearance
  std::vector<double> k;     ///< distinct, in order of appearance (k = omega REFC / (2 V))
  double refc = 0.0;
};
NastranAeroCards read_nastran_aero_cards(const std::filesystem::path& bdf);

/// Tables from Nastran QHH matrices listed in MKAERO order (all k of the first Mach, then the
/// next Mach). The reference length is REFC, a chord (k = omega REFC / (2 V)).
/// @throws InputError when the matrix count is not mach.size() * k.size() or a matrix is not
///   square.
GafSet gaf_set_from_qhh_matrices(const std::vector<ComplexMatrix>& matrices,
                                 const std::vector<double>& mach, const std::vector<double>& k,
                                 double refc, const std::string& source);

/// Strip-theory model from the `strip_theory:` block of a GAF YAML file (exposed for models
/// that build their own k lists).
StripModel read_strip_model(const std::filesystem::path& yaml_path, std::vector<double>* k = nullptr);

}  // namespace ase
