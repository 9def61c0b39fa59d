#pragma once
/// @file
/// What ase-fit computes, as one library call (the tool and the Python package call it): the
/// GAF table of a source file at one Mach number, its rational fit (Roger or minimum state, lag
/// roots given, placed by a rule or optimized) and the fit report.

#include <filesystem>
#include <optional>
#include <string>

#include "asekit/aero/fit_report.hpp"
#include "asekit/aero/gaf_table.hpp"
#include "asekit/aero/rational_fit.hpp"

namespace ase {

struct FitRun {
  std::filesystem::path source;  ///< GAF file (YAML: data, strip_theory or op4; gaf_file.hpp)
  double mach = -1.0;            ///< >= 0: the table at this Mach (linear between tables); required
                                 ///< when the source has several Mach numbers
  FitOptions options;
  bool optimize_lags = false;     ///< optimize the lag roots (NLopt BOBYQA, bounded)
  LagOptimizationOptions bounds;  ///< with optimize_lags
};

struct FitRunResult {
  GafTable table;  ///< the data fitted
  RationalFit fit;
  FitOptions options;  ///< as used (optimized lags filled in)
  FitReport report;
  std::optional<LagOptimizationResult> optimization;  ///< with optimize_lags (its fit = `fit`)
};

/// @throws InputError for a bad source, several Mach numbers without `mach`, a Mach outside the
///   tables, bad options (rational_fit.hpp). Cost: one linear least-squares fit (per lag
///   evaluation when optimizing, at most bounds.max_evaluations).
FitRunResult run_fit(const FitRun& run);

}  // namespace ase
