#include "asekit/periodic/mbc.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <regex>

#include "asekit/core/error.hpp"

namespace ase {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Signals of one category, grouped per blade, in list order.
struct BladeLists {
  std::vector<std::vector<int>> per_blade;  // [blade-1] -> indices
};

std::string describe(const SignalList& list, int i, const std::string& what) {
  return what + " " + std::to_string(i + 1) + " '" + list[static_cast<size_t>(i)].name + "'";
}

int max_blade(const SignalList& list, const std::string& what, int* example) {
  int n = 0;
  for (int i = 0; i < static_cast<int>(list.size()); ++i) {
    const Signal& s = list[static_cast<size_t>(i)];
    if (s.frame != Frame::rotating) continue;
    if (s.blade < 1)
      throw InputError("MBC: rotating " + describe(list, i, what) +
                       " has no blade index (expected blade >= 1)");
    if (s.blade > n) {
      n = s.blade;
      *example = i;
    }
  }
  return n;
}

// Splits a name into runs of digits and non-digits.
std::vector<std::string> tokens(const std::string& s) {
  std::vector<std::string> out;
  for (char ch : s) {
    const bool digit = std::isdigit(static_cast<unsigned char>(ch)) != 0;
    if (out.empty() || (std::isdigit(static_cast<unsigned char>(out.back().back())) != 0) != digit)
      out.emplace_back(1, ch);
    else
      out.back().push_back(ch);
  }
  return out;
}

// Blade-1 name with the blade-specific parts removed ("... of blade 1 ..." -> "...").
std::string base_name(const SignalList& list, const std::vector<int>& idx) {
  const std::string& first = list[static_cast<size_t>(idx[0])].name;
  std::vector<std::vector<std::string>> toks;
  for (int i : idx) toks.push_back(tokens(list[static_cast<size_t>(i)].name));
  std::string base;
  bool same_shape = std::all_of(toks.begin(), toks.end(),
                                [&](const auto& t) { return t.size() == toks[0].size(); });
  if (same_shape) {
    for (size_t t = 0; t < toks[0].size(); ++t) {
      bool differs = false;
      for (const auto& tk : toks) differs = differs || tk[t] != toks[0][t];
      base += differs ? std::string("*") : toks[0][t];
    }
  } else {  // common prefix and suffix
    size_t pre = first.size(), suf = first.size();
    for (int i : idx) {
      const std::string& s = list[static_cast<size_t>(i)].name;
      size_t p = 0;
      while (p < std::min(pre, s.size()) && s[p] == first[p]) ++p;
      pre = p;
      size_t q = 0;
      while (q < std::min(suf, s.size()) && s[s.size() - 1 - q] == first[first.size() - 1 - q]) ++q;
      suf = q;
    }
    base = first.substr(0, pre) + "*" + first.substr(first.size() - std::min(suf, first.size() - pre));
  }
  // The blade-specific part goes: "of blade *" as a word, and each remaining '*' with the
  // separators around it, kept as one separator between two words ("blade_*_flap" ->
  // "blade_flap", "flap_moment_*" -> "flap_moment"). The base then holds no '*' or ',' from
  // the blade numbering, so "flap_moment.cos1" can be selected by name or glob pattern.
  static const std::regex blade_word(R"(\s*\b(of\s+)?blade\s*\*)", std::regex::icase);
  base = std::regex_replace(base, blade_word, "");
  static const std::regex star(R"(([\s_.\-]*)\*+([\s_.\-]*))");
  std::string out;
  std::smatch m;
  std::string rest = base;
  while (std::regex_search(rest, m, star)) {
    out += m.prefix().str();
    const bool between = !out.empty() && m.suffix().length() > 0;
    if (between) out += m[1].length() > 0 ? m[1].str().substr(0, 1) : m[2].str().substr(0, 1);
    rest = m.suffix().str();
  }
  base = out + rest;
  static const std::regex spaces(R"(\s{2,})");
  base = std::regex_replace(base, spaces, " ");
  while (!base.empty() && std::isspace(static_cast<unsigned char>(base.back()))) base.pop_back();
  while (!base.empty() && std::isspace(static_cast<unsigned char>(base.front()))) base.erase(0, 1);
  return base.empty() ? first : base;
}

// Groups the rotating signals selected by `pick` into sets of N.
std::vector<MbcSet> make_sets(const SignalList& list, int n, const std::string& what,
                              const std::vector<int>& candidates) {
  std::vector<std::vector<int>> per_blade(static_cast<size_t>(n));
  for (int i : candidates) {
    const Signal& s = list[static_cast<size_t>(i)];
    if (s.blade > n)
      throw InputError("MBC: " + describe(list, i, what) + " is on blade " +
                       std::to_string(s.blade) + " but the rotor has " + std::to_string(n) +
                       " blades");
    per_blade[static_cast<size_t>(s.blade - 1)].push_back(i);
  }
  for (int b = 1; b < n; ++b)
    if (per_blade[static_cast<size_t>(b)].size() != per_blade[0].size()) {
      const auto& longer = per_blade[static_cast<size_t>(b)].size() > per_blade[0].size()
                               ? per_blade[static_cast<size_t>(b)]
                               : per_blade[0];
      throw InputError("MBC: blade " + std::to_string(b + 1) + " has " +
                       std::to_string(per_blade[static_cast<size_t>(b)].size()) + " rotating " +
                       what + "s but blade 1 has " + std::to_string(per_blade[0].size()) +
                       " (N inconsistent; e.g. " +
                       describe(list, longer.back(), what) + " has no partner on every blade)");
    }
  std::vector<MbcSet> sets;
  for (size_t j = 0; j < per_blade[0].size(); ++j) {
    MbcSet set;
    for (int b = 0; b < n; ++b) set.indices.push_back(per_blade[static_cast<size_t>(b)][j]);
    // MBC signals occupy the same positions in increasing order.
    set.blade_indices = set.indices;
    std::sort(set.indices.begin(), set.indices.end());
    set.base_name = base_name(list, set.blade_indices);
    sets.push_back(std::move(set));
  }
  return sets;
}

std::vector<int> rotating(const SignalList& list) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(list.size()); ++i)
    if (list[static_cast<size_t>(i)].frame == Frame::rotating) out.push_back(i);
  return out;
}

SignalList mbc_signals(const SignalList& list, const std::vector<MbcSet>& sets, int n) {
  SignalList out = list;
  for (const MbcSet& set : sets)
    for (int i = 0; i < n; ++i) {
      Signal& s = out[static_cast<size_t>(set.indices[static_cast<size_t>(i)])];
      const Signal& blade1 = list[static_cast<size_t>(set.blade_indices[0])];
      s = blade1;
      s.name = set.base_name + mbc_suffix(n, i);
      s.frame = Frame::fixed;
      s.blade = 0;
      s.description = "multi-blade coordinate (" + std::to_string(n) + " blades)" +
                      (blade1.description.empty() ? "" : ": " + blade1.description);
    }
  return out;
}

void place(Matrix& m, const std::vector<int>& rows, const std::vector<int>& cols, const Matrix& block) {
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < cols.size(); ++j) m(rows[i], cols[j]) = block(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
}

Matrix set_matrix(int size, const std::vector<MbcSet>& sets, int n, double psi) {
  Matrix t = Matrix::Identity(size, size);
  const Matrix block = mbc_matrix(n, psi);
  for (const MbcSet& set : sets) place(t, set.blade_indices, set.indices, block);
  return t;
}

}  // namespace

MbcCoordinate mbc_coordinate(int n, int i, int* harmonic) {
  int h = 0;
  MbcCoordinate c = MbcCoordinate::collective;
  if (i == 0) {
    c = MbcCoordinate::collective;
  } else if (n % 2 == 0 && i == n - 1) {
    c = MbcCoordinate::differential;
    h = n / 2;
  } else {
    h = (i + 1) / 2;
    c = (i % 2 == 1) ? MbcCoordinate::cyclic_cos : MbcCoordinate::cyclic_sin;
  }
  if (harmonic) *harmonic = h;
  return c;
}

std::string mbc_suffix(int n, int i) {
  int h = 0;
  switch (mbc_coordinate(n, i, &h)) {
    case MbcCoordinate::collective: return ".collective";
    case MbcCoordinate::differential: return ".diff";
    case MbcCoordinate::cyclic_cos: return ".cos" + std::to_string(h);
    case MbcCoordinate::cyclic_sin: return ".sin" + std::to_string(h);
  }
  return "";
}

Matrix mbc_matrix(int n, double psi, int derivative) {
  if (n < 1) throw InputError("MBC: number of blades " + std::to_string(n) + ", expected >= 1");
  Matrix t = Matrix::Zero(n, n);
  const double shift = 0.5 * std::numbers::pi * derivative;
  for (int b = 0; b < n; ++b) {
    const double psib = psi + kTwoPi * b / n;
    for (int i = 0; i < n; ++i) {
      int h = 0;
      switch (mbc_coordinate(n, i, &h)) {
        case MbcCoordinate::collective: t(b, i) = derivative == 0 ? 1.0 : 0.0; break;
        case MbcCoordinate::differential:
          t(b, i) = derivative == 0 ? ((b + 1) % 2 == 0 ? 1.0 : -1.0) : 0.0;
          break;
        case MbcCoordinate::cyclic_cos: t(b, i) = std::pow(h, derivative) * std::cos(h * psib + shift); break;
        case MbcCoordinate::cyclic_sin: t(b, i) = std::pow(h, derivative) * std::sin(h * psib + shift); break;
      }
    }
  }
  return t;
}

int blade_count(const StateSpace& model) {
  struct Cat { const SignalList* list; const char* what; };
  const Cat cats[] = {{&model.states(), "state"}, {&model.inputs(), "input"},
                      {&model.disturbances(), "disturbance"}, {&model.outputs(), "output"}};
  int n = 0, example = -1;
  const Cat* first = nullptr;
  for (const Cat& c : cats) {
    int ex = -1;
    const int m = max_blade(*c.list, c.what, &ex);
    if (m == 0) continue;
    if (n == 0) {
      n = m;
      example = ex;
      first = &c;
    } else if (m != n) {
      throw InputError("MBC: N inconsistent: " + describe(*first->list, example, first->what) +
                       " implies " + std::to_string(n) + " blades but " +
                       describe(*c.list, ex, c.what) + " implies " + std::to_string(m));
    }
  }
  return n;
}

MbcLayout mbc_layout(const StateSpace& model, int num_blades) {
  MbcLayout layout;
  const int found = blade_count(model);
  layout.num_blades = num_blades > 0 ? num_blades : found;
  const int n = layout.num_blades;
  if (n == 0) return layout;
  const SignalList& xs = model.states();
  // State categories: first-order, displacement, rate (untagged order-2 states: OpenFAST order).
  std::vector<int> order2;
  for (int i = 0; i < static_cast<int>(xs.size()); ++i)
    if (xs[static_cast<size_t>(i)].derivative_order == 2) order2.push_back(i);
  std::vector<int> first, disp, rate;
  for (int i : rotating(xs)) {
    const Signal& s = xs[static_cast<size_t>(i)];
    if (s.derivative_order != 2) {
      first.push_back(i);
      continue;
    }
    StateKind kind = s.kind;
    if (kind == StateKind::none) {
      const auto pos = std::find(order2.begin(), order2.end(), i) - order2.begin();
      kind = (2 * pos < static_cast<long>(order2.size())) ? StateKind::displacement : StateKind::rate;
    }
    (kind == StateKind::rate ? rate : disp).push_back(i);
  }
  auto fs = make_sets(xs, n, "first-order state", first);
  auto ds = make_sets(xs, n, "displacement state", disp);
  auto rs = make_sets(xs, n, "rate state", rate);
  if (ds.size() != rs.size())
    throw InputError("MBC: " + std::to_string(ds.size()) + " rotating displacement sets but " +
                     std::to_string(rs.size()) + " rate sets; every second-order rotating DOF needs "
                     "a displacement and a rate state (check derivative_order and kind tags)");
  layout.state_sets = fs;
  const int offset = static_cast<int>(layout.state_sets.size());
  for (auto& d : ds) layout.state_sets.push_back(d);
  for (size_t j = 0; j < rs.size(); ++j) {
    rs[j].rate_of = offset + static_cast<int>(j);
    layout.state_sets.push_back(rs[j]);
  }
  layout.input_sets = make_sets(model.inputs(), n, "input", rotating(model.inputs()));
  layout.disturbance_sets = make_sets(model.disturbances(), n, "disturbance", rotating(model.disturbances()));
  layout.output_sets = make_sets(model.outputs(), n, "output", rotating(model.outputs()));
  return layout;
}

MbcTransform::MbcTransform(const StateSpace& m, int num_blades)
    : layout_(mbc_layout(m, num_blades)),
      nx_(m.num_states()),
      nu_(m.num_inputs()),
      nw_(m.num_disturbances()),
      ny_(m.num_outputs()) {
  const int n = layout_.num_blades;
  states_ = n ? mbc_signals(m.states(), layout_.state_sets, n) : m.states();
  inputs_ = n ? mbc_signals(m.inputs(), layout_.input_sets, n) : m.inputs();
  disturbances_ = n ? mbc_signals(m.disturbances(), layout_.disturbance_sets, n) : m.disturbances();
  outputs_ = n ? mbc_signals(m.outputs(), layout_.output_sets, n) : m.outputs();
}

Matrix MbcTransform::state_matrix(double psi, double omega, int derivative) const {
  const int n = layout_.num_blades;
  Matrix t = Matrix::Zero(nx_, nx_);
  if (derivative == 0) t.setIdentity();
  if (n == 0) return t;
  const Matrix block = mbc_matrix(n, psi, derivative);
  const Matrix next = omega * mbc_matrix(n, psi, derivative + 1);
  for (const MbcSet& set : layout_.state_sets) {
    place(t, set.blade_indices, set.indices, block);
    if (set.rate_of >= 0)
      place(t, set.blade_indices, layout_.state_sets[static_cast<size_t>(set.rate_of)].indices, next);
  }
  return t;
}

Matrix MbcTransform::input_matrix(double psi) const {
  return layout_.num_blades ? set_matrix(nu_, layout_.input_sets, layout_.num_blades, psi)
                            : Matrix::Identity(nu_, nu_);
}
Matrix MbcTransform::disturbance_matrix(double psi) const {
  return layout_.num_blades ? set_matrix(nw_, layout_.disturbance_sets, layout_.num_blades, psi)
                            : Matrix::Identity(nw_, nw_);
}
Matrix MbcTransform::output_matrix(double psi) const {
  return layout_.num_blades ? set_matrix(ny_, layout_.output_sets, layout_.num_blades, psi)
                            : Matrix::Identity(ny_, ny_);
}

StateSpace MbcTransform::apply(const StateSpace& r, double psi, double omega) const {
  if (r.num_states() != nx_ || r.num_inputs() != nu_ || r.num_disturbances() != nw_ ||
      r.num_outputs() != ny_)
    throw DimensionError("MBC: model dimensions differ from those the transformation was built for");
  const Matrix t1 = state_matrix(psi, omega);
  const Matrix dt1 = state_matrix(psi, omega, 1);
  const Eigen::PartialPivLU<Matrix> t1lu(t1);
  const Eigen::PartialPivLU<Matrix> tylu(output_matrix(psi));
  const Matrix tu = input_matrix(psi), tw = disturbance_matrix(psi);
  const Matrix A = t1lu.solve(r.A() * t1 - omega * dt1);
  const Matrix B = t1lu.solve(r.B() * tu), G = t1lu.solve(r.G() * tw);
  const Matrix C = tylu.solve(r.C() * t1), D = tylu.solve(r.D() * tu), H = tylu.solve(r.H() * tw);
  OperatingPoint op = r.operating_point();
  op.set_info("mbc", std::to_string(layout_.num_blades) + " blades");
  return StateSpace(A, B, G, C, D, H, states_, inputs_, disturbances_, outputs_, op);
}

PeriodicStateSpace mbc(const PeriodicStateSpace& model, int num_blades) {
  const MbcTransform t(model.reference(), num_blades);
  if (t.num_blades() == 0) return model;
  std::vector<StateSpace> out;
  for (int k = 0; k < model.num_samples(); ++k)
    out.push_back(t.apply(model.sample(k), model.azimuths()[static_cast<size_t>(k)], model.rotor_speed()));
  return PeriodicStateSpace(std::move(out), model.azimuths(), model.rotor_speed());
}

StateSpace mbc(const StateSpace& model, double psi, double omega, int num_blades) {
  return MbcTransform(model, num_blades).apply(model, psi, omega);
}

Matrix mbc_inverse_outputs(const MbcTransform& t, const std::vector<double>& psi, const Matrix& y) {
  if (static_cast<Eigen::Index>(psi.size()) != y.cols())
    throw DimensionError("mbc_inverse_outputs: " + std::to_string(psi.size()) + " azimuths for " +
                         std::to_string(y.cols()) + " output samples");
  Matrix out(y.rows(), y.cols());
  for (Eigen::Index k = 0; k < y.cols(); ++k) out.col(k) = t.output_matrix(psi[static_cast<size_t>(k)]) * y.col(k);
  return out;
}

}  // namespace ase
