#pragma once
/// @file
/// The `cases:` section of a study file (docs/studies.md), one format for every case kind:
///
///     cases:
///       grid: {velocity: [150, 200], scale_length: [100, 762]}   # product, last fastest
///       zip:  {sigma: [1, 2], spectrum: [dryden, vonkarman]}      # paired lists
///       list: [{mass: light}, {mass: heavy}]                      # explicit cases
///       csv:  cases.csv                                           # relative to the study file
///
/// Several entries combine in file order (every case of the first with every case of the
/// next). Parameters keep the file's order; values keep their text as written.

#include "asekit/io/document.hpp"
#include "asekit/study/case_table.hpp"

namespace ase {

/// Builds the case table of `cases`, the `cases` node of a study file read with
/// io/document.hpp (Document::load(file).root()["cases"]). Errors (InputError in io's one
/// format "file:line:col: key '/cases/grid': ..."): no or empty `cases`, an entry other than
/// grid, zip, list or csv (the allowed entries are listed), and every error of the case-table
/// builders (named by the key of the entry).
CaseTable read_study_cases(const Node& cases);

}  // namespace ase
