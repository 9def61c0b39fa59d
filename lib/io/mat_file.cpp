#include "asekit/io/mat_file.hpp"

#include <cmath>
#include <cstring>
#include <regex>
#include <string>

#include "asekit/core/error.hpp"
#include "asekit/io/atomic_file.hpp"
#include "asekit/io/detail/mat_support.hpp"

namespace ase {

namespace fs = std::filesystem;
using namespace detail;

namespace {

// ------------------------------------------------------------------------------------------
// Writing
// ------------------------------------------------------------------------------------------
matvar_t* make_text(const std::string& s) {
  std::u16string u = utf8_to_utf16(s);
  size_t dims[2] = {u.empty() ? 0u : 1u, u.size()};
  return Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT16, 2, dims, u.empty() ? nullptr : u.data(),
                       0);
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
  for (size_t i = 0; i < items.size(); ++i)
    Mat_VarSetCell(cell, static_cast<int>(i), make_text(items[i]));
  return cell;
}

bool is_identifier(const std::string& s) {
  static const std::regex id("[A-Za-z][A-Za-z0-9_]{0,62}");
  return std::regex_match(s, id);
}

/// A 1 x 1 struct with the given fields (each value already a matvar).
matvar_t* make_struct(const char* name,
                      const std::vector<std::pair<std::string, matvar_t*>>& fields,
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

OpVars make_op(const OperatingPoint& op, const std::string& prefix, bool named,
               const fs::path& path) {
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
  MatWriter(const fs::path& tmp, const fs::path& target) : tmp_(tmp), target_(target) {
    silence_matio();
    mat_ = Mat_CreateVer(tmp.string().c_str(), nullptr, MAT_FT_MAT5);
    if (!mat_)
      throw InputError(target.string() + ": cannot create .mat file (" + matio_message() + ")");
  }
  ~MatWriter() {
    if (mat_) Mat_Close(mat_);
  }
  MatWriter(const MatWriter&) = delete;
  MatWriter& operator=(const MatWriter&) = delete;

  void put(matvar_t* raw) {
    Var v(raw);
    if (!v)
      throw InputError(target_.string() + ": matio could not create a variable (" +
                       matio_message() + ")");
    if (Mat_VarWrite(mat_, v.get(), MAT_COMPRESSION_NONE) != 0)
      throw InputError(target_.string() + ": cannot write variable '" +
                       std::string(v->name ? v->name : "?") + "' (" + matio_message() + ")");
    ++written_;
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
      throw InputError(target_.string() + ": cannot finish writing (" + matio_message() + ")");
    }
    mat_ = nullptr;
    verify_written_mat(tmp_.string(), target_.string(), written_);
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
  fs::path tmp_, target_;
  size_t written_ = 0;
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
  w.put(Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 3, dims,
                      data.empty() ? nullptr : data.data(), 0));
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
          Mat_VarCreate("sample_operating_point_units", MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr,
                        0),
          Mat_VarCreate("sample_operating_point_info", MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr,
                        0)};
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

}  // namespace ase
