#include "asekit/aero/fit_file.hpp"

#include <nlohmann/json.hpp>

#include "asekit/io/document_reader.hpp"
#include "asekit/core/error.hpp"
#include "asekit/io/atomic_file.hpp"
#include "asekit/io/document.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/io/yaml_model.hpp"

namespace ase {
namespace {

using json = nlohmann::json;
using Reader = DocumentReader;

json matrix_tree(const Matrix& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

json list_tree(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(x);
  return a;
}

}  // namespace

void write_rational_fit(const RationalFit& f, const std::filesystem::path& path,
                        const FitFileInfo& info) {
  f.validate("rational fit for " + path.string());
  json t;
  t["asekit_fit"] = 1;
  t["method"] = to_string(f.method);
  t["mach"] = f.mach;
  t["semichord"] = f.semichord;
  t["convention"] =
      "Q(p) = A0 + A1 p + A2 p^2 + lag terms, p = s b / V, k = omega b / V (b = semichord); "
      "f_h = q [Q_hh xi + Q_hc delta + Q_hg w_g / V] (Nastran QHH sign)";
  t["modes"] = f.mode_names;
  t["controls"] = f.control_names;
  t["gusts"] = f.gust_names;
  t["A0"] = matrix_tree(f.A0);
  t["A1"] = matrix_tree(f.A1);
  t["A2"] = matrix_tree(f.A2);
  t["lags"] = list_tree(f.lags);
  if (f.method == FitMethod::roger) {
    json lm = json::array(), gm = json::array();
    for (const auto& m : f.lag_matrices) lm.push_back(matrix_tree(m));
    for (const auto& m : f.gust_lag_matrices) gm.push_back(matrix_tree(m));
    t["lag_matrices"] = lm;
    t["gust_lags"] = list_tree(f.gust_lags);
    t["gust_lag_matrices"] = gm;
  } else {
    t["D"] = matrix_tree(f.D);
    t["E"] = matrix_tree(f.E);
  }
  if (!info.source.empty()) t["source"] = info.source;
  if (info.weighted_error >= 0) t["weighted_error"] = info.weighted_error;
  if (info.max_normalized_error >= 0) t["max_normalized_error"] = info.max_normalized_error;
  write_text_atomically(path, [&](std::ostream& out) { emit_yaml_tree(t, out); });
}

RationalFit read_rational_fit(const std::filesystem::path& path) {
  const Reader r{Document::load(path)};
  r.doc.require_kind("rational_fit", "a rational fit file written by ase-fit");
  r.keys("/", {"asekit",
               "kind",
               "asekit_fit",
               "method",
               "mach",
               "semichord",
               "convention",
               "modes",
               "controls",
               "gusts",
               "A0",
               "A1",
               "A2",
               "lags",
               "lag_matrices",
               "gust_lags",
               "gust_lag_matrices",
               "D",
               "E",
               "source",
               "weighted_error",
               "max_normalized_error"});
  RationalFit f;
  f.method = r.at("/method").choice<FitMethod>({{"roger", FitMethod::roger},
                                                {"minstate", FitMethod::minimum_state},
                                                {"minimum_state", FitMethod::minimum_state}});
  f.mach = r.number("/mach");
  f.semichord = r.number("/semichord");
  f.mode_names = r.names("/modes");
  f.control_names = r.names("/controls");
  f.gust_names = r.names("/gusts");
  const auto nm = f.num_modes(), nc = f.num_columns();
  f.A0 = r.matrix("/A0", nm, nc);
  f.A1 = r.matrix("/A1", nm, nc);
  f.A2 = r.matrix("/A2", nm, nc);
  f.lags = r.numbers("/lags");
  if (f.method == FitMethod::roger) {
    f.lag_matrices = r.matrices("/lag_matrices", f.lags.size(), nm, nm + f.num_controls());
    f.gust_lags = r.has("/gust_lags") ? r.numbers("/gust_lags") : std::vector<double>{};
    if (!f.gust_lags.empty())
      f.gust_lag_matrices = r.matrices("/gust_lag_matrices", f.gust_lags.size(), nm, f.num_gusts());
  } else {
    const auto na = static_cast<Eigen::Index>(f.lags.size());
    f.D = r.matrix("/D", nm, na);
    f.E = r.matrix("/E", na, nc);
  }
  f.validate(path.string());
  return f;
}

}  // namespace ase
