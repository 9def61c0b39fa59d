#pragma once
/// @file
/// Gust runs as result tables (docs/gust.md): what `ase-gust` does, as one library call. A run
/// opens its plant (a state-space file, or a model file of a re-linearizable kind linearized at
/// an operating point through the same relinearizer as ase-rlocus and ase-tune,
/// kinds/model_kinds.hpp), cuts the gust plant (analysis/gust_plant.hpp) and runs continuous
/// turbulence (analysis/gust_rms.hpp), 1-cos gusts (analysis/gust_discrete.hpp) or a study file
/// (a grid of plants, operating points and turbulence cases, analysis/gust_study.hpp).
///
/// Tables (column names are the CSV header; docs/gust.md lists them with units):
/// - continuous, main table `rms`: output, unit, rms, abar, n0, rate_rms, method, rms_lyapunov,
///   rms_frequency, rms_rel_diff; with `covariance`: table `covariance` (kind, output, one
///   column per output; rows of the covariance then the correlation); with `psd_points > 0`
///   and `psd`: table `psd` (omega_rad_s, freq_hz, gust_psd, psd_<output>...);
/// - discrete, main table `cases`: output, unit, H_m, u_ds, peak_max, time_of_max, peak_min,
///   time_of_min, critical; table `peaks` (output, unit, peak, critical_H_m, time_s); with
///   `histories`: table `histories` (H_m, time_s, gust_m_s, one column per output);
/// - study, main table `cases`: case, plant, at, spectrum, scale_length, sigma, velocity, then
///   the continuous columns, then error (one row per case and output; a failed case has one row
///   with its message).
/// An infinite value (n0 or rate_rms of an output with a white rate) is the text `inf`.
/// Metadata: the inputs (model, spectrum, velocity, gust input, ...) and notes (keys note,
/// note_2, ...): a turbulence speed that differs from the plant's operating-point airspeed V,
/// a gust roll-off, states removed that still drive kept ones, failed study cases. A tool
/// prints the notes on stderr.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "asekit/analysis/gust_discrete.hpp"
#include "asekit/analysis/gust_rms.hpp"
#include "asekit/core/result_table.hpp"

namespace ase {

struct GustRunSpec {
  std::string plant;  ///< state-space file, or model file of a re-linearizable kind
  std::string at;     ///< operating point of a model-file plant ("V=150,altitude=3000")
  GustPlantOptions plant_options;
  std::string spectrum = "vonkarman";  ///< dryden or vonkarman (spectrum_from_string)
  double scale_length = 762.0, sigma = 1.0;
  double velocity = 0.0;  ///< turbulence speed, m/s; 0: the plant's operating-point V
  GustOptions options;
  bool covariance = false;  ///< continuous: add the `covariance` table
  int psd_points = 0;       ///< continuous: > 0 adds the `psd` table on that many points
  /// Discrete 1-cos gusts instead of continuous turbulence.
  bool discrete = false;
  std::string gradients;  ///< H values: "9,50,107" or START:STEP:STOP; empty: the default set
  double u_ref = 0.0;     ///< m/s EAS; 0: cs25_reference_gust_velocity(altitude)
  double altitude = 0.0;  ///< m, for the default U_ref
  bool at_vd = false;     ///< halve U_ref (V_D)
  double f_g = 1.0, density_ratio = 1.0, dt = 0.0, t_end = 0.0;
  bool histories = false;  ///< discrete: add the `histories` table
};

/// The plant a gust run studies: a model file of a re-linearizable kind (kind: aeroelastic or
/// rotor) linearized at `at` (model_point(), the plant `ase-linearize MODEL --at` writes), any
/// other file read as a state-space model.
/// @throws InputError for a non-empty `at` with a state-space file (names the kinds that take
/// one), or as the readers and the model's linearize().
StateSpace read_gust_model(const std::filesystem::path& path, const std::string& at);

/// Runs the continuous or discrete case of `spec` on its plant. Cost: one gust_response() or
/// discrete_gust_response() of the plant (docs/gust.md).
/// @throws InputError / SignalError / NumericalError as read_gust_model(), extract_gust_plant(),
/// gust_response() (an unstable plant: "unstable at this condition", RMS undefined) and
/// discrete_gust_response().
ResultDocument run_gust(const GustRunSpec& spec);

/// Runs the study file (YAML, docs/gust.md "Studies"): keys plants, at, spectra, scale_lengths,
/// sigmas, velocities (scalars or lists: the grid), outputs, gust_input, exclude_states, method,
/// vk_order; `defaults` supplies what the file does not set (a CLI's options). Plants resolve
/// relative to the study file; a model-file plant is linearized at every operating point of
/// `at`. Cases run on `threads` workers (0: all cores); `progress(done, total)` may be empty.
/// A failed case records its message in `error` and the others go on.
/// @throws InputError for a bad file (file:line:col, unknown keys listed) or a plant that
/// cannot be read.
ResultDocument run_gust_study_file(const std::filesystem::path& study, GustRunSpec defaults,
                                   int threads = 0,
                                   const std::function<void(int, int)>& progress = {});

}  // namespace ase
