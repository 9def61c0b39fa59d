#include "asekit/periodic/mode_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <numbers>
#include <regex>
#include <sstream>

#include "asekit/analysis/modes.hpp"
#include "asekit/core/error.hpp"

namespace ase {
namespace {

bool is_rate(const SignalList& states, int i) {
  const Signal& s = states[static_cast<size_t>(i)];
  if (s.derivative_order != 2) return false;
  if (s.kind != StateKind::none) return s.kind == StateKind::rate;
  int pos = 0, count = 0;  // untagged: OpenFAST order, second half of the order-2 states
  for (int j = 0; j < static_cast<int>(states.size()); ++j)
    if (states[static_cast<size_t>(j)].derivative_order == 2) {
      if (j < i) ++pos;
      ++count;
    }
  return 2 * pos >= count;
}

void number_rows(std::vector<ModeRow>& rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const ModeRow& a, const ModeRow& b) { return a.freq_hz < b.freq_hz; });
  for (size_t i = 0; i < rows.size(); ++i) rows[i].mode = static_cast<int>(i) + 1;
}

}  // namespace

std::string dominant_dofs(const ComplexVector& v, const SignalList& states, int count, double frequency,
                          double rotor_speed) {
  struct Entry {
    std::string name;
    double share = 0.0;
    std::complex<double> cos_part, sin_part;
    bool cyclic = false;
    int harmonic = 1;
  };
  std::vector<Entry> entries;
  std::map<std::string, size_t> cyclic_index;
  static const std::regex cyc(R"(^(.*)\.(cos|sin)(\d+)$)");
  double total = 0.0;
  for (int i = 0; i < static_cast<int>(states.size()) && i < v.size(); ++i) {
    if (is_rate(states, i)) continue;
    const double s = std::norm(v(i));
    total += s;
    const std::string& name = states[static_cast<size_t>(i)].name;
    std::smatch m;
    if (std::regex_match(name, m, cyc)) {
      const std::string key = m[1].str() + ".cyclic" + m[3].str();
      auto it = cyclic_index.find(key);
      if (it == cyclic_index.end()) {
        it = cyclic_index.emplace(key, entries.size()).first;
        entries.push_back({key, 0.0, {}, {}, true, std::stoi(m[3].str())});
      }
      Entry& e = entries[it->second];
      e.share += s;
      (m[2].str() == "cos" ? e.cos_part : e.sin_part) = v(i);
    } else {
      entries.push_back({name, s, {}, {}, false});
    }
  }
  if (total <= 0.0) return "";
  for (auto& e : entries) {
    e.share /= total;
    if (e.cyclic) {
      const double w = (e.sin_part * std::conj(e.cos_part)).imag();
      if (std::abs(w) <= 1e-3 * std::norm(e.cos_part) + 1e-300) continue;  // no whirl: a standing pattern
      const bool forward = w < 0;
      bool progressive = forward;
      if (rotor_speed > 0.0 && frequency > 0.0) {
        // Signed whirl rate W = +-frequency: progressive W = k Omega + omega_r, regressive
        // W = k Omega - omega_r (omega_r >= 0 the rotating-frame frequency).
        const double whirl = forward ? frequency : -frequency;
        progressive = whirl >= e.harmonic * rotor_speed * (1.0 - 1e-9);
      }
      e.name += progressive ? " progressive" : " regressive";
    }
  }
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.share > b.share; });
  std::string out;
  for (int k = 0; k < std::min<int>(count, static_cast<int>(entries.size())); ++k) {
    if (k > 0 && entries[static_cast<size_t>(k)].share < 0.05) break;
    if (!out.empty()) out += "; ";
    out += entries[static_cast<size_t>(k)].name + " " +
           std::to_string(static_cast<int>(std::lround(100.0 * entries[static_cast<size_t>(k)].share))) + "%";
  }
  return out;
}

std::vector<ModeRow> eigen_modes(const StateSpace& model, const std::string& method) {
  std::vector<ModeRow> rows;
  if (model.num_states() == 0) return rows;
  ModalOptions opt;
  opt.eigenvectors = true;
  const ModalResult res = modal_analysis(model, opt);
  if (!res.ok()) throw NumericalError("mode table: " + res.message);
  for (const Mode& m : res.modes) {
    ModeRow r;
    r.eigenvalue = m.eigenvalue;
    r.freq_hz = m.frequency_hz;
    r.damping = m.damping;
    r.method = method;
    r.shape = m.right_vector;
    r.dominant_dofs = dominant_dofs(r.shape, model.states(), 3, r.eigenvalue.imag(),
                                    model.operating_point().get(op::rotor_speed).value_or(0.0));
    rows.push_back(std::move(r));
  }
  number_rows(rows);
  return rows;
}

std::vector<ModeRow> floquet_modes(const FloquetResult& f, const SignalList& states, const std::string& method) {
  std::vector<ModeRow> rows;
  for (const FloquetMode& m : f.modes) {
    if (m.exponent.imag() < 0.0) continue;
    ModeRow r;
    r.eigenvalue = m.exponent;
    r.freq_hz = m.frequency_hz;
    r.damping = m.damping;
    r.method = method;
    r.shape = periodic_mode_shape(m, 0.0);
    r.dominant_dofs = dominant_dofs(r.shape, states, 3, r.eigenvalue.imag(), f.rotor_speed);
    rows.push_back(std::move(r));
  }
  number_rows(rows);
  return rows;
}

ResultTable mode_table(const std::vector<ModeRow>& rows) {
  ResultTable t("modes", {{"mode", ""},
                          {"freq_hz", "Hz"},
                          {"damping", ""},
                          {"method", ""},
                          {"dominant_dofs", ""},
                          {"real", "1/s"},
                          {"imag", "1/s"}});
  for (const auto& r : rows)
    t.add_row({static_cast<long long>(r.mode), r.freq_hz, r.damping, r.method, r.dominant_dofs,
               r.eigenvalue.real(), r.eigenvalue.imag()});
  return t;
}

}  // namespace ase
