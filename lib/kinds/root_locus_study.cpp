#include "asekit/kinds/root_locus_study.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "asekit/analysis/study.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/frequency_damping.hpp"
#include "asekit/core/operating_point.hpp"
#include "asekit/io/document.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/io/study_keys.hpp"
#include "asekit/kinds/model_kinds.hpp"

namespace ase {
namespace {

struct StudySpec {
  std::vector<std::string> models, feedbacks{""};
  std::string sweep;
  bool logarithmic = false;
  int refine_depth = 6;
  std::vector<std::string> at_names;           ///< grid dimensions of fixed parameters
  std::vector<std::vector<double>> at_values;  ///< values per name
};

StudySpec read_study(const std::filesystem::path& file) {
  const Document doc = Document::load(file);
  const Node top = doc.root();
  if (!top.is_mapping())
    top.fail_expected("a mapping of study keys (docs/analysis-rlocus.md, \"Studies\")");
  top.keys({"asekit", "kind", "models", "model", "plants", "plant", "sweep", "log", "feedback",
            "feedbacks", "at", "refine_depth"});
  doc.require_kind("rlocus_study", "an ase-rlocus study");
  StudySpec st;
  for (const auto& [key, node] : top.entries()) {
    if (!node.exists()) continue;
    if (key == "asekit") {
      node.integer(1, 1);  // the schema version (docs/file-formats.md)
    } else if (key == "models" || key == "model" || key == "plants" || key == "plant") {
      st.models = study_text_list(node);
    } else if (key == "sweep") {
      st.sweep = study_text_list(node).front();
    } else if (key == "log") {
      st.logarithmic = node.boolean();
    } else if (key == "feedback" || key == "feedbacks") {
      st.feedbacks = study_text_list(node);
    } else if (key == "refine_depth") {
      st.refine_depth = node.integer(0, 20);
    } else if (key == "at") {
      if (!node.is_mapping()) node.fail_expected("a mapping of parameter names to values or lists");
      // In name order, as the reader before io/document.hpp gave them (the grid unchanged).
      auto at = node.entries();
      std::stable_sort(at.begin(), at.end(),
                       [](const auto& x, const auto& y) { return x.first < y.first; });
      for (const auto& [name, values] : at) {
        st.at_names.push_back(name);
        st.at_values.push_back(study_number_list(values, false));
      }
    }
  }
  if (st.models.empty()) top["models"].fail_expected("the models of the study (model files)");
  if (st.sweep.empty()) top["sweep"].fail_expected("a sweep PARAM=START:STEP:STOP");
  for (auto& m : st.models) {
    std::filesystem::path mp = m;
    if (mp.is_relative()) m = (file.parent_path() / mp).lexically_normal().string();
  }
  return st;
}

struct StudyCase {
  std::size_t model = 0, feedback = 0;
  OperatingPoint at;
};

/// The least-damped eigenvalue of the sweep (over all points and branches).
std::pair<Eigen::Index, Eigen::Index> least_damped(const SweepResult& r) {
  std::pair<Eigen::Index, Eigen::Index> best{0, 0};
  double d = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < r.eigenvalues.rows(); ++k)
    for (Eigen::Index b = 0; b < r.eigenvalues.cols(); ++b)
      if (const double x = damping_ratio(r.eigenvalues(k, b)); x < d) {
        d = x;
        best = {k, b};
      }
  return best;
}

}  // namespace

RootLocusResult root_locus(const RootLocusRequest& q) {
  const SweepRange range = parse_sweep_range(q.sweep, q.logarithmic, "--sweep");
  RootLocusResult r;
  if (range.name == "gain") {
    if (!q.at.empty()) throw InputError("--at applies to an operating-point sweep, not to 'gain'");
    const StateSpace plant = read_state_space(q.model);
    const GainLoop loop =
        q.feedback.empty() ? default_gain_loop(plant) : parse_feedback(q.feedback, plant);
    r = gain_root_locus(plant, loop, range, feedback_label(q.feedback, loop), q.options);
  } else {
    if (!q.feedback.empty())
      throw InputError("--feedback applies to a gain sweep (--sweep gain=...), not to '" +
                       range.name + "'");
    if (q.options.continuation)
      throw InputError("--continuation applies to a gain sweep (--sweep gain=...), not to '" +
                       range.name + "' (use --track N for an operating-point sweep)");
    const std::shared_ptr<const RelinearizableModel> model =
        open_relinearizable(q.model, range.name);
    const OperatingPoint fixed = q.at.empty() ? OperatingPoint{} : parse_operating_point(q.at);
    r = operating_root_locus(model, range, fixed, q.options);
  }
  r.document.metadata.insert(r.document.metadata.begin(), {"plant", q.model.string()});
  return r;
}

std::string RootLocusStudyResult::summary() const {
  std::string s = std::to_string(cases) + " cases, " + std::to_string(crossings) +
                  " crossing(s) of the imaginary axis";
  if (failed > 0) s += ", " + std::to_string(failed) + " failed (see the error column)";
  if (failed_points > 0)
    s += ", " + std::to_string(failed_points) +
         " operating point(s) that did not linearize left out (failed_point rows)";
  return s;
}

RootLocusStudyResult root_locus_study(const std::filesystem::path& file, int threads,
                                      const std::function<void(int, int)>& progress) {
  const std::string f = file.string();
  const StudySpec st = read_study(file);
  const SweepRange range = parse_sweep_range(st.sweep, st.logarithmic, f + ": sweep");
  const bool gain = range.name == "gain";
  if (gain && !st.at_names.empty())
    throw InputError(f +
                     ": 'at' fixes operating-point parameters; a gain sweep takes a "
                     "linear plant (remove 'at' or sweep an operating-point parameter)");
  if (!gain && !(st.feedbacks.size() == 1 && st.feedbacks[0].empty()))
    throw InputError(f + ": 'feedback' applies to a gain sweep (sweep: gain=...)");
  // Models are read once and shared by the cases (linearize() is const and thread-safe).
  std::vector<StateSpace> plants;
  std::vector<std::shared_ptr<const RelinearizableModel>> models;
  for (const auto& m : st.models) {
    if (gain)
      plants.push_back(read_state_space(m));
    else
      models.push_back(open_relinearizable(m, range.name));
  }
  std::vector<StudyCase> cases;
  for (std::size_t im = 0; im < st.models.size(); ++im)
    for (std::size_t jf = 0; jf < st.feedbacks.size(); ++jf) {
      std::vector<std::size_t> idx(st.at_names.size(), 0);
      while (true) {
        StudyCase c{im, jf, {}};
        for (std::size_t d = 0; d < idx.size(); ++d)
          c.at.set(st.at_names[d], st.at_values[d][idx[d]]);
        cases.push_back(c);
        std::size_t d = idx.size();
        while (d > 0 && ++idx[d - 1] == st.at_values[d - 1].size()) idx[--d] = 0;
        if (d == 0) break;
      }
    }
  std::vector<SweepResult> results(cases.size());
  RootLocusOptions o;
  o.threads = 1;  // the cases are the parallel dimension
  o.dominant = 0;
  o.zeros = false;
  o.refine_depth = st.refine_depth;
  const auto errors = run_study_cases(
      cases.size(),
      [&](std::size_t i) {
        const StudyCase& c = cases[i];
        if (gain) {
          const std::string& fb = st.feedbacks[c.feedback];
          const StateSpace& plant = plants[c.model];
          const GainLoop loop = fb.empty() ? default_gain_loop(plant) : parse_feedback(fb, plant);
          results[i] = gain_root_locus(plant, loop, range, fb, o).sweep;
        } else {
          results[i] = operating_root_locus(models[c.model], range, c.at, o).sweep;
        }
      },
      threads, progress);
  RootLocusStudyResult out;
  out.cases = cases.size();
  std::vector<TableColumn> cols{{"case", ""}, {"model", ""}};
  if (gain) cols.push_back({"feedback", ""});
  for (const auto& n : st.at_names) cols.push_back({n, ""});
  for (const char* n : {"parameter", "row", "branch", "value", "real", "imag", "freq_hz", "damping",
                        "direction", "error"})
    cols.push_back({n, ""});
  ResultTable t("cases", cols);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const StudyCase& c = cases[i];
    std::vector<TableCell> head{static_cast<long long>(i + 1), st.models[c.model]};
    if (gain) head.emplace_back(st.feedbacks[c.feedback]);
    for (const auto& p : c.at.parameters) head.emplace_back(p.value);
    head.emplace_back(range.name);
    auto row = [&](const std::string& kind, int branch, double value, std::complex<double> z,
                   const std::string& direction) {
      std::vector<TableCell> w = head;
      const double d = damping_ratio(z);
      w.emplace_back(kind);
      w.emplace_back(static_cast<long long>(branch));
      for (const double v : {value, z.real(), z.imag(), natural_frequency_hz(z)}) w.emplace_back(v);
      if (std::isfinite(d))
        w.emplace_back(d);
      else
        w.emplace_back();
      if (direction.empty())
        w.emplace_back();
      else
        w.emplace_back(direction);
      w.emplace_back();
      t.add_row(std::move(w));
    };
    if (!errors[i].empty()) {
      ++out.failed;
      std::vector<TableCell> w = head;
      w.emplace_back(std::string("error"));
      for (int k = 0; k < 7; ++k) w.emplace_back();
      w.emplace_back(errors[i]);
      t.add_row(std::move(w));
      continue;
    }
    const SweepResult& r = results[i];
    for (const FailedPoint& fp : r.failed) {  // a point where the model did not linearize
      ++out.failed_points;
      std::vector<TableCell> w = head;
      w.emplace_back(std::string("failed_point"));
      w.emplace_back();
      w.emplace_back(fp.parameter);
      for (int k = 0; k < 5; ++k) w.emplace_back();
      w.emplace_back(fp.message);
      t.add_row(std::move(w));
    }
    for (const auto& x : r.crossings) {
      ++out.crossings;
      row("crossing", x.branch + 1, x.parameter, {0.0, x.omega},
          std::string(crossing_direction_name(x.direction)));
    }
    const auto [k, b] = least_damped(r);
    row("least_damped", static_cast<int>(b) + 1, r.parameters[static_cast<std::size_t>(k)],
        r.eigenvalues(k, b), "");
  }
  out.document.tool = "ase-rlocus";
  out.document.metadata = {{"study", f},
                           {"parameter", range.name},
                           {"cases", std::to_string(out.cases)},
                           {"failed", std::to_string(out.failed)},
                           {"failed_points", std::to_string(out.failed_points)}};
  out.document.tables.push_back(std::move(t));
  return out;
}

}  // namespace ase
