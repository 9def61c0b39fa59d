#pragma once
/// @file
/// The tuning specification of ase-tune (docs/control.md, "Tuning file") in three steps, each a
/// library call:
///
///   TuningSpec  spec  = read_tuning_spec("tune.yaml");          // data only, locations kept
///   TuningStudy study = build_tuning_study(spec, open_model);    // plants -> TuningProblem
///   TuningResult r    = solve(study.problem, study.solver);      // control/tuning_solvers.hpp
///   ResultDocument doc = tuning_report(study, &r);               // tables (core/result_table)
///   write_tuning_files(study, r);                                // history, closed loops, ...
///
/// The reader is the project's one structured-file reader (io/document.hpp): unknown keys are
/// errors listing the allowed keys, counts are checked integers, messages name the file, line,
/// column and key. Signal weights and limits (`performance`, `effort`, `constraints/rms`) and
/// operating-point parameters are kept in name order (the order of their rows in the tuning
/// problem, unchanged from earlier versions).
///
/// The builder needs a model-file opener only for `model:` plants (re-linearizable model files,
/// analysis/relinearizable.hpp); the tool passes kinds/model_kinds.hpp open_relinearizable, so
/// this domain does not depend on the model kinds.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "asekit/analysis/relinearizable.hpp"
#include "asekit/control/gust_shaping.hpp"
#include "asekit/control/tuning_solvers.hpp"
#include "asekit/core/result_table.hpp"
#include "asekit/core/state_space.hpp"
#include "asekit/io/document.hpp"

namespace ase {

/// `name: value` of a mapping (a signal weight, an RMS limit, an operating-point parameter).
struct NamedValue {
  std::string name;
  double value = 0;
  SourceRef ref;  ///< the key in the file, for messages of the builder
};

/// One entry of `plants:`: a state-space `file`, or a re-linearizable `model` file with
/// `operating_points` (one plant per point).
struct TuningPlantSpec {
  std::string name;            ///< as given; "" = the file's stem (a `model:` plant: the point)
  std::filesystem::path file;  ///< relative names resolved against the tuning file's folder
  std::filesystem::path model;
  std::vector<std::vector<NamedValue>> operating_points;  ///< each in parameter-name order
  std::optional<double> velocity;  ///< turbulence airspeed of this plant (with `gust:`)
  double weight = 1;
  SourceRef ref;
};

struct TuningGainSpec {
  bool lqr_start = false;  ///< `start: lqr` (full-state LQR of the first plant)
  std::optional<Eigen::MatrixXd> start, free, lower, upper;  ///< inputs x measured
  SourceRef start_ref;
};

/// Everything a tuning file says, as data.
struct TuningSpec {
  std::filesystem::path file;
  std::vector<TuningPlantSpec> plants;
  std::optional<std::filesystem::path> actuator;  ///< state-space file in series at the inputs
  std::vector<std::string> measured, inputs;
  std::optional<GustShaping> gust;
  std::vector<NamedValue> performance, effort, rms_limits;
  double disturbance_intensity = 1;
  TuningGainSpec gain;
  std::vector<ControllerElement> elements;  ///< signals resolved against measured / inputs
  Aggregate aggregate = Aggregate::sum;
  std::optional<double> gain_margin;  ///< factor > 1
  std::optional<DampingRequirement> damping;
  SolverOptions solver;
  std::filesystem::path history, parameters_mat, controller, closed_loop;  ///< "" = none
  SourceRef root;
};

/// Reads a tuning file (YAML or JSON, `kind: tuning` or no kind).
/// @throws InputError "file:line:col: key '/a/b': found X, expected Y" for a syntax error, an
///   unknown key, a value of the wrong type, a count that is not a positive integer
///   (`max_iterations`, `starts`, `gust/order`), an element naming an unknown signal.
/// Cost: linear in the file size; no plant is read.
TuningSpec read_tuning_spec(const std::filesystem::path& path);
/// The same from a parsed document (Document::parse: a specification built in memory, e.g. a
/// Python dict as JSON); relative file names resolve against the folder of doc.path(), the
/// messages name doc.path() as the file.
TuningSpec read_tuning_spec(const Document& doc);

/// Opens a re-linearizable model file; `first_parameter` is the first parameter an operating
/// point gives (kinds/model_kinds.hpp open_relinearizable has this signature).
using ModelOpener = std::function<std::unique_ptr<RelinearizableModel>(
    const std::filesystem::path& model, const std::string& first_parameter)>;

/// The tuning problem with what the report and the output files need.
struct TuningStudy {
  TuningProblem problem;
  SolverOptions solver;
  std::vector<std::string> measured, inputs;
  std::vector<std::string> z_names;  ///< performance outputs then effort inputs (rows of Cz)
  std::vector<StateSpace> models;    ///< the plants as tuned (actuator and gust filter added)
  std::filesystem::path history, parameters_mat, controller, closed_loop;
};

/// Reads the plants (state-space files; model files linearized at every operating point through
/// `open_model`), adds the actuator and the gust filter, selects the signals, adds the loop-gain
/// copies of `gain_margin` (weight 0, stability and damping only) and the start gain (the LQR
/// design of the first plant for `start: lqr`). A plant without a name is called by its file's
/// stem (`file: models/wing.yaml` -> `wing`), a model plant by its point (`V=120,rho=1.1`,
/// `NAME@V=120` with a name).
/// @throws InputError for a missing signal (the message lists the plant's signals), an unknown
///   operating-point parameter (the model's parameters are listed), a measured output with a
///   feedthrough from a tuned input, an output with a disturbance feedthrough in the cost or
///   the RMS limits, `start: lqr` without full-state measurements, a `model:` plant when
///   `open_model` is empty. Cost: one linearization per operating point, one LQR at most.
TuningStudy build_tuning_study(const TuningSpec& spec, const ModelOpener& open_model = {});

/// The report as tables: `plants` (stage before/after, plant, cost, stability, largest real
/// part, damping in the band and its constraint), `signals` (RMS of every weighted and limited
/// signal), `poles` (closed-loop eigenvalues: freq_hz = |lambda|/2pi, damping), and with a
/// result `parameters` (the tuned K and element parameters) and `constraints` (names and values,
/// <= 0 feasible); metadata: solver status, success, evaluations, start violations and, for an
/// infeasible problem, the violated constraint. Without a result only the `before` rows.
ResultDocument tuning_report(const TuningStudy& study, const TuningResult* result);

/// The tuned parameters as YAML that a tuning file's `gain:` / `elements:` entries take
/// (`parameters: {K: [[...]], "NAME": {kind: ..., ...}}`), then objective, constraints and
/// status; names are quoted (YAML double-quoted scalars), numbers in shortest round-trip form.
void write_tuned_parameters(std::ostream& out, const TuningStudy& study, const TuningResult& r);

/// The output files the tuning file asks for: `history` (CSV), `parameters_mat` (.mat), and
/// when the solver succeeded `controller` (state-space file) and `closed_loop` (one file per
/// plant, `{plant}` replaced by the plant's name). Atomic writes.
/// @throws InputError when `closed_loop` has no `{plant}` for several plants, or two plants
///   have the same name.
void write_tuning_files(const TuningStudy& study, const TuningResult& r);

/// LQR reference design of a state-space file (ase-tune --lqr): u = K x with diagonal weights.
/// @throws InputError when the weight counts are not the state / input counts.
Eigen::MatrixXd lqr_design(const StateSpace& plant, const std::vector<double>& q,
                           const std::vector<double>& r);

/// LQG reference controller of a state-space file (ase-tune --lqg) between the named measured
/// outputs and driven inputs, written as a tuning file's `elements:` entry (YAML) to `out`.
/// @throws InputError for unknown signals or weight counts that do not match.
void write_lqg_element(std::ostream& out, const StateSpace& plant, const std::string& label,
                       const std::vector<std::string>& measured,
                       const std::vector<std::string>& inputs, const std::vector<double>& q,
                       const std::vector<double>& r, const std::vector<double>& qn,
                       const std::vector<double>& rn);

/// A YAML double-quoted scalar of `text` (`"a\"b"`), for names in written YAML.
std::string yaml_quote(const std::string& text);

}  // namespace ase
