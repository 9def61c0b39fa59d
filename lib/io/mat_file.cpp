#include "io/mat_file.hpp"

#include <matio.h>

#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <regex>
#include <set>
#include <string>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace ase {

namespace fs = std::filesystem;

namespace {

// matio reports problems through a log function that prints by default; the library never
// prints, so the last message is kept for the exception text instead.
thread_local std::string matio_message;
void keep_matio_message(int, char* message) { matio_message = message ? message : ""; }
void silence_matio() {
  static std::once_flag once;
  std::call_once(once, [] { Mat_LogInitFunc("asekit", keep_matio_message); });
}

struct VarDeleter {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using Var = std::unique_ptr<matvar_t, VarDeleter>;

// ------------------------------------------------------------------------------------------
// Text: .mat char arrays are UTF-16 code units; asekit strings are UTF-8.
// ------------------------------------------------------------------------------------------
std::u16string utf8_to_utf16(const std::string& s) {
  std::u16string out;
  for (size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    char32_t cp = c;
    size_t len = 1;
    if (c >= 0xF0) {
      len = 4;
      cp = c & 0x07;
    } else if (c >= 0xE0) {
      len = 3;
      cp = c & 0x0F;
    } else if (c >= 0xC0) {
      len = 2;
      cp = c & 0x1F;
    }
    if (i + len > s.size()) {  // malformed tail: keep the byte
      len = 1;
      cp = c;
    }
    for (size_t k = 1; k < len; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    if (cp >= 0x10000) {
      cp -= 0x10000;
      out += static_cast<char16_t>(0xD800 + (cp >> 10));
      out += static_cast<char16_t>(0xDC00 + (cp & 0x3FF));
    } else {
      out += static_cast<char16_t>(cp);
    }
    i += len;
  }
  return out;
}

void append_utf8(std::string& out, char32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// ------------------------------------------------------------------------------------------
// Writing
// ------------------------------------------------------------------------------------------
matvar_t* make_text(const std::string& s) {
  std::u16string u = utf8_to_utf16(s);
  size_t dims[2] = {u.empty() ? 0u : 1u, u.size()};
  return Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT16, 2, dims, u.empty() ? nullptr : u.data(), 0);
}

matvar_t* make_matrix(const char* name, const Matrix& m) {
  size_t dims[2] = {static_cast<size_t>(m.rows()), static_cast<size_t>(m.cols())};
  return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                       m.size() ? const_cast<double*>(m.data()) : nullptr, 0);
}

matvar_t* make_column(const char* name, const std::vector<double>& v) {
  size_t dims[2] = {v.size(), 1};
  return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                       v.empty() ? nullptr : const_cast<double*>(v.data()), 0);
}

matvar_t* make_cellstr(const char* name, const std::vector<std::string>& items) {
  size_t dims[2] = {items.size(), 1};
  matvar_t* cell = Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0);
  for (size_t i = 0; i < items.size(); ++i) Mat_VarSetCell(cell, static_cast<int>(i), make_text(items[i]));
  return cell;
}

bool is_identifier(const std::string& s) {
  static const std::regex id("[A-Za-z][A-Za-z0-9_]{0,62}");
  return std::regex_match(s, id);
}

/// A 1 x 1 struct with the given fields (each value already a matvar).
matvar_t* make_struct(const char* name, const std::vector<std::pair<std::string, matvar_t*>>& fields,
                      const fs::path& path, const char* what) {
  std::vector<const char*> names;
  for (const auto& [k, v] : fields) {
    if (!is_identifier(k)) {
      for (const auto& f : fields) Mat_VarFree(f.second);
      throw InputError(path.string() + ": " + what + " '" + k +
                       "' cannot be a MATLAB struct field (expected a letter followed by letters, "
                       "digits or '_', at most 63 characters)");
    }
    names.push_back(k.c_str());
  }
  size_t dims[2] = {1, 1};
  matvar_t* st = Mat_VarCreateStruct(name, 2, dims, names.empty() ? nullptr : names.data(),
                                     static_cast<unsigned>(names.size()));
  for (const auto& [k, v] : fields) Mat_VarSetStructFieldByName(st, k.c_str(), 0, v);
  return st;
}

struct OpVars {
  matvar_t *values, *units, *info;
};

OpVars make_op(const OperatingPoint& op, const std::string& prefix, bool named, const fs::path& path) {
  std::vector<std::pair<std::string, matvar_t*>> values, units, info;
  for (const auto& p : op.parameters) {
    size_t dims[2] = {1, 1};
    double v = p.value;
    values.emplace_back(p.name, Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &v, 0));
    units.emplace_back(p.name, make_text(p.unit));
  }
  for (const auto& [k, v] : op.info) info.emplace_back(k, make_text(v));
  auto nm = [&](const std::string& s) { return named ? s : std::string(); };
  const std::string n1 = nm(prefix), n2 = nm(prefix + "_units"), n3 = nm(prefix + "_info");
  auto c = [](const std::string& s) { return s.empty() ? nullptr : s.c_str(); };
  OpVars out{};
  try {
    out.values = make_struct(c(n1), values, path, "operating-point parameter");
  } catch (...) {
    for (auto& f : units) Mat_VarFree(f.second);
    for (auto& f : info) Mat_VarFree(f.second);
    throw;
  }
  out.units = make_struct(c(n2), units, path, "operating-point parameter");
  try {
    out.info = make_struct(c(n3), info, path, "operating-point info key");
  } catch (...) {
    Mat_VarFree(out.values);
    Mat_VarFree(out.units);
    throw;
  }
  return out;
}

class MatWriter {
 public:
  MatWriter(const fs::path& tmp, const fs::path& target) : target_(target) {
    silence_matio();
    mat_ = Mat_CreateVer(tmp.string().c_str(), nullptr, MAT_FT_MAT5);
    if (!mat_) throw InputError(target.string() + ": cannot create .mat file (" + matio_message + ")");
  }
  ~MatWriter() {
    if (mat_) Mat_Close(mat_);
  }
  MatWriter(const MatWriter&) = delete;
  MatWriter& operator=(const MatWriter&) = delete;

  void put(matvar_t* raw) {
    Var v(raw);
    if (!v) throw InputError(target_.string() + ": matio could not create a variable (" + matio_message + ")");
    if (Mat_VarWrite(mat_, v.get(), MAT_COMPRESSION_NONE) != 0)
      throw InputError(target_.string() + ": cannot write variable '" + std::string(v->name ? v->name : "?") +
                       "' (" + matio_message + ")");
  }
  void matrix(const char* name, const Matrix& m) {
    require_finite_named(m, name);
    put(make_matrix(name, m));
  }
  void text(const char* name, const std::string& s) {
    Var t(make_text(s));
    t->name = strdup(name);
    put(t.release());
  }
  void scalar(const char* name, double v) { put(make_column(name, {v})); }

  void signals(const std::string& p, const SignalList& list) {
    std::vector<std::string> names, units, descriptions, frames, kinds;
    std::vector<double> blades, orders;
    for (const auto& s : list) {
      names.push_back(s.name);
      units.push_back(s.unit);
      descriptions.push_back(s.description);
      frames.emplace_back(to_string(s.frame));
      kinds.emplace_back(to_string(s.kind));
      blades.push_back(s.blade);
      orders.push_back(s.derivative_order);
    }
    put(make_cellstr((p + "_names").c_str(), names));
    put(make_cellstr((p + "_units").c_str(), units));
    put(make_cellstr((p + "_descriptions").c_str(), descriptions));
    put(make_cellstr((p + "_frame").c_str(), frames));
    put(make_column((p + "_blade").c_str(), blades));
    put(make_column((p + "_derivative_order").c_str(), orders));
    put(make_cellstr((p + "_kind").c_str(), kinds));
  }

  void operating_point(const OperatingPoint& op) {
    OpVars v = make_op(op, "operating_point", true, target_);
    put(v.values);
    put(v.units);
    put(v.info);
  }

  void close() {
    if (Mat_Close(mat_) != 0) {
      mat_ = nullptr;
      throw InputError(target_.string() + ": cannot finish writing (" + matio_message + ")");
    }
    mat_ = nullptr;
  }

 private:
  void require_finite_named(const Matrix& m, const char* name) const {
    try {
      require_finite(m, name);
    } catch (const InputError& e) {
      throw InputError(target_.string() + ": " + e.what());
    }
  }
  mat_t* mat_ = nullptr;
  fs::path target_;
};

void write_state_space_matrices(MatWriter& w, const StateSpace& s) {
  w.matrix("A", s.A());
  w.matrix("B", s.B());
  w.matrix("G", s.G());
  w.matrix("C", s.C());
  w.matrix("D", s.D());
  w.matrix("H", s.H());
}

void write_state_space_signals(MatWriter& w, const StateSpace& s) {
  w.signals("state", s.states());
  w.signals("input", s.inputs());
  w.signals("disturbance", s.disturbances());
  w.signals("output", s.outputs());
}

/// Stacks one matrix of every sample into a rows x cols x N array (A(:,:,k) in MATLAB).
void write_stacked(MatWriter& w, const char* name, const PeriodicStateSpace& p,
                   const Matrix& (StateSpace::*get)() const) {
  const Matrix& ref = (p.sample(0).*get)();
  const size_t r = static_cast<size_t>(ref.rows()), c = static_cast<size_t>(ref.cols());
  const size_t n = static_cast<size_t>(p.num_samples());
  std::vector<double> data(r * c * n);
  for (size_t k = 0; k < n; ++k) {
    const Matrix& m = (p.sample(static_cast<int>(k)).*get)();
    require_finite(m, std::string(name) + " of sample " + std::to_string(k + 1));
    if (m.size()) std::memcpy(data.data() + k * r * c, m.data(), sizeof(double) * r * c);
  }
  size_t dims[3] = {r, c, n};
  w.put(Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 3, dims, data.empty() ? nullptr : data.data(), 0));
}

}  // namespace

void write_mat_model(const AnyModel& model, const fs::path& path) {
  write_atomically(path, [&](const fs::path& tmp) {
    MatWriter w(tmp, path);
    if (const auto* ss = std::get_if<StateSpace>(&model)) {
      w.text("asekit_kind", "state_space");
      write_state_space_matrices(w, *ss);
      write_state_space_signals(w, *ss);
      w.operating_point(ss->operating_point());
    } else if (const auto* so = std::get_if<SecondOrderModel>(&model)) {
      SecondOrderModel m = *so;
      m.normalize();
      w.text("asekit_kind", "second_order");
      w.matrix("M", m.M);
      w.matrix("Cd", m.Cd);
      w.matrix("K", m.K);
      w.matrix("F", m.F);
      w.matrix("Fw", m.Fw);
      w.matrix("Cq", m.Cq);
      w.matrix("Cv", m.Cv);
      w.matrix("Ca", m.Ca);
      w.matrix("Du", m.Du);
      w.matrix("Dw", m.Dw);
      w.signals("dof", m.dofs);
      std::vector<double> fo;
      for (bool b : m.first_order) fo.push_back(b ? 1.0 : 0.0);
      w.put(make_column("dof_first_order", fo));
      w.signals("input", m.inputs);
      w.signals("disturbance", m.disturbances);
      w.signals("output", m.outputs);
      w.operating_point(m.op);
    } else {
      const auto& p = std::get<PeriodicStateSpace>(model);
      w.text("asekit_kind", "periodic");
      write_stacked(w, "A", p, &StateSpace::A);
      write_stacked(w, "B", p, &StateSpace::B);
      write_stacked(w, "G", p, &StateSpace::G);
      write_stacked(w, "C", p, &StateSpace::C);
      write_stacked(w, "D", p, &StateSpace::D);
      write_stacked(w, "H", p, &StateSpace::H);
      w.put(make_column("azimuths", p.azimuths()));
      w.scalar("rotor_speed", p.rotor_speed());
      write_state_space_signals(w, p.reference());
      w.operating_point(p.reference().operating_point());
      // Each sample's own operating point (time and azimuth differ between OpenFAST files).
      const size_t n = static_cast<size_t>(p.num_samples());
      size_t dims[2] = {n, 1};
      matvar_t* cells[3] = {
          Mat_VarCreate("sample_operating_point", MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0),
          Mat_VarCreate("sample_operating_point_units", MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0),
          Mat_VarCreate("sample_operating_point_info", MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0)};
      try {
        for (size_t k = 0; k < n; ++k) {
          OpVars v = make_op(p.sample(static_cast<int>(k)).operating_point(), "", false, path);
          Mat_VarSetCell(cells[0], static_cast<int>(k), v.values);
          Mat_VarSetCell(cells[1], static_cast<int>(k), v.units);
          Mat_VarSetCell(cells[2], static_cast<int>(k), v.info);
        }
      } catch (...) {
        for (auto* c : cells) Mat_VarFree(c);
        throw;
      }
      for (auto* c : cells) w.put(c);
    }
    w.scalar("asekit_version", 1.0);
    w.close();
  });
}

// ------------------------------------------------------------------------------------------
// Reading
// ------------------------------------------------------------------------------------------
namespace {

class MatReader {
 public:
  explicit MatReader(const fs::path& path) : path_(path) {
    silence_matio();
    mat_ = Mat_Open(path.string().c_str(), MAT_ACC_RDONLY);
    if (!mat_) throw InputError(path.string() + ": not a MATLAB .mat file matio can read (" + matio_message + ")");
    // List the variables first: Mat_VarRead of a missing name would log an error.
    while (matvar_t* info = Mat_VarReadNextInfo(mat_)) {
      if (info->name) names_.insert(info->name);
      Mat_VarFree(info);
    }
  }
  ~MatReader() { Mat_Close(mat_); }
  MatReader(const MatReader&) = delete;
  MatReader& operator=(const MatReader&) = delete;

  bool has(const std::string& name) const { return names_.count(name) > 0; }

  [[noreturn]] void fail(const std::string& name, const std::string& what) const {
    throw InputError(path_.string() + ": variable '" + name + "': " + what);
  }

  Var read(const std::string& name) const {
    Var v(Mat_VarRead(mat_, name.c_str()));
    if (!v) fail(name, "cannot be read (" + matio_message + ")");
    return v;
  }

  /// Real numeric array as doubles with its dimensions (rank 2 or 3).
  std::vector<double> numbers(const std::string& name, const matvar_t* v, std::vector<size_t>& dims) const {
    if (!v) fail(name, "is missing");
    if (v->isComplex) fail(name, "is complex, expected a real matrix");
    if (v->class_type == MAT_C_SPARSE) fail(name, "is sparse, expected a full matrix (use full() before saving)");
    if (v->rank > 3) fail(name, "has " + std::to_string(v->rank) + " dimensions, expected 2 or 3");
    dims.assign(v->dims, v->dims + v->rank);
    size_t n = 1;
    for (size_t d : dims) n *= d;
    std::vector<double> out(n);
    auto copy = [&](auto* p) {
      for (size_t i = 0; i < n; ++i) out[i] = static_cast<double>(p[i]);
    };
    if (n == 0) return out;
    switch (v->class_type) {
      case MAT_C_DOUBLE: copy(static_cast<const double*>(v->data)); break;
      case MAT_C_SINGLE: copy(static_cast<const float*>(v->data)); break;
      case MAT_C_INT8: copy(static_cast<const int8_t*>(v->data)); break;
      case MAT_C_UINT8: copy(static_cast<const uint8_t*>(v->data)); break;
      case MAT_C_INT16: copy(static_cast<const int16_t*>(v->data)); break;
      case MAT_C_UINT16: copy(static_cast<const uint16_t*>(v->data)); break;
      case MAT_C_INT32: copy(static_cast<const int32_t*>(v->data)); break;
      case MAT_C_UINT32: copy(static_cast<const uint32_t*>(v->data)); break;
      default: fail(name, "is not a numeric array (class " + std::to_string(v->class_type) + ")");
    }
    for (size_t i = 0; i < n; ++i)
      if (!std::isfinite(out[i]))
        fail(name, "entry " + std::to_string(i + 1) + " (column-major) is " +
                       (std::isnan(out[i]) ? "NaN" : "Inf") + ", expected a finite number");
    return out;
  }

  Matrix matrix(const std::string& name) const {
    if (!has(name)) return Matrix();
    Var v = read(name);
    std::vector<size_t> dims;
    std::vector<double> d = numbers(name, v.get(), dims);
    if (dims.size() != 2) fail(name, "has 3 dimensions, expected a matrix");
    Matrix m(static_cast<Eigen::Index>(dims[0]), static_cast<Eigen::Index>(dims[1]));
    if (!d.empty()) std::memcpy(m.data(), d.data(), sizeof(double) * d.size());
    return m;
  }

  /// rows x cols x N array as N matrices; a 2-D array is one sample.
  std::vector<Matrix> stacked(const std::string& name, size_t n) const {
    if (!has(name)) return std::vector<Matrix>(n);
    Var v = read(name);
    std::vector<size_t> dims;
    std::vector<double> d = numbers(name, v.get(), dims);
    const size_t pages = dims.size() == 3 ? dims[2] : 1;
    if (pages != n)
      fail(name, "has " + std::to_string(pages) + " pages (3rd dimension), expected " + std::to_string(n) +
                     " as there are azimuths");
    std::vector<Matrix> out;
    const size_t page = dims[0] * dims[1];
    for (size_t k = 0; k < n; ++k) {
      Matrix m(static_cast<Eigen::Index>(dims[0]), static_cast<Eigen::Index>(dims[1]));
      if (page) std::memcpy(m.data(), d.data() + k * page, sizeof(double) * page);
      out.push_back(std::move(m));
    }
    return out;
  }

  std::vector<double> column(const std::string& name) const {
    Var v = read(name);
    std::vector<size_t> dims;
    std::vector<double> d = numbers(name, v.get(), dims);
    if (dims.size() != 2 || (dims[0] > 1 && dims[1] > 1)) fail(name, "expected a vector");
    return d;
  }

  std::string text_of(const std::string& name, const matvar_t* v) const {
    if (!v) fail(name, "is missing");
    if (v->class_type != MAT_C_CHAR) fail(name, "is not text (a char array)");
    size_t n = 1;
    for (int i = 0; i < v->rank; ++i) n *= v->dims[i];
    if (v->rank == 2 && v->dims[0] > 1) fail(name, "is a char matrix, expected one line of text");
    std::string out;
    if (n == 0 || !v->data) return out;
    if (v->data_size == 2) {
      const auto* u = static_cast<const char16_t*>(v->data);
      for (size_t i = 0; i < n; ++i) {
        char32_t cp = u[i];
        if (cp >= 0xD800 && cp < 0xDC00 && i + 1 < n) cp = 0x10000 + ((cp - 0xD800) << 10) + (u[++i] - 0xDC00);
        append_utf8(out, cp);
      }
    } else if (v->data_size == 1) {
      out.assign(static_cast<const char*>(v->data), n);
    } else {
      fail(name, "has characters of " + std::to_string(v->data_size) + " bytes, expected 1 or 2");
    }
    return out;
  }

  std::string text(const std::string& name) const {
    Var v = read(name);
    return text_of(name, v.get());
  }

  std::vector<std::string> cellstr(const std::string& name) const {
    Var v = read(name);
    if (v->class_type == MAT_C_CHAR) return {text_of(name, v.get())};  // a single name saved as text
    if (v->class_type != MAT_C_CELL) fail(name, "is not a cell array of text");
    size_t n = 1;
    for (int i = 0; i < v->rank; ++i) n *= v->dims[i];
    std::vector<std::string> out;
    for (size_t i = 0; i < n; ++i) {
      matvar_t* c = Mat_VarGetCell(v.get(), static_cast<int>(i));
      if (!c) fail(name, "cell " + std::to_string(i + 1) + " is missing");
      out.push_back(text_of(name + "{" + std::to_string(i + 1) + "}", c));
    }
    return out;
  }

  SignalList signals(const std::string& p, Eigen::Index n) const {
    SignalList list = default_signals(p == "state" ? "x" : p == "input" ? "u" : p == "disturbance" ? "w" : p == "dof" ? "q" : "y",
                                      static_cast<int>(n));
    auto check = [&](const std::string& name, size_t size) {
      if (static_cast<Eigen::Index>(size) != n)
        fail(name, "has " + std::to_string(size) + " entries, expected " + std::to_string(n) + " (one per " + p + ")");
    };
    auto texts = [&](const std::string& suffix, auto&& set) {
      const std::string name = p + suffix;
      if (!has(name)) return;
      auto items = cellstr(name);
      check(name, items.size());
      for (size_t i = 0; i < items.size(); ++i) set(list[i], items[i], name);
    };
    auto ints = [&](const std::string& suffix, auto&& set) {
      const std::string name = p + suffix;
      if (!has(name)) return;
      auto items = column(name);
      check(name, items.size());
      for (size_t i = 0; i < items.size(); ++i) {
        const double v = items[i];
        if (v != std::floor(v) || v < 0 || v > 1e6) fail(name, "entry " + std::to_string(i + 1) + " is not a count");
        set(list[i], static_cast<int>(v), name);
      }
    };
    texts("_names", [](Signal& s, const std::string& t, const std::string&) { s.name = t; });
    texts("_units", [](Signal& s, const std::string& t, const std::string&) { s.unit = t; });
    texts("_descriptions", [](Signal& s, const std::string& t, const std::string&) { s.description = t; });
    texts("_frame", [&](Signal& s, const std::string& t, const std::string& name) {
      try {
        s.frame = frame_from_string(t);
      } catch (const InputError& e) {
        fail(name, e.what());
      }
    });
    texts("_kind", [&](Signal& s, const std::string& t, const std::string& name) {
      try {
        s.kind = state_kind_from_string(t);
      } catch (const InputError& e) {
        fail(name, e.what());
      }
    });
    ints("_blade", [](Signal& s, int v, const std::string&) { s.blade = v; });
    ints("_derivative_order", [](Signal& s, int v, const std::string&) { s.derivative_order = v; });
    return list;
  }

  /// Operating point from the struct `values` (and `units`, `info` when given).
  OperatingPoint op_from(const std::string& name, matvar_t* values, matvar_t* units, matvar_t* info) const {
    OperatingPoint op;
    auto fields = [&](matvar_t* st, const std::string& what) {
      std::vector<std::string> out;
      if (!st) return out;
      if (st->class_type != MAT_C_STRUCT) fail(what, "is not a struct");
      const unsigned nf = Mat_VarGetNumberOfFields(st);
      char* const* fn = Mat_VarGetStructFieldnames(st);
      for (unsigned i = 0; i < nf; ++i) out.emplace_back(fn[i]);
      return out;
    };
    for (const auto& f : fields(values, name)) {
      matvar_t* v = Mat_VarGetStructFieldByName(values, f.c_str(), 0);
      std::vector<size_t> dims;
      const auto d = numbers(name + "." + f, v, dims);
      if (d.size() != 1) fail(name + "." + f, "expected one number");
      std::string unit;
      if (units)
        if (matvar_t* u = Mat_VarGetStructFieldByName(units, f.c_str(), 0)) unit = text_of(name + "_units." + f, u);
      op.set(f, d[0], unit);
    }
    for (const auto& f : fields(info, name + "_info"))
      op.set_info(f, text_of(name + "_info." + f, Mat_VarGetStructFieldByName(info, f.c_str(), 0)));
    return op;
  }

  OperatingPoint operating_point() const {
    if (!has("operating_point")) return {};
    Var v = read("operating_point");
    Var u = has("operating_point_units") ? read("operating_point_units") : Var();
    Var i = has("operating_point_info") ? read("operating_point_info") : Var();
    return op_from("operating_point", v.get(), u.get(), i.get());
  }

  std::vector<OperatingPoint> sample_operating_points(size_t n, const OperatingPoint& common) const {
    std::vector<OperatingPoint> out(n, common);
    if (!has("sample_operating_point")) return out;
    Var v = read("sample_operating_point");
    Var u = has("sample_operating_point_units") ? read("sample_operating_point_units") : Var();
    Var i = has("sample_operating_point_info") ? read("sample_operating_point_info") : Var();
    auto cell = [&](const Var& c, size_t k) -> matvar_t* {
      if (!c) return nullptr;
      size_t count = 1;
      for (int d = 0; d < c->rank; ++d) count *= c->dims[d];
      if (c->class_type != MAT_C_CELL || count != n)
        fail(c->name ? c->name : "sample_operating_point", "expected a cell array with one struct per azimuth");
      return Mat_VarGetCell(c.get(), static_cast<int>(k));
    };
    for (size_t k = 0; k < n; ++k)
      out[k] = op_from("sample_operating_point{" + std::to_string(k + 1) + "}", cell(v, k), cell(u, k), cell(i, k));
    return out;
  }

  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  mat_t* mat_ = nullptr;
  std::set<std::string> names_;
};

template <typename F>
auto located(const fs::path& path, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error& e) {
    if (std::string_view(e.what()).starts_with(path.string())) throw;
    throw InputError(path.string() + ": " + e.what());
  }
}

}  // namespace

AnyModel read_mat_model(const fs::path& path) {
  MatReader r(path);
  const std::string kind = r.has("asekit_kind") ? r.text("asekit_kind") : "state_space";
  if (kind == "second_order") {
    SecondOrderModel m;
    m.M = r.matrix("M");
    m.Cd = r.matrix("Cd");
    m.K = r.matrix("K");
    m.F = r.matrix("F");
    m.Fw = r.matrix("Fw");
    m.Cq = r.matrix("Cq");
    m.Cv = r.matrix("Cv");
    m.Ca = r.matrix("Ca");
    m.Du = r.matrix("Du");
    m.Dw = r.matrix("Dw");
    const Eigen::Index ny = std::max({m.Cq.rows(), m.Du.rows(), m.Dw.rows()});
    m.dofs = r.signals("dof", m.M.rows());
    m.inputs = r.signals("input", m.F.cols());
    m.disturbances = r.signals("disturbance", m.Fw.cols());
    m.outputs = r.signals("output", ny);
    if (r.has("dof_first_order")) {
      const auto fo = r.column("dof_first_order");
      if (static_cast<Eigen::Index>(fo.size()) != m.M.rows())
        r.fail("dof_first_order", "has " + std::to_string(fo.size()) + " entries, expected one per DOF");
      for (double v : fo) m.first_order.push_back(v != 0.0);
    }
    m.op = r.operating_point();
    located(path, [&] {
      m.normalize();
      return 0;
    });
    return m;
  }
  if (kind == "periodic") {
    const std::vector<double> az = r.column("azimuths");
    const std::vector<double> omega = r.column("rotor_speed");
    if (omega.size() != 1) r.fail("rotor_speed", "expected one number (rad/s)");
    const size_t n = az.size();
    auto A = r.stacked("A", n), B = r.stacked("B", n), G = r.stacked("G", n), C = r.stacked("C", n),
         D = r.stacked("D", n), H = r.stacked("H", n);
    const OperatingPoint common = r.operating_point();
    const auto ops = r.sample_operating_points(n, common);
    const Eigen::Index nx = A.empty() ? 0 : A[0].rows();
    const SignalList x = r.signals("state", nx), u = r.signals("input", n ? B[0].cols() : 0),
                     w = r.signals("disturbance", n ? G[0].cols() : 0), y = r.signals("output", n ? C[0].rows() : 0);
    return located(path, [&] {
      std::vector<StateSpace> samples;
      for (size_t k = 0; k < n; ++k) samples.emplace_back(A[k], B[k], G[k], C[k], D[k], H[k], x, u, w, y, ops[k]);
      return PeriodicStateSpace(std::move(samples), az, omega[0]);
    });
  }
  if (kind != "state_space")
    r.fail("asekit_kind", "is '" + kind + "', expected state_space, second_order or periodic");
  if (!r.has("A")) throw InputError(path.string() + ": no variable 'A' (a state-space .mat needs at least A)");
  Matrix A = r.matrix("A"), B = r.matrix("B"), G = r.matrix("G"), C = r.matrix("C"), D = r.matrix("D"),
         H = r.matrix("H");
  // Plain files: an absent B or C means none; D defaults to zero of the right size.
  const Eigen::Index nx = A.rows();
  if (!r.has("B")) B.resize(nx, 0);
  if (!r.has("G")) G.resize(nx, 0);
  if (!r.has("C")) C.resize(0, nx);
  const SignalList x = r.signals("state", nx), u = r.signals("input", B.cols()),
                   w = r.signals("disturbance", G.cols()), y = r.signals("output", C.rows());
  const OperatingPoint op = r.operating_point();
  return located(path, [&] { return StateSpace(A, B, G, C, D, H, x, u, w, y, op); });
}

}  // namespace ase
