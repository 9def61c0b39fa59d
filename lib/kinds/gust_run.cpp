#include "asekit/kinds/gust_run.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "asekit/analysis/gust_study.hpp"
#include "asekit/analysis/relinearizable.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/operating_point.hpp"
#include "asekit/core/sweep_range.hpp"
#include "asekit/io/document.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/io/study_keys.hpp"
#include "asekit/kinds/model_kinds.hpp"

namespace ase {
namespace {

/// NaN is a missing value; an infinity (a white rate) is the text "inf".
TableCell cell(double v) {
  if (std::isnan(v)) return std::monostate{};
  if (std::isinf(v)) return std::string(v > 0 ? "inf" : "-inf");
  return v;
}

std::string text(double v) {
  if (std::isfinite(v)) return format_double(v);
  return std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
}

double plant_velocity(const StateSpace& sys) {
  if (auto v = sys.operating_point().get(op::velocity)) return *v;
  return 0.0;
}

/// The turbulence speed: the one given, else the plant's V. A speed that differs from the
/// plant's V mixes two flight conditions (the aerodynamics of one, the gust frequencies of the
/// other): a note says so.
double turbulence_velocity(double given, double plant_v, const std::string& label,
                           std::vector<std::string>& notes) {
  if (given <= 0) return plant_v;
  if (plant_v > 0 && std::abs(given - plant_v) > 1e-9 * plant_v) {
    std::string note =
        label + ": turbulence speed V = " + format_double(given) +
        " m/s differs from the plant's operating-point airspeed V = " + format_double(plant_v) +
        " m/s: the aerodynamics are those of the plant's V, the gust's spatial "
        "frequencies those of the turbulence speed (linearize the model at the "
        "turbulence speed, --at V=...)";
    if (std::find(notes.begin(), notes.end(), note) == notes.end()) notes.push_back(note);
  }
  return given;
}

const std::vector<TableColumn>& continuous_columns() {
  static const std::vector<TableColumn> c{
      {"output", ""},        {"unit", ""},        {"rms", ""},    {"abar", ""},
      {"n0", "Hz"},          {"rate_rms", ""},    {"method", ""}, {"rms_lyapunov", ""},
      {"rms_frequency", ""}, {"rms_rel_diff", ""}};
  return c;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string zero_output_note(const std::vector<std::string>& names) {
  return "identically zero output(s) (rms 0, the gust does not reach them): " + joined(names) +
         "; their n0 is left empty (0/0)";
}

std::vector<TableCell> continuous_cells(const GustResult& r, std::size_t i) {
  const auto& p = r.primary().outputs[i];
  return {p.name,
          p.unit,
          cell(p.rms),
          cell(p.abar),
          cell(p.n0),
          cell(p.rate_rms),
          r.primary().method,
          r.lyapunov ? cell(r.lyapunov->outputs[i].rms) : TableCell{},
          r.frequency ? cell(r.frequency->outputs[i].rms) : TableCell{},
          r.rms_relative_difference.empty() ? TableCell{} : cell(r.rms_relative_difference[i])};
}

GustPlant cut_plant(const StateSpace& sys, const GustRunSpec& s) {
  return extract_gust_plant(sys, s.plant_options);
}

// Metadata keys are unique (a JSON object): note, note_2, note_3, ...; repeated texts once.
void add_notes(ResultDocument& doc, const std::vector<std::string>& notes) {
  std::vector<std::string> seen;
  for (const auto& n : notes) {
    if (std::find(seen.begin(), seen.end(), n) != seen.end()) continue;
    seen.push_back(n);
    doc.metadata.emplace_back(seen.size() == 1 ? "note" : "note_" + std::to_string(seen.size()), n);
  }
}

std::vector<double> parse_gradients(const std::string& list) {
  if (list.empty()) return default_gradients();
  if (list.find(':') != std::string::npos)
    return parse_sweep_range(list, false, "--gradients", "H").values();
  std::vector<double> h;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double v = 0;
    if (!parse_double(item, v))
      throw InputError("--gradients: '" + item +
                       "' is not a number (expected H values in m, "
                       "comma-separated, or START:STEP:STOP)");
    h.push_back(v);
  }
  return h;
}

ResultDocument continuous(const GustRunSpec& s, const StateSpace& sys, const GustPlant& plant,
                          std::vector<std::string>& notes) {
  const Turbulence t{spectrum_from_string(s.spectrum), s.scale_length, s.sigma,
                     turbulence_velocity(s.velocity, plant_velocity(sys), s.plant, notes)};
  const GustResult r = gust_response(plant, t, s.options);
  ResultDocument doc;
  doc.tool = "ase-gust";
  doc.metadata = {{"model", s.plant},
                  {"spectrum", std::string(to_string(t.kind))},
                  {"scale_length", text(t.scale_length)},
                  {"sigma", text(t.sigma)},
                  {"velocity", text(t.velocity)},
                  {"gust_input", plant.gust_input},
                  {"states", std::to_string(plant.num_states())},
                  {"filter", r.filter->description},
                  {"filter_variance_ratio", text(r.filter->variance_ratio)}};
  if (!s.at.empty()) doc.metadata.emplace_back("at", s.at);
  if (!plant.gust_derivatives.empty())
    doc.metadata.emplace_back("gust_derivatives", joined(plant.gust_derivatives));
  if (plant.rolloff > 0) doc.metadata.emplace_back("gust_rolloff", text(plant.rolloff));
  if (r.lyapunov) doc.metadata.emplace_back("lyapunov_residual", text(r.lyapunov->error_estimate));
  if (r.frequency) {
    doc.metadata.emplace_back("frequency_error_estimate", text(r.frequency->error_estimate));
    doc.metadata.emplace_back("frequency_evaluations", std::to_string(r.frequency->evaluations));
    doc.metadata.emplace_back("frequency_converged", r.frequency->converged ? "true" : "false");
    if (!r.frequency->converged) notes.push_back("the frequency path did not converge");
  }
  if (!r.rms_relative_difference.empty()) {
    double m = 0;
    for (double d : r.rms_relative_difference) m = std::max(m, d);
    doc.metadata.emplace_back("max_rms_rel_diff", text(m));
  }
  if (const auto zero = zero_outputs(r.primary()); !zero.empty())
    notes.push_back(zero_output_note(zero));
  ResultTable rms("rms", continuous_columns());
  for (std::size_t i = 0; i < r.primary().outputs.size(); ++i) {
    rms.add_row(continuous_cells(r, i));
  }
  doc.tables.push_back(std::move(rms));
  if (s.covariance) {
    std::vector<TableColumn> cols{{"kind", ""}, {"output", ""}};
    for (const auto& n : plant.output_names) cols.push_back({n, ""});
    ResultTable cov("covariance", cols);
    for (int pass = 0; pass < 2; ++pass) {
      const Matrix& m = pass == 0 ? r.primary().covariance : r.primary().correlation;
      for (Eigen::Index i = 0; i < m.rows(); ++i) {
        std::vector<TableCell> row{std::string(pass == 0 ? "covariance" : "correlation"),
                                   plant.output_names[static_cast<std::size_t>(i)]};
        for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(cell(m(i, j)));
        cov.add_row(std::move(row));
      }
    }
    doc.tables.push_back(std::move(cov));
  }
  if (s.psd_points > 0) {
    const PsdTable psd = output_psd(plant, t, default_psd_grid(plant, t, s.psd_points));
    std::vector<TableColumn> cols{{"omega_rad_s", "rad/s"}, {"freq_hz", "Hz"}, {"gust_psd", ""}};
    for (const auto& n : plant.output_names) cols.push_back({"psd_" + n, ""});
    ResultTable table("psd", cols);
    for (std::size_t k = 0; k < psd.omega.size(); ++k) {
      std::vector<TableCell> row{cell(psd.omega[k]), cell(psd.omega[k] / (2 * std::numbers::pi)),
                                 cell(psd.gust[k])};
      for (Eigen::Index j = 0; j < psd.outputs.cols(); ++j)
        row.push_back(cell(psd.outputs(static_cast<Eigen::Index>(k), j)));
      table.add_row(std::move(row));
    }
    doc.tables.push_back(std::move(table));
  }
  return doc;
}

ResultDocument discrete(const GustRunSpec& s, const StateSpace& sys, const GustPlant& plant,
                        std::vector<std::string>& notes) {
  DiscreteGustOptions o;
  o.gradients = parse_gradients(s.gradients);
  o.u_ref = s.u_ref > 0 ? s.u_ref : cs25_reference_gust_velocity(s.altitude);
  if (s.at_vd) o.u_ref *= 0.5;
  o.f_g = s.f_g;
  o.density_ratio = s.density_ratio;
  o.velocity = turbulence_velocity(s.velocity, plant_velocity(sys), s.plant, notes);
  o.dt = s.dt;
  o.t_end = s.t_end;
  o.keep_histories = s.histories;
  const DiscreteGustResult r = discrete_gust_response(plant, o);
  ResultDocument doc;
  doc.tool = "ase-gust";
  doc.metadata = {{"model", s.plant},
                  {"velocity", text(o.velocity)},
                  {"u_ref", text(o.u_ref)},
                  {"f_g", text(o.f_g)},
                  {"density_ratio", text(o.density_ratio)},
                  {"h_ref", text(o.h_ref)},
                  {"gust_input", plant.gust_input}};
  if (!plant.gust_derivatives.empty())
    doc.metadata.emplace_back("gust_derivatives", joined(plant.gust_derivatives));
  if (plant.rolloff > 0) doc.metadata.emplace_back("gust_rolloff", text(plant.rolloff));
  ResultTable cases("cases", {{"output", ""},
                              {"unit", ""},
                              {"H_m", "m"},
                              {"u_ds", "m/s"},
                              {"peak_max", ""},
                              {"time_of_max", "s"},
                              {"peak_min", ""},
                              {"time_of_min", "s"},
                              {"critical", ""}});
  for (std::size_t j = 0; j < plant.output_names.size(); ++j)
    for (const auto& c : r.cases)
      cases.add_row({plant.output_names[j], plant.output_units[j], cell(c.H), cell(c.u_ds),
                     cell(c.peak_max[j]), cell(c.time_of_max[j]), cell(c.peak_min[j]),
                     cell(c.time_of_min[j]),
                     static_cast<long long>(c.H == r.peaks[j].critical_H ? 1 : 0)});
  doc.tables.push_back(std::move(cases));
  ResultTable peaks(
      "peaks",
      {{"output", ""}, {"unit", ""}, {"peak", ""}, {"critical_H_m", "m"}, {"time_s", "s"}});
  for (const auto& p : r.peaks)
    peaks.add_row({p.name, p.unit, cell(p.peak), cell(p.critical_H), cell(p.time)});
  doc.tables.push_back(std::move(peaks));
  if (s.histories) {
    std::vector<TableColumn> cols{{"H_m", "m"}, {"time_s", "s"}, {"gust_m_s", "m/s"}};
    for (const auto& n : plant.output_names) cols.push_back({n, ""});
    ResultTable h("histories", cols);
    for (const auto& c : r.cases)
      for (std::size_t k = 0; k < c.time.size(); ++k) {
        std::vector<TableCell> row{cell(c.H), cell(c.time[k]), cell(c.gust[k])};
        for (Eigen::Index j = 0; j < c.outputs.cols(); ++j)
          row.push_back(cell(c.outputs(static_cast<Eigen::Index>(k), j)));
        h.add_row(std::move(row));
      }
    doc.tables.push_back(std::move(h));
  }
  return doc;
}

}  // namespace

StateSpace read_gust_model(const std::filesystem::path& path, const std::string& at) {
  const std::string ext = lower_extension(path);
  if (ext == ".yaml" || ext == ".yml" || ext == ".json")
    if (const auto model = open_model_kind(path))
      return model->linearize(model_point(*model, parse_operating_point(at, "--at")));
  if (!at.empty())
    throw InputError(path.string() + ": --at " + at +
                     ": the file is a linear model at one operating point; --at applies to model "
                     "files of the kinds " +
                     model_kind_list());
  return read_state_space(path);
}

ResultDocument run_gust(const GustRunSpec& spec) {
  const StateSpace sys = read_gust_model(spec.plant, spec.at);
  const GustPlant plant = cut_plant(sys, spec);
  std::vector<std::string> notes = plant.warnings;
  ResultDocument doc =
      spec.discrete ? discrete(spec, sys, plant, notes) : continuous(spec, sys, plant, notes);
  add_notes(doc, notes);
  return doc;
}

ResultDocument run_gust_study_file(const std::filesystem::path& file, GustRunSpec s, int threads,
                                   const std::function<void(int, int)>& progress) {
  const std::string fname = file.string();
  const Document study = Document::load(file);
  const Node top = study.root();
  if (!top.is_mapping()) top.fail_expected("a mapping of study keys (docs/gust.md, \"Studies\")");
  top.keys({"asekit", "kind", "plants", "plant", "at", "spectra", "spectrum", "scale_lengths",
            "scale_length", "sigmas", "sigma", "velocities", "velocity", "outputs", "gust_input",
            "exclude_states", "method", "vk_order"});
  study.require_kind("gust_study", "an ase-gust study");
  std::vector<std::string> plants, ats{s.at}, spectra{s.spectrum};
  std::vector<double> lengths{s.scale_length}, sigmas{s.sigma}, velocities;
  for (const auto& [key, node] : top.entries()) {
    if (!node.exists()) continue;
    auto texts = [&] { return study_text_list(node); };
    auto numbers = [&] { return study_number_list(node); };
    if (key == "asekit")
      node.integer(1, 1);  // the schema version (docs/file-formats.md)
    else if (key == "kind")
      continue;  // checked by require_kind
    else if (key == "plants" || key == "plant")
      plants = texts();
    else if (key == "at")
      ats = texts();
    else if (key == "spectra" || key == "spectrum") {
      spectra = texts();
      for (const auto& sp : spectra) {
        try {
          spectrum_from_string(sp);
        } catch (const InputError& e) {
          node.fail(e.what());
        }
      }
    } else if (key == "scale_lengths" || key == "scale_length")
      lengths = numbers();
    else if (key == "sigmas" || key == "sigma")
      sigmas = numbers();
    else if (key == "velocities" || key == "velocity")
      velocities = numbers();
    else if (key == "outputs")
      s.plant_options.outputs = texts().front();
    else if (key == "gust_input")
      s.plant_options.gust_input = texts().front();
    else if (key == "exclude_states")
      s.plant_options.exclude_states = texts().front();
    else if (key == "method")
      s.options.method = method_from_string(texts().front());
    else if (key == "vk_order")
      s.options.von_karman_order = node.integer(1, 12);
  }
  if (plants.empty()) top["plants"].fail_expected("the plants of the study (model files)");
  for (const auto& sp : spectra) spectrum_from_string(sp);
  // One gust plant per (plant file, operating point); plants resolve relative to the file.
  std::vector<GustPlant> gust_plants;
  std::vector<std::pair<std::string, std::string>> labels;  // (plant as listed, at)
  std::vector<double> plant_v;
  for (const auto& path : plants) {
    std::filesystem::path pp = path;
    if (pp.is_relative()) pp = file.parent_path() / pp;
    for (const auto& at : ats) {
      const StateSpace sys = read_gust_model(pp, at);
      gust_plants.push_back(cut_plant(sys, s));
      labels.emplace_back(path, at);
      plant_v.push_back(plant_velocity(sys));
    }
  }
  std::vector<std::string> notes;
  std::vector<GustStudyCase> cases;
  for (std::size_t ip = 0; ip < gust_plants.size(); ++ip) {
    for (const auto& w : gust_plants[ip].warnings) notes.push_back(labels[ip].first + ": " + w);
    const std::string label =
        labels[ip].first + (labels[ip].second.empty() ? "" : " at " + labels[ip].second);
    for (const auto& sp : spectra)
      for (double L : lengths)
        for (double sg : sigmas) {
          std::vector<double> vs = velocities;
          if (vs.empty()) vs = {s.velocity};
          for (double v : vs)
            cases.push_back({static_cast<int>(ip),
                             {spectrum_from_string(sp), L, sg,
                              turbulence_velocity(v, plant_v[ip], label, notes)}});
        }
  }
  const auto outcomes = run_gust_study(gust_plants, cases, s.options, threads, progress);
  std::vector<TableColumn> cols{{"case", ""},       {"plant", ""},         {"at", ""},
                                {"spectrum", ""},   {"scale_length", "m"}, {"sigma", "m/s"},
                                {"velocity", "m/s"}};
  for (const auto& c : continuous_columns()) cols.push_back(c);
  cols.push_back({"error", ""});
  ResultTable table("cases", cols);
  int failed = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto& c = cases[k];
    const auto& label = labels[static_cast<std::size_t>(c.plant)];
    const std::vector<TableCell> base{static_cast<long long>(k + 1),
                                      label.first,
                                      label.second,
                                      std::string(to_string(c.turbulence.kind)),
                                      cell(c.turbulence.scale_length),
                                      cell(c.turbulence.sigma),
                                      cell(c.turbulence.velocity)};
    if (!outcomes[k].result) {
      ++failed;
      std::vector<TableCell> row = base;
      row.resize(cols.size());
      row.back() = outcomes[k].error;
      table.add_row(std::move(row));
      continue;
    }
    const auto& r = *outcomes[k].result;
    if (const auto zero = zero_outputs(r.primary()); !zero.empty()) {
      const std::string note = zero_output_note(zero);
      if (std::find(notes.begin(), notes.end(), note) == notes.end()) notes.push_back(note);
    }
    for (std::size_t i = 0; i < r.primary().outputs.size(); ++i) {
      std::vector<TableCell> row = base;
      for (auto& v : continuous_cells(r, i)) row.push_back(std::move(v));
      row.emplace_back(std::monostate{});
      table.add_row(std::move(row));
    }
  }
  if (failed > 0)
    notes.push_back(std::to_string(failed) + " of " + std::to_string(cases.size()) +
                    " cases failed (see the error column)");
  ResultDocument doc;
  doc.tool = "ase-gust";
  doc.metadata = {{"study", fname},
                  {"cases", std::to_string(cases.size())},
                  {"failed", std::to_string(failed)}};
  add_notes(doc, notes);
  doc.tables.push_back(std::move(table));
  return doc;
}

}  // namespace ase
