#include "asekit/analysis/root_locus.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "asekit/analysis/locus_continuation.hpp"
#include "asekit/analysis/modes.hpp"
#include "asekit/analysis/tracked_sweep.hpp"
#include "asekit/analysis/transmission_zeros.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/frequency_damping.hpp"
#include "asekit/io/matrix_file.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {
namespace {

/// Dominant-state labels through modes.hpp (participation factors); a member with Im < 0 takes
/// the label of its conjugate.
EigenvalueLabeler dominant_labeler(const SignalList& states, int count) {
  return [states, count](const Matrix& A, const ComplexVector& values) {
    ModalOptions o;
    o.max_dominant = count;
    const ModalResult r = modal_analysis(A, o);
    std::vector<std::string> labels(static_cast<std::size_t>(values.size()));
    if (!r.ok() || r.modes.empty()) return labels;
    for (Eigen::Index k = 0; k < values.size(); ++k) {
      const std::complex<double> z = values(k).imag() < 0 ? std::conj(values(k)) : values(k);
      std::size_t best = 0;
      for (std::size_t m = 1; m < r.modes.size(); ++m) {
        if (std::abs(r.modes[m].eigenvalue - z) < std::abs(r.modes[best].eigenvalue - z)) best = m;
      }
      labels[static_cast<std::size_t>(k)] = dominant_states_text(r.modes[best], states);
    }
    return labels;
  };
}

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(' '), e = item.find_last_not_of(' ');
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
  }
  return out;
}

/// What the sweep of either kind needs.
struct LocusInput {
  StateMatrixFunction a_of_p;
  SignalList states;
  const LoopGainFamily* family = nullptr;  ///< gain loci with continuation
  bool skip_failed_points = false;         ///< operating-point sweeps: record failed points
};

std::string number_text(double v) { return format_double(v); }

/// Row cells built one by one (GCC 12 warns about variant temporaries in braced lists).
struct Row {
  std::vector<TableCell> cells;
  Row& operator<<(double v) {
    if (std::isfinite(v))
      cells.emplace_back(v);
    else
      cells.emplace_back();
    return *this;
  }
  Row& operator<<(long long v) {
    cells.emplace_back(v);
    return *this;
  }
  Row& operator<<(std::string v) {
    cells.emplace_back(std::move(v));
    return *this;
  }
};

ResultTable branches_table(const std::string& parameter, const RootLocusResult& r,
                           const std::vector<double>& grid) {
  ResultTable t("branches", {{parameter, ""},
                             {"point", ""},
                             {"branch", ""},
                             {"real", "1/s"},
                             {"imag", "1/s"},
                             {"freq_hz", "Hz"},
                             {"damping", ""},
                             {"dominant_states", ""}});
  const SweepResult& s = r.sweep;
  const double direction = grid.size() > 1 ? (grid.back() > grid.front() ? 1.0 : -1.0) : 0.0;
  auto label = [&](std::size_t k, Eigen::Index b) {
    return s.labels.empty() ? std::string() : s.labels[k][static_cast<std::size_t>(b)];
  };
  auto eigen_row = [&](double p, const char* point, Eigen::Index b, std::complex<double> z,
                       std::string lab) {
    Row w;
    w << p << std::string(point)
      << static_cast<long long>(r.branch_numbers[static_cast<std::size_t>(b)]) << z.real()
      << z.imag() << natural_frequency_hz(z) << damping_ratio(z) << std::move(lab);
    t.add_row(std::move(w.cells));
  };
  std::size_t next = 0;  // next crossing (they are in sweep order)
  auto crossings_before = [&](double p, std::size_t last_point) {
    while (next < s.crossings.size() && (p - s.crossings[next].parameter) * direction > 0.0) {
      const Crossing& c = s.crossings[next++];
      const double sign =
          s.eigenvalues(static_cast<Eigen::Index>(last_point), c.branch).imag() < 0 ? -1.0 : 1.0;
      eigen_row(c.parameter, "crossing", c.branch, {0.0, sign * c.omega},
                label(last_point, c.branch));
    }
  };
  for (std::size_t k = 0; k < s.parameters.size(); ++k) {
    if (k > 0) crossings_before(s.parameters[k], k - 1);
    const char* point = !s.refined.empty() && s.refined[k] != 0 ? "refined" : "grid";
    for (Eigen::Index b = 0; b < s.eigenvalues.cols(); ++b)
      eigen_row(s.parameters[k], point, b, s.eigenvalues(static_cast<Eigen::Index>(k), b),
                label(k, b));
  }
  if (!s.parameters.empty())
    crossings_before(direction * std::numeric_limits<double>::infinity(), s.parameters.size() - 1);
  return t;
}

ResultTable failed_table(const std::string& parameter, const std::vector<FailedPoint>& failed) {
  ResultTable t("failed_points", {{parameter, ""}, {"point", ""}, {"error", ""}});
  for (const FailedPoint& f : failed) {
    std::vector<TableCell> row;
    row.emplace_back(f.parameter);
    row.emplace_back(std::string(f.refinement ? "refined" : "grid"));
    row.emplace_back(f.message);
    t.rows.push_back(std::move(row));
  }
  return t;
}

ResultTable zeros_table(const ComplexVector& zeros) {
  ResultTable t("zeros", {{"real", "1/s"}, {"imag", "1/s"}, {"freq_hz", "Hz"}, {"damping", ""}});
  for (Eigen::Index k = 0; k < zeros.size(); ++k) {
    const std::complex<double> z = zeros(k);
    Row w;
    w << z.real() << z.imag() << natural_frequency_hz(z) << damping_ratio(z);
    t.add_row(std::move(w.cells));
  }
  return t;
}

bool tracked_sweep(const RootLocusOptions& o) { return o.track > 0 || !o.track_branches.empty(); }

void check_options(const RootLocusOptions& o, bool gain) {
  const bool tracked = tracked_sweep(o);
  if (o.continuation && !gain)
    throw InputError(
        "continuation applies to a gain sweep, not to an operating-point sweep (track "
        "branches instead)");
  if (o.continuation && tracked)
    throw InputError("continuation follows every branch: ask for it or for tracking, not both");
  if (o.track > 0 && !o.track_branches.empty())
    throw InputError("track N least-damped modes or a list of branches, not both");
  for (const int b : o.track_branches)
    if (b < 1) throw InputError("branch number " + std::to_string(b) + ": expected >= 1");
}

RootLocusResult sweep_locus(const LocusInput& in, const SweepRange& range,
                            const RootLocusOptions& o,
                            std::vector<std::pair<std::string, std::string>> metadata) {
  const std::vector<double> values = range.values();
  SweepOptions so;
  so.threads = o.threads;
  so.logarithmic = range.logarithmic;
  so.max_refinement_depth = o.refine_depth;
  so.max_bisections = o.crossing_steps;
  so.progress = o.progress;
  so.skip_failed_points = in.skip_failed_points;
  const bool tracked = o.track > 0 || !o.track_branches.empty();
  if (o.dominant > 0 && !tracked) so.labeler = dominant_labeler(in.states, o.dominant);
  RootLocusResult r;
  r.grid_points = values.size();
  std::string method = "dense";
  std::vector<std::pair<std::string, std::string>> extra;  // method details
  if (o.continuation) {
    ContinuationOptions co;
    co.sweep = so;
    GainLocusResult g = gain_locus_by_continuation(*in.family, values, co);
    r.sweep = std::move(g.sweep);
    r.method_summary = g.continuation.summary();
    method = "continuation";
    const ContinuationReport& c = g.continuation;
    extra = {{"method.whole_locus_dense", c.whole_locus_dense ? "true" : "false"},
             {"method.dense_intervals", std::to_string(c.dense_intervals)},
             {"method.intervals", std::to_string(c.intervals)},
             {"method.basis_condition", number_text(c.basis_condition)}};
  } else if (tracked) {
    TrackOptions to;
    to.sweep = so;
    if (o.track > 0) to.least_damped = o.track;
    for (const int b : o.track_branches) to.branches.push_back(b - 1);
    TrackedSweepResult t = track_eigenvalues(in.a_of_p, values, to);
    r.sweep = std::move(t.sweep);
    for (const int b : t.branches) r.branch_numbers.push_back(b + 1);
    r.method_summary = t.summary();
    method = "tracked";
    std::string list;
    for (const int b : r.branch_numbers) list += (list.empty() ? "" : ",") + std::to_string(b);
    extra = {{"method.branches", list},
             {"method.dense_points", std::to_string(t.dense_points)},
             {"method.factorizations", std::to_string(t.factorizations)}};
  } else {
    r.sweep = sweep_eigenvalues(in.a_of_p, values, so);
  }
  if (r.branch_numbers.empty())
    for (Eigen::Index b = 0; b < r.sweep.eigenvalues.cols(); ++b)
      r.branch_numbers.push_back(static_cast<int>(b) + 1);
  for (const Crossing& c : r.sweep.crossings)
    r.crossings.push_back({range.name, c.parameter,
                           r.branch_numbers[static_cast<std::size_t>(c.branch)], "", c.omega,
                           c.direction, "", c.bracket_low, c.bracket_high});
  r.document.tool = "ase-rlocus";
  metadata.insert(metadata.begin(), {{"parameter", range.name},
                                     {"start", number_text(range.start)},
                                     {"step", number_text(range.step)},
                                     {"stop", number_text(range.stop)},
                                     {"logarithmic", range.logarithmic ? "true" : "false"}});
  metadata.emplace_back("method", method);
  metadata.insert(metadata.end(), extra.begin(), extra.end());
  if (!r.method_summary.empty()) metadata.emplace_back("method_summary", r.method_summary);
  metadata.emplace_back("evaluations", std::to_string(r.sweep.evaluations));
  r.document.metadata = std::move(metadata);
  r.document.tables.push_back(branches_table(range.name, r, values));
  r.document.tables.push_back(crossing_table(r.crossings));
  if (in.skip_failed_points) {
    r.document.metadata.emplace_back("failed_points", std::to_string(r.sweep.failed.size()));
    r.document.tables.push_back(failed_table(range.name, r.sweep.failed));
  }
  return r;
}

}  // namespace

std::string RootLocusResult::summary() const {
  std::ostringstream o;
  o << sweep.parameters.size() << " points (" << grid_points << " on the grid), "
    << sweep.eigenvalues.cols() << " branches, " << crossings.size()
    << " crossing(s) of the imaginary axis, " << sweep.evaluations << " evaluations of A\n";
  if (!sweep.failed.empty()) {
    o << sweep.failed.size() << " point(s) failed and are left out (table failed_points):\n";
    for (const FailedPoint& f : sweep.failed) o << "  " << f.message << "\n";
  }
  if (!method_summary.empty()) o << method_summary << "\n";
  for (const AxisCrossing& c : crossings)
    o << "  branch " << c.branch << ": " << c.parameter << " = " << format_double(c.value) << ", "
      << format_double(c.frequency_hz()) << " Hz (" << format_double(c.omega) << " rad/s), "
      << (c.direction > 0 ? "becomes unstable" : "becomes stable") << "\n";
  return o.str();
}

GainLoop parse_feedback(const std::string& spec, const StateSpace& plant) {
  GainLoop loop;
  if (spec.rfind("controller:", 0) == 0) {
    const std::string file = spec.substr(11);
    if (file.empty()) throw InputError("--feedback '" + spec + "': expected controller:FILE");
    loop.controller = read_state_space(file);
    return loop;
  }
  const auto arrow = spec.find("->");
  if (arrow == std::string::npos) {
    throw InputError("--feedback '" + spec +
                     "': expected OUTPUTS->INPUTS[:GAIN or :GAINS.csv] or controller:FILE");
  }
  std::string rest = spec.substr(arrow + 2), gain;
  const auto colon = rest.find(':');
  if (colon != std::string::npos) {
    gain = rest.substr(colon + 1);
    rest = rest.substr(0, colon);
  }
  loop.outputs = split_names(spec.substr(0, arrow));
  loop.inputs = split_names(rest);
  if (loop.outputs.empty() || loop.inputs.empty()) {
    throw InputError("--feedback '" + spec + "': no output or no input names");
  }
  for (const auto& o : loop.outputs) require_signal(plant.outputs(), o, "output");
  for (const auto& i : loop.inputs) require_signal(plant.inputs(), i, "input");
  const auto ni = static_cast<Eigen::Index>(loop.inputs.size());
  const auto no = static_cast<Eigen::Index>(loop.outputs.size());
  double scalar = 1.0;
  if (gain.empty() || parse_double(gain, scalar)) {
    if (ni != no) {
      throw InputError("--feedback '" + spec + "': " + std::to_string(no) + " outputs and " +
                       std::to_string(ni) +
                       " inputs need a gain matrix file (inputs x outputs), e.g. :K.csv");
    }
    loop.K = scalar * Matrix::Identity(ni, no);
  } else {
    loop.K = read_matrix_file(gain);
    if (loop.K.rows() != ni || loop.K.cols() != no) {
      throw InputError(gain + ": gain matrix is " + std::to_string(loop.K.rows()) + "x" +
                       std::to_string(loop.K.cols()) + ", expected " + std::to_string(ni) + "x" +
                       std::to_string(no) + " (inputs x outputs of --feedback)");
    }
  }
  return loop;
}

std::string feedback_label(const std::string& spec, const GainLoop& loop) {
  if (!spec.empty() || loop.outputs.empty() || loop.inputs.empty()) return spec;
  return loop.outputs[0] + "->" + loop.inputs[0];
}

GainLoop default_gain_loop(const StateSpace& plant) {
  if (plant.num_inputs() != 1 || plant.num_outputs() != 1) {
    throw InputError("--feedback is required: the plant has " + std::to_string(plant.num_inputs()) +
                     " inputs and " + std::to_string(plant.num_outputs()) +
                     " outputs (give OUTPUTS->INPUTS[:GAIN], or controller:FILE)");
  }
  return GainLoop{{plant.outputs()[0].name}, {plant.inputs()[0].name}, Matrix::Identity(1, 1), {}};
}

RootLocusResult gain_root_locus(const StateSpace& plant, const GainLoop& loop,
                                const SweepRange& gains, const std::string& feedback_label,
                                const RootLocusOptions& options) {
  check_options(options, true);
  LocusInput in;
  in.a_of_p = gain_loop_state_matrix(plant, loop);
  std::optional<LoopGainFamily> family;
  if (options.continuation) {
    family = loop_gain_family(plant, loop);
    in.family = &*family;
  }
  in.states = close_gain_loop(plant, loop, 0.0).states();
  RootLocusResult r = sweep_locus(in, gains, options, {{"feedback", feedback_label}});
  if (options.zeros)
    r.document.tables.push_back(zeros_table(transmission_zeros(open_loop(plant, loop))));
  return r;
}

RootLocusResult operating_root_locus(const std::shared_ptr<const RelinearizableModel>& model,
                                     const SweepRange& range, const OperatingPoint& fixed,
                                     const RootLocusOptions& options) {
  check_options(options, false);
  const std::string swept = model->parameter_name(range.name);
  for (const OperatingParameter& p : fixed.parameters)
    if (p.name == range.name || (!swept.empty() && model->parameter_name(p.name) == swept))
      throw InputError("--at " + p.name + ": '" + p.name + "' is the swept parameter");
  OperatingPoint base = model->nominal();
  for (const OperatingParameter& p : fixed.parameters) base.set(p.name, p.value, p.unit);
  LocusInput in;
  in.a_of_p = operating_point_state_matrix(model, range.name, base);
  in.skip_failed_points = !tracked_sweep(options);
  // The state names from the first value that linearizes (the sweep records the others).
  const std::vector<double> values = range.values();
  bool have_states = false;
  for (std::size_t k = 0; k < values.size() && !have_states; ++k) {
    try {
      in.states = model->linearize(sweep_point(*model, range.name, base, values[k])).states();
      have_states = true;
    } catch (const NumericalError& e) {
      if (!in.skip_failed_points || k + 1 == values.size())
        throw NumericalError("at " + swept + " = " + number_text(values[k]) + ": " + e.what() +
                             (k > 0 ? " (and at every value before)" : ""));
    }
  }
  std::vector<std::pair<std::string, std::string>> metadata;
  for (const OperatingParameter& p : base.parameters)
    metadata.emplace_back("at." + p.name, number_text(p.value));
  return sweep_locus(in, range, options, std::move(metadata));
}

}  // namespace ase
