#include "asekit/aero/gaf_file.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "asekit/io/document_reader.hpp"
#include "asekit/core/error.hpp"
#include "asekit/io/atomic_file.hpp"
#include "asekit/io/csv_table.hpp"
#include "asekit/io/document.hpp"
#include "asekit/io/nastran_bulk.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/io/yaml_model.hpp"

namespace ase {
namespace fs = std::filesystem;
using Reader = DocumentReader;
using json = nlohmann::json;

namespace {

ReferenceLength reference_kind(const Reader& r, const std::string& ptr) {
  if (!r.has(ptr)) return ReferenceLength::semichord;
  return r.at(ptr).choice<ReferenceLength>(
      {{"semichord", ReferenceLength::semichord}, {"chord", ReferenceLength::chord}});
}

// Long-format CSV mach,k,row,column,re,im into a set with the given names.
GafSet read_csv_data(const fs::path& csv, GafTable proto) {
  const auto t = read_csv_table(csv);
  const auto cm = t.column("mach"), ck = t.column("k"), cr = t.column("row"),
             cc = t.column("column"), cre = t.column("re"), cim = t.column("im");
  std::map<std::string, int> row_of, col_of;
  for (int i = 0; i < proto.num_modes(); ++i)
    row_of[proto.mode_names[static_cast<std::size_t>(i)]] = i;
  int j = 0;
  for (const auto* list : {&proto.mode_names, &proto.control_names, &proto.gust_names})
    for (const auto& n : *list) col_of[n] = j++;
  std::map<double, std::map<double, ComplexMatrix>> data;
  const int nm = proto.num_modes(), nc = proto.num_columns();
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string at = csv.string() + ": line " + std::to_string(t.lines[r]) + ": ";
    const auto ri = row_of.find(t.text(r, cr));
    const auto ci = col_of.find(t.text(r, cc));
    if (ri == row_of.end()) throw InputError(at + "row '" + t.text(r, cr) + "' is not a mode name");
    if (ci == col_of.end())
      throw InputError(at + "column '" + t.text(r, cc) + "' is not a mode, control or gust name");
    auto& q = data[t.number(r, cm)][t.number(r, ck)];
    if (q.size() == 0) q = ComplexMatrix::Constant(nm, nc, {NAN, NAN});
    q(ri->second, ci->second) = {t.number(r, cre), t.number(r, cim)};
  }
  GafSet set;
  for (auto& [mach, by_k] : data) {
    GafTable tab = proto;
    tab.mach = mach;
    for (auto& [k, q] : by_k) {
      if (!q.allFinite())
        throw InputError(csv.string() + ": Mach " + format_double(mach) + ", k " +
                         format_double(k) + ": some elements missing (expected " +
                         std::to_string(nm) + " x " + std::to_string(nc) + " rows per k)");
      tab.k.push_back(k);
      tab.qhh.push_back(q.leftCols(nm));
      tab.qhc.push_back(q.middleCols(nm, proto.num_controls()));
      tab.qhg.push_back(q.rightCols(proto.num_gusts()));
    }
    set.tables.push_back(std::move(tab));
  }
  return set;
}

std::vector<double> station_values(const Reader& r, const std::string& ptr, std::size_t n) {
  if (!r.has(ptr)) return {};
  auto v = r.numbers(ptr);
  if (v.size() != n)
    r.fail(ptr, "found " + std::to_string(v.size()) + " values, expected one per station (" +
                    std::to_string(n) + ")");
  return v;
}

std::vector<StripShape> read_shapes(const Reader& r, const std::string& ptr, std::size_t ns) {
  std::vector<StripShape> out;
  if (!r.has(ptr)) return out;
  const Node list = r.at(ptr);
  if (!list.is_list()) list.fail_expected("a list of {name, w, theta, beta}");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string p = ptr + "/" + std::to_string(i);
    r.keys(p, {"name", "w", "theta", "beta"});
    StripShape s;
    s.name = r.text(p + "/name");
    s.w = station_values(r, p + "/w", ns);
    s.theta = station_values(r, p + "/theta", ns);
    s.beta = station_values(r, p + "/beta", ns);
    out.push_back(std::move(s));
  }
  return out;
}

// Mode shapes from a CSV with columns mode,station,w,theta[,beta] (station 1-based).
std::vector<StripShape> read_shape_csv(const fs::path& csv, std::size_t ns) {
  const auto t = read_csv_table(csv);
  const auto cm = t.column("mode"), cs = t.column("station"), cw = t.column("w"),
             ct = t.column("theta");
  const bool has_beta = t.has_column("beta");
  std::vector<StripShape> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string& name = t.text(r, cm);
    auto it =
        std::find_if(out.begin(), out.end(), [&](const StripShape& s) { return s.name == name; });
    if (it == out.end()) {
      out.push_back({name, std::vector<double>(ns, NAN), std::vector<double>(ns, NAN),
                     std::vector<double>(ns, 0.0)});
      it = out.end() - 1;
    }
    const double st = t.number(r, cs);
    if (st < 1 || st > static_cast<double>(ns) || st != std::floor(st))
      throw InputError(csv.string() + ": line " + std::to_string(t.lines[r]) + ": station " +
                       t.text(r, cs) + ", expected 1.." + std::to_string(ns));
    const auto s = static_cast<std::size_t>(st) - 1;
    it->w[s] = t.number(r, cw);
    it->theta[s] = t.number(r, ct);
    if (has_beta) it->beta[s] = t.number(r, t.column("beta"));
  }
  for (const auto& s : out)
    for (std::size_t i = 0; i < ns; ++i)
      if (std::isnan(s.w[i]) || std::isnan(s.theta[i]))
        throw InputError(csv.string() + ": mode '" + s.name + "' has no row for station " +
                         std::to_string(i + 1));
  return out;
}

}  // namespace

namespace detail {
// gaf_op4.cpp: the matrices of an OUTPUT4 file (the only use of io's OP4 reader).
std::vector<ComplexMatrix> read_op4_matrices(const fs::path& op4, const std::string& name);
}  // namespace detail

namespace {

GafSet read_op4_source(const Reader& r, const fs::path& dir) {
  r.keys("/op4", {"file", "matrix", "reference_chord", "mach", "k", "bdf"});
  const fs::path op4 = dir / r.text("/op4/file");
  const std::string name = r.has("/op4/matrix") ? r.text("/op4/matrix") : "QHH";
  std::vector<MachK> pairs;
  double refc = r.number_or("/op4/reference_chord", 0.0);
  if (r.has("/op4/mach") || r.has("/op4/k")) {
    // Explicit lists act as one MKAERO1 card.
    pairs = mkaero_pairs(r.numbers("/op4/mach"), r.numbers("/op4/k"));
  } else if (r.has("/op4/bdf")) {
    const NastranAeroCards cards = read_nastran_aero_cards(dir / r.text("/op4/bdf"));
    pairs = cards.pairs;
    if (refc <= 0.0) refc = cards.refc;
  }
  if (pairs.empty()) r.fail("/op4", "expected bdf (MKAERO1 cards) or both mach and k lists");
  if (!(refc > 0.0))
    r.fail("/op4/reference_chord",
           "no reference chord (AERO REFC in the deck, or reference_chord)");
  const auto matrices = detail::read_op4_matrices(op4, name);
  GafSet set;
  try {
    set = gaf_set_from_qhh_matrices(matrices, pairs, refc, op4.string());
  } catch (const InputError& e) {  // name the key whose lists disagree with the file
    r.fail(r.has("/op4/k") ? "/op4/k" : "/op4/bdf", e.what());
  }
  const auto names = r.names("/modes");
  for (auto& t : set.tables) {
    if (!names.empty()) {
      if (static_cast<int>(names.size()) != t.num_modes())
        r.fail("/modes", "found " + std::to_string(names.size()) + " names for " +
                             std::to_string(t.num_modes()) + " modes in " + op4.string());
      t.mode_names = names;
    }
  }
  return set;
}

}  // namespace

StripModel read_strip_model(const fs::path& yaml_path, std::vector<double>* k_out) {
  const Reader r{Document::load(yaml_path)};
  const fs::path dir = yaml_path.parent_path();
  const std::string b = "/strip_theory";
  r.keys(b, {"reference_semichord", "gust_reference_x", "mach", "k", "stations_file", "stations",
             "modes_file", "modes", "controls", "gusts"});
  StripModel m;
  m.reference_semichord = r.number(b + "/reference_semichord");
  m.gust_reference_x = r.number_or(b + "/gust_reference_x", 0.0);
  m.mach = r.number_or(b + "/mach", 0.0);
  if (k_out) *k_out = r.k_list(b + "/k");
  if (r.has(b + "/stations_file")) {
    const auto t = read_csv_table(dir / r.text(b + "/stations_file"));
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      StripStation s;
      s.y = t.number(i, t.column("y"));
      s.section.semichord = t.number(i, t.column("semichord"));
      s.section.axis = t.number(i, t.column("axis"));
      s.section.hinge = t.has_column("hinge") ? t.number(i, t.column("hinge")) : 1.0;
      s.x_mid = t.has_column("x_mid") ? t.number(i, t.column("x_mid")) : 0.0;
      s.weight = t.has_column("weight") ? t.number(i, t.column("weight")) : -1.0;
      m.stations.push_back(s);
    }
  } else {
    const Node st = r.at(b + "/stations");
    if (!st.is_list()) st.fail_expected("a list of stations {y, semichord, axis, ...}");
    for (std::size_t i = 0; i < st.size(); ++i) {
      const std::string p = b + "/stations/" + std::to_string(i);
      r.keys(p, {"y", "semichord", "axis", "hinge", "x_mid", "weight"});
      StripStation s;
      s.y = r.number_or(p + "/y", 0.0);
      s.section.semichord = r.number(p + "/semichord");
      s.section.axis = r.number_or(p + "/axis", 0.0);
      s.section.hinge = r.number_or(p + "/hinge", 1.0);
      s.x_mid = r.number_or(p + "/x_mid", 0.0);
      s.weight = r.number_or(p + "/weight", -1.0);
      m.stations.push_back(s);
    }
  }
  const std::size_t ns = m.stations.size();
  m.modes = r.has(b + "/modes_file") ? read_shape_csv(dir / r.text(b + "/modes_file"), ns)
                                     : read_shapes(r, b + "/modes", ns);
  m.controls = read_shapes(r, b + "/controls", ns);
  m.gusts = r.names(b + "/gusts");
  return m;
}

GafSet read_gaf_source(const fs::path& path) {
  const Reader r{Document::load(path)};
  r.doc.require_kind("gaf", "a GAF source file");
  r.keys("/", {"asekit", "kind", "asekit_gaf", "convention", "reference_length",
               "reference_length_is", "gust_reference_x", "modes", "controls", "gusts", "source",
               "data", "strip_theory", "op4"});
  const fs::path dir = path.parent_path();
  GafSet set;
  if (r.has("/strip_theory")) {
    std::vector<double> k;
    const StripModel m = read_strip_model(path, &k);
    set.tables.push_back(strip_theory_gaf(m, k));
    set.tables.back().source = path.string() + ": " + set.tables.back().source;
  } else if (r.has("/op4")) {
    set = read_op4_source(r, dir);
  } else if (r.has("/data")) {
    GafTable proto;
    proto.reference_length = r.number("/reference_length");
    proto.reference_kind = reference_kind(r, "/reference_length_is");
    proto.gust_reference_x = r.number_or("/gust_reference_x", 0.0);
    proto.mode_names = r.names("/modes");
    proto.control_names = r.names("/controls");
    proto.gust_names = r.names("/gusts");
    if (proto.mode_names.empty()) r.fail("/modes", "expected the list of mode names");
    proto.source = r.has("/source") ? r.text("/source") : path.string();
    set = read_csv_data(dir / r.text("/data"), proto);
  } else {
    r.doc.root().fail_expected("a mapping with one of the keys data, strip_theory or op4");
  }
  set.validate(path.string());
  return set;
}

void write_gaf_set(const GafSet& set, const fs::path& yaml_path) {
  const GafTable& f = set.tables.at(0);
  const fs::path csv = yaml_path.parent_path() / (yaml_path.stem().string() + "_data.csv");
  std::vector<std::string> cols = f.mode_names;
  cols.insert(cols.end(), f.control_names.begin(), f.control_names.end());
  cols.insert(cols.end(), f.gust_names.begin(), f.gust_names.end());
  write_text_atomically(csv, [&](std::ostream& out) {
    out << "mach,k,row,column,re,im\n";
    for (const auto& t : set.tables)
      for (int l = 0; l < t.num_k(); ++l) {
        const ComplexMatrix q = t.all_columns(l);
        for (int j = 0; j < t.num_columns(); ++j)
          for (int i = 0; i < t.num_modes(); ++i)
            out << format_double(t.mach) << ',' << format_double(t.k[static_cast<std::size_t>(l)])
                << ',' << t.mode_names[static_cast<std::size_t>(i)] << ','
                << cols[static_cast<std::size_t>(j)] << ',' << format_double(q(i, j).real()) << ','
                << format_double(q(i, j).imag()) << '\n';
      }
  });
  json t;
  t["asekit_gaf"] = 1;
  t["convention"] =
      "f_h = q [Q_hh xi + Q_hc delta + Q_hg w_g / V] (Nastran QHH sign), k = omega b / V";
  t["reference_length"] = f.reference_length;
  t["reference_length_is"] = f.reference_kind == ReferenceLength::chord ? "chord" : "semichord";
  t["gust_reference_x"] = f.gust_reference_x;
  t["modes"] = f.mode_names;
  t["controls"] = f.control_names;
  t["gusts"] = f.gust_names;
  t["source"] = f.source;
  t["data"] = csv.filename().string();
  write_text_atomically(yaml_path, [&](std::ostream& out) { emit_yaml_tree(t, out); });
}

std::vector<MachK> mkaero_pairs(const std::vector<double>& mach, const std::vector<double>& k) {
  std::vector<MachK> pairs;
  for (double m : mach)
    for (double kk : k) pairs.push_back({m, kk});
  return pairs;
}

GafSet gaf_set_from_qhh_matrices(const std::vector<ComplexMatrix>& matrices,
                                 const std::vector<MachK>& pairs, double refc,
                                 const std::string& source) {
  std::vector<double> machs;
  for (const auto& p : pairs)
    if (std::find(machs.begin(), machs.end(), p.mach) == machs.end()) machs.push_back(p.mach);
  if (matrices.size() != pairs.size())
    throw InputError(source + ": found " + std::to_string(matrices.size()) +
                     " QHH matrices, expected " + std::to_string(pairs.size()) + " (" +
                     std::to_string(machs.size()) + " Mach x " +
                     std::to_string(machs.empty() ? 0 : pairs.size() / machs.size()) +
                     " k, one per MKAERO pair); check the k and Mach lists");
  GafSet set;
  for (double m : machs) {
    GafTable t;
    t.mach = m;
    t.reference_length = refc;
    t.reference_kind = ReferenceLength::chord;
    t.source = source;
    std::vector<std::pair<double, const ComplexMatrix*>> byk;
    for (std::size_t n = 0; n < pairs.size(); ++n)
      if (pairs[n].mach == m) byk.emplace_back(pairs[n].k, &matrices[n]);
    // MKAERO1 cards may list k in any order; tables are increasing in k.
    std::stable_sort(byk.begin(), byk.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [kk, q] : byk) {
      if (q->rows() != q->cols())
        throw InputError(source + ": QHH at Mach " + format_double(m) + ", k " + format_double(kk) +
                         " is " + std::to_string(q->rows()) + " x " + std::to_string(q->cols()) +
                         ", expected a square modes x modes matrix");
      t.k.push_back(kk);
      t.qhh.push_back(*q);
    }
    set.tables.push_back(std::move(t));
  }
  set.validate(source);
  return set;
}

NastranAeroCards nastran_aero_cards(const NastranDeck& deck) {
  NastranAeroCards out;
  auto add = [](std::vector<double>& v, double x) {
    if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
  };
  auto add_pairs = [&](const std::vector<MachK>& p) {
    for (const MachK& q : p) {
      add(out.mach, q.mach);
      add(out.k, q.k);
    }
    out.pairs.insert(out.pairs.end(), p.begin(), p.end());
  };
  for (const NastranCard& c : deck.cards) {
    if (c.name == "MKAERO1") {
      // Fields 1-8: Mach numbers; fields 9-16 (the continuation): reduced frequencies.
      std::vector<double> machs, ks;
      for (int n = 1; n <= 8; ++n)
        if (!c.blank(n)) machs.push_back(c.real(n, "M" + std::to_string(n)));
      for (int n = 9; n <= std::min(c.size(), 16); ++n)
        if (!c.blank(n)) ks.push_back(c.real(n, "K" + std::to_string(n - 8)));
      if (machs.empty() || ks.empty())
        c.fail("expected Mach numbers (fields 2-9) and reduced frequencies (continuation)");
      add_pairs(mkaero_pairs(machs, ks));
    } else if (c.name == "MKAERO2") {
      // Pairs M1 K1 M2 K2 ... (every field pair of every line).
      std::vector<MachK> p;
      for (int n = 1; n + 1 <= c.size(); n += 2) {
        if (c.blank(n) && c.blank(n + 1)) continue;
        p.push_back({c.real(n, "M"), c.real(n + 1, "K")});
      }
      if (p.empty()) c.fail("expected (Mach, reduced frequency) pairs");
      add_pairs(p);
    } else if (c.name == "AERO") {
      out.refc = c.real(3, "REFC");
    }
  }
  if (out.mach.empty() || out.k.empty())
    throw InputError(deck.path.string() +
                     ": no MKAERO1 or MKAERO2 card with Mach numbers and reduced frequencies");
  return out;
}

NastranAeroCards read_nastran_aero_cards(const fs::path& bdf) {
  return nastran_aero_cards(read_nastran_deck(bdf));
}

}  // namespace ase
