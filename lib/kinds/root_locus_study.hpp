#pragma once
/// @file
/// Root loci of files: one locus of a plant or model file (ase-rlocus PLANT --sweep ...) and
/// root-locus studies, a grid of such loci from a YAML study file (ase-rlocus --study FILE;
/// docs/analysis-rlocus.md "Studies"). The loci are analysis/root_locus.hpp; this layer opens
/// the files (io/model_file.hpp for plants, open_relinearizable for model files).

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "asekit/analysis/root_locus.hpp"
#include "asekit/core/result_table.hpp"

namespace ase {

/// What one locus needs, as the command line gives it.
struct RootLocusRequest {
  std::filesystem::path model;  ///< plant file (gain sweep) or model file (operating point)
  std::string sweep;            ///< NAME=START:STEP:STOP; NAME `gain` is the loop gain
  bool logarithmic = false;     ///< STEP is a ratio
  std::string feedback;         ///< gain sweeps: parse_feedback() text, empty = SISO y -> u
  std::string at;               ///< operating-point sweeps: fixed values, "V=150,altitude=0"
  RootLocusOptions options;
};

/// The locus of the request: gain_root_locus() on the plant read from `model` when the swept
/// parameter is `gain`, else operating_root_locus() on the model opened by open_relinearizable.
/// Metadata starts with `plant` (the file). Cost and errors: those of the two calls, plus
/// InputError for `at` with a gain sweep or `feedback` with an operating-point sweep.
RootLocusResult root_locus(const RootLocusRequest& request);

/// A study's outcome: one table `cases`, rows in case order: a `crossing` row per crossing, one
/// `least_damped` row per case, an `error` row for a case that failed, a `failed_point` row
/// (value = the parameter, error = the message) for each point of an operating-point sweep
/// where the model could not be linearized (the case goes on). Columns: case, model,
/// feedback (gain studies), one column per `at` dimension, parameter, row, branch, value, real,
/// imag, freq_hz, damping, direction (to_unstable | to_stable), error.
struct RootLocusStudyResult {
  ResultDocument document;
  std::size_t cases = 0, crossings = 0, failed = 0;
  std::size_t failed_points = 0;  ///< failed_point rows over all cases
  /// One line for a tool's stderr: cases, crossings, failures.
  std::string summary() const;
};

/// Runs the study file: keys models (list of files, relative to the study file), sweep
/// (NAME=START:STEP:STOP), log (true|false), feedback (list; gain studies), at (mapping of
/// parameter names to a value or a list: grid dimensions; operating-point studies),
/// refine_depth (0..20). Cases (models x feedbacks x at grid) run on `threads` workers
/// (analysis/study.hpp), each sweep single-threaded; a failing case is recorded, not fatal.
/// `progress(done, total)` after each case (may be empty).
/// @throws InputError for unknown keys, bad values or a missing models/sweep key (file, line,
/// column, key), for `at` in a gain study or `feedback` in an operating-point study.
RootLocusStudyResult root_locus_study(const std::filesystem::path& file, int threads = 0,
                                      const std::function<void(int, int)>& progress = {});

}  // namespace ase
