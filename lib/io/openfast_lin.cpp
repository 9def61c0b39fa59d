#include "asekit/io/openfast_lin.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "asekit/core/error.hpp"
#include "asekit/io/detail/utf8.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

namespace fs = std::filesystem;

namespace {

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

/// Signal names must be usable in selections (docs/model-format.md): letters, digits, '_'.
std::string sanitize(std::string_view s) {
  std::string out;
  for (char c : s) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) != 0;
    if (ok) {
      out += c;
    } else if (!out.empty() && out.back() != '_') {
      out += '_';
    }
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

struct LinReader {
  fs::path path;
  std::vector<std::string> lines;
  size_t pos = 0;  // index of the next line to read (0-based)

  [[noreturn]] void fail(size_t line_index, const std::string& what) const {
    throw InputError(path.string() + ": line " + std::to_string(line_index + 1) + ": " + what);
  }

  /// A number from the file: '***' (Fortran could not fit the value in its field) and other
  /// text throw with the field named.
  double number(const std::string& text, size_t line_index, const std::string& field) const {
    if (text.find('*') != std::string::npos)
      fail(line_index, field + " is '" + text +
                           "' (OpenFAST printed asterisks: the value overflowed its output "
                           "field), expected a number");
    double v = 0;
    if (!parse_double(text, v)) fail(line_index, field + " is '" + text + "', expected a number");
    if (!std::isfinite(v)) fail(line_index, field + " is " + text + ", expected a finite number");
    return v;
  }

  /// The value after "key:" on a simulation-information line ("Rotor Speed:  0.94 rad/s").
  double info_value(size_t i, const std::string& key) const {
    const std::string& l = lines[i];
    std::istringstream ss(l.substr(l.find(':') + 1));
    std::string tok;
    ss >> tok;
    return number(tok, i, "'" + key + "'");
  }

  int info_count(size_t i, const std::string& key) const {
    const double v = info_value(i, key);
    if (v < 0 || v != std::floor(v) || v > 1e8)
      fail(i, "'" + key + "' is " + format_double(v) + ", expected a count");
    return static_cast<int>(v);
  }
};

/// Splits "ED ... DOF_BF(1,1)), m/s" into text and unit; OpenFAST outputs write "(m)".
std::pair<std::string, std::string> split_unit(const std::string& description) {
  const auto comma = description.rfind(',');
  if (comma == std::string::npos) return {description, ""};
  std::string unit = trim(std::string_view(description).substr(comma + 1));
  // A comma inside "(1,1)" is not a unit separator.
  if (unit.find(')') != std::string::npos && unit.front() != '(') return {description, ""};
  if (unit.size() >= 2 && unit.front() == '(' && unit.back() == ')')
    unit = unit.substr(1, unit.size() - 2);
  if (unit == "-") unit.clear();
  return {trim(std::string_view(description).substr(0, comma)), unit};
}

Signal signal_from_row(const LinReader& r, size_t i, bool rotating, int order,
                       const std::string& description, bool is_state) {
  Signal s;
  s.description = description;
  s.frame = rotating ? Frame::rotating : Frame::fixed;
  s.derivative_order = order;
  auto [text, unit] = split_unit(description);
  s.unit = unit;
  static const std::string rate_prefix = "First time derivative of ";
  std::string module, rest = text;
  if (const auto sp = text.find(' '); sp != std::string::npos) {
    module = text.substr(0, sp);
    rest = trim(std::string_view(text).substr(sp + 1));
  }
  const bool is_rate = is_state && rest.starts_with(rate_prefix);
  if (is_rate) rest = rest.substr(rate_prefix.size());
  static const std::regex dof_index(
      R"(internal DOF index = (?:DOF_)?([A-Za-z0-9_]+(?:\([0-9, ]+\))?))");
  std::smatch m;
  std::string base;
  if (std::regex_search(rest, m, dof_index)) {
    base = sanitize(module + "_" + m[1].str());
  } else {
    base = sanitize(module + "_" + rest);
  }
  s.name = is_rate ? base + "_dot" : base;
  if (is_state && order == 2) s.kind = is_rate ? StateKind::rate : StateKind::displacement;
  if (rotating) {
    static const std::regex blade(R"([Bb]lade\s*([0-9]{1,4}))");
    if (std::regex_search(text, m, blade)) {
      s.blade = std::stoi(m[1].str());
    } else if (!base.empty() && std::isdigit(static_cast<unsigned char>(base.back()))) {
      s.blade = base.back() - '0';  // channel names end with the blade number: RootMyc1
    }
    if (s.blade < 1)
      r.fail(i, "signal '" + s.name + "' is in the rotating frame but its description '" +
                    description + "' names no blade (expected 'blade N' or a channel ending in N)");
  }
  return s;
}

/// Reads a table "Order of ...:" at r.pos (the title line) with n rows.
SignalList read_table(LinReader& r, int n, bool is_state, const char* what) {
  const size_t title = r.pos;
  r.pos += 3;  // title, column names, dashes
  SignalList out;
  for (int k = 0; k < n; ++k, ++r.pos) {
    if (r.pos >= r.lines.size())
      r.fail(title, std::string("the table of ") + what + " ends after " + std::to_string(k) +
                        " of " + std::to_string(n) + " rows (file truncated?)");
    const std::string& l = r.lines[r.pos];
    std::vector<std::pair<std::string, size_t>> toks;  // token and its end position
    for (size_t a = l.find_first_not_of(" \t"); a != std::string::npos;
         a = l.find_first_not_of(" \t", a)) {
      const size_t b = std::min(l.find_first_of(" \t", a), l.size());
      toks.emplace_back(l.substr(a, b - a), b);
      a = b;
    }
    size_t flag = 2;  // index, operating point (one or more values), T/F, order, description
    while (flag < toks.size() && toks[flag].first != "T" && toks[flag].first != "F") ++flag;
    if (toks.empty() || toks[0].first != std::to_string(k + 1) || flag + 1 >= toks.size())
      r.fail(r.pos, std::string("row ") + std::to_string(k + 1) + " of the " + what +
                        " table: found '" + trim(l) +
                        "', expected 'index value T|F derivative-order description'");
    const std::string& order_text = toks[flag + 1].first;
    const bool has_order =
        order_text.size() == 1 && std::isdigit(static_cast<unsigned char>(order_text[0]));
    if (has_order && order_text[0] > '2')
      r.fail(r.pos, std::string("derivative order of ") + what + " " + std::to_string(k + 1) +
                        " is '" + order_text + "', expected 0, 1 or 2");
    if (!has_order && is_state)
      r.fail(r.pos, std::string("state ") + std::to_string(k + 1) +
                        " has no derivative order (found '" + order_text + "', expected 1 or 2)");
    // Older OpenFAST tables of inputs and outputs have no "Derivative Order" column: order 0.
    const size_t description_start = has_order ? toks[flag + 1].second : toks[flag].second;
    const std::string description = trim(std::string_view(l).substr(description_start));
    out.push_back(signal_from_row(r, r.pos, toks[flag].first == "T",
                                  has_order ? order_text[0] - '0' : 0, description, is_state));
  }
  // Descriptions can repeat (two modules with the same channel): keep names unique.
  std::set<std::string> seen;
  for (size_t i = 0; i < out.size(); ++i)
    if (!seen.insert(out[i].name).second) {
      out[i].name += "_" + std::to_string(i + 1);
      seen.insert(out[i].name);
    }
  return out;
}

Matrix read_matrix_block(LinReader& r, const std::string& name, long rows, long cols) {
  const size_t header = r.pos++;
  Matrix m(rows, cols);
  for (long i = 0; i < rows; ++i, ++r.pos) {
    if (r.pos >= r.lines.size())
      r.fail(header, name + " ends after " + std::to_string(i) + " of " + std::to_string(rows) +
                         " rows (file truncated?)");
    std::istringstream ss(r.lines[r.pos]);
    std::string tok;
    long j = 0;
    while (ss >> tok) {
      const std::string field =
          name + "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")";
      if (j >= cols)
        r.fail(r.pos, "row " + std::to_string(i + 1) + " of " + name + " has more than " +
                          std::to_string(cols) + " values");
      m(i, j++) = r.number(tok, r.pos, field);
    }
    if (j != cols)
      r.fail(r.pos, "row " + std::to_string(i + 1) + " of " + name + " has " + std::to_string(j) +
                        " values, expected " + std::to_string(cols));
  }
  return m;
}

}  // namespace

StateSpace read_openfast_lin(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open");
  LinReader r{path, {}, 0};
  for (std::string l; std::getline(in, l);) {
    l = detail::utf8_text(l);  // Fortran output may be Latin-1: outputs must be UTF-8
    if (!l.empty() && l.back() == '\r') l.pop_back();
    r.lines.push_back(std::move(l));
  }
  OperatingPoint op;
  int nx = -1, nu = 0, ny = 0;
  SignalList states, inputs, outputs;
  Matrix A, B, C, D;
  bool have_a = false;
  static const std::regex matrix_header(
      R"(^\s*([A-Za-z][A-Za-z0-9]*):\s*([0-9]+)\s*x\s*([0-9]+)\s*$)");
  while (r.pos < r.lines.size()) {
    const std::string l = trim(r.lines[r.pos]);
    const size_t i = r.pos;
    std::smatch m;
    if (l.starts_with("Linearized model:")) {
      op.set_info("generator", trim(std::string_view(l).substr(17)));
    } else if (l.starts_with("Description from the FAST input file:")) {
      op.set_info("description", trim(std::string_view(l).substr(37)));
    } else if (l.starts_with("Simulation time:")) {
      op.set("time", r.info_value(i, "Simulation time"), "s");
    } else if (l.starts_with("Rotor Speed:")) {
      op.set(op::rotor_speed, r.info_value(i, "Rotor Speed"), "rad/s");
    } else if (l.starts_with("Azimuth:")) {
      op.set(op::azimuth, r.info_value(i, "Azimuth"), "rad");
    } else if (l.starts_with("Wind Speed:")) {
      op.set(op::wind_speed, r.info_value(i, "Wind Speed"), "m/s");
    } else if (l.starts_with("Number of continuous states:")) {
      nx = r.info_count(i, "Number of continuous states");
    } else if (l.starts_with("Number of discrete states:") ||
               l.starts_with("Number of constraint states:")) {
      const std::string key = l.substr(0, l.find(':'));
      if (r.info_count(i, key) != 0)
        r.fail(i, "'" + key + "' is not 0; only continuous states are supported");
    } else if (l.starts_with("Number of inputs:")) {
      nu = r.info_count(i, "Number of inputs");
    } else if (l.starts_with("Number of outputs:")) {
      ny = r.info_count(i, "Number of outputs");
    } else if (l.starts_with("Order of continuous states:")) {
      if (nx < 0) r.fail(i, "state table before 'Number of continuous states'");
      states = read_table(r, nx, true, "states");
      continue;
    } else if (l.starts_with("Order of inputs:")) {
      inputs = read_table(r, nu, false, "inputs");
      continue;
    } else if (l.starts_with("Order of outputs:")) {
      outputs = read_table(r, ny, false, "outputs");
      continue;
    } else if (std::regex_match(l, m, matrix_header)) {
      const std::string name = m[1].str();
      if (m[2].length() > 8 || m[3].length() > 8)
        r.fail(i, name + ": size '" + l + "' is too large");
      const long rows = std::stol(m[2].str()), cols = std::stol(m[3].str());
      auto expect = [&](long er, long ec) {
        if (rows != er || cols != ec)
          r.fail(i, name + " is " + std::to_string(rows) + " x " + std::to_string(cols) +
                        ", expected " + std::to_string(er) + " x " + std::to_string(ec) +
                        " from the numbers of states, inputs and outputs");
      };
      // dUdu, dUdy and the Jacobian blocks (dXdx, ...) are not part of the state-space model:
      // their rows are skipped unread.
      if (name == "A") {
        expect(nx, nx);
        A = read_matrix_block(r, name, rows, cols);
        have_a = true;
      } else if (name == "B") {
        expect(nx, nu);
        B = read_matrix_block(r, name, rows, cols);
      } else if (name == "C") {
        expect(ny, nx);
        C = read_matrix_block(r, name, rows, cols);
      } else if (name == "D") {
        expect(ny, nu);
        D = read_matrix_block(r, name, rows, cols);
      } else {
        r.pos = std::min(r.lines.size(), r.pos + 1 + static_cast<size_t>(rows));
      }
      continue;
    }
    ++r.pos;
  }
  if (nx < 0)
    throw InputError(path.string() +
                     ": no 'Number of continuous states' line; not an OpenFAST .lin file?");
  if (static_cast<int>(states.size()) != nx)
    throw InputError(path.string() + ": no 'Order of continuous states' table for " +
                     std::to_string(nx) + " states");
  if (static_cast<int>(inputs.size()) != nu)
    throw InputError(path.string() + ": no 'Order of inputs' table for " + std::to_string(nu) +
                     " inputs");
  if (static_cast<int>(outputs.size()) != ny)
    throw InputError(path.string() + ": no 'Order of outputs' table for " + std::to_string(ny) +
                     " outputs");
  if (!have_a && nx > 0)
    throw InputError(path.string() + ": no matrix 'A: " + std::to_string(nx) + " x " +
                     std::to_string(nx) + "'");
  auto missing = [&](const Matrix& mat, long er, long ec, const char* name) {
    if (mat.size() == 0 && er * ec > 0)
      throw InputError(path.string() + ": no matrix '" + name + ": " + std::to_string(er) + " x " +
                       std::to_string(ec) + "'");
  };
  missing(B, nx, nu, "B");
  missing(C, ny, nx, "C");
  missing(D, ny, nu, "D");
  op.set_info("source", path.filename().string());
  if (A.size() == 0) A.resize(nx, nx);
  if (B.size() == 0) B.resize(nx, nu);
  if (C.size() == 0) C.resize(ny, nx);
  if (D.size() == 0) D.resize(ny, nu);
  try {
    return StateSpace::without_disturbances(std::move(A), std::move(B), std::move(C), std::move(D),
                                            std::move(states), std::move(inputs),
                                            std::move(outputs), std::move(op));
  } catch (const Error& e) {
    throw InputError(path.string() + ": " + e.what());
  }
}

PeriodicStateSpace read_openfast_lin_set(const std::vector<fs::path>& paths) {
  if (paths.empty()) throw InputError("no .lin file given");
  struct Sample {
    fs::path path;
    StateSpace model;
    double azimuth;
  };
  std::vector<Sample> samples;
  const double two_pi = 2.0 * std::numbers::pi;
  for (const auto& p : paths) {
    StateSpace s = read_openfast_lin(p);
    const double psi = s.operating_point().get(op::azimuth).value_or(0.0);
    double wrapped = std::fmod(psi, two_pi);
    if (wrapped < 0) wrapped += two_pi;
    if (wrapped >= two_pi) wrapped = 0.0;
    samples.push_back({p, std::move(s), wrapped});
  }
  const Sample& first = samples.front();
  for (const char* key : {"rotor_speed", "wind_speed"}) {
    const auto ref = first.model.operating_point().get(key);
    for (const auto& s : samples) {
      const auto v = s.model.operating_point().get(key);
      if (v != ref)
        throw InputError("the .lin files are not of one operating point: " + first.path.string() +
                         " has " + key + " = " + (ref ? format_double(*ref) : "none") + " but " +
                         s.path.string() + " has " + (v ? format_double(*v) : "none") +
                         "; give the files of one rotor speed and wind speed");
    }
  }
  const double omega = first.model.operating_point().get(op::rotor_speed).value_or(0.0);
  if (!(omega > 0))
    throw InputError(first.path.string() + ": rotor speed " + format_double(omega) +
                     " rad/s: files of a rotor that does not turn cannot form a periodic model; "
                     "read one file");
  for (const auto& s : samples) {
    auto differ = [&](const char* what) {
      throw InputError(s.path.string() + " has other " + what + " than " + first.path.string() +
                       "; the files of a periodic model must come from one linearization run");
    };
    if (s.model.states() != first.model.states()) differ("states");
    if (s.model.inputs() != first.model.inputs()) differ("inputs");
    if (s.model.outputs() != first.model.outputs()) differ("outputs");
  }
  std::stable_sort(samples.begin(), samples.end(),
                   [](const Sample& a, const Sample& b) { return a.azimuth < b.azimuth; });
  std::vector<StateSpace> models;
  std::vector<double> azimuths;
  for (size_t k = 0; k < samples.size(); ++k) {
    if (k > 0 && samples[k].azimuth == samples[k - 1].azimuth)
      throw InputError(samples[k - 1].path.string() + " and " + samples[k].path.string() +
                       " are at the same azimuth " + format_double(samples[k].azimuth) + " rad");
    models.push_back(samples[k].model);
    azimuths.push_back(samples[k].azimuth);
  }
  return PeriodicStateSpace(std::move(models), std::move(azimuths), omega);
}

}  // namespace ase
