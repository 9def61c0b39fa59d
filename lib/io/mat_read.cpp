#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>
#include <string>

#include "asekit/core/error.hpp"
#include "asekit/io/mat_file.hpp"
#include "asekit/io/detail/mat_support.hpp"
#include "asekit/io/detail/utf8.hpp"
#include "asekit/core/limits.hpp"

namespace ase {

namespace fs = std::filesystem;
using detail::append_utf8;
using namespace detail;

// ------------------------------------------------------------------------------------------
// Reading
// ------------------------------------------------------------------------------------------
namespace {

class MatReader {
 public:
  explicit MatReader(const fs::path& path) : path_(path) {
    silence_matio();
    check_mat_structure(path.string());
    mat_ = Mat_Open(path.string().c_str(), MAT_ACC_RDONLY);
    if (!mat_)
      throw InputError(path.string() + ": not a MATLAB .mat file matio can read (" +
                       matio_message() + ")");
    // List the variables first: Mat_VarRead of a missing name would log an error.
    while (matvar_t* info = Mat_VarReadNextInfo(mat_)) {
      Var owned(info);
      check_declared_size(info);
      if (info->name) names_.insert(info->name);
    }
  }
  ~MatReader() { Mat_Close(mat_); }
  MatReader(const MatReader&) = delete;
  MatReader& operator=(const MatReader&) = delete;

  /// Dimensions from a variable's header (compressed ones too) against core/limits.hpp, before
  /// Mat_VarRead allocates them.
  void check_declared_size(const matvar_t* info) const {
    const std::string name = info->name ? info->name : "?";
    if (info->rank < 0 || info->rank > 32 || (info->rank > 0 && !info->dims))
      fail(name, "has " + std::to_string(info->rank) + " dimensions");
    std::int64_t numel = 1;
    for (int k = 0; k < info->rank; ++k) {
      const size_t d = info->dims[k];
      if (d > static_cast<size_t>(INT64_MAX)) fail(name, "dimension out of range");
      const auto di = static_cast<std::int64_t>(d);
      check_size(SizeLimit::matrix_dimension, di,
                 path_.string() + ": variable '" + name + "': dimension " + std::to_string(k + 1));
      numel = di == 0 ? 0 : (numel > INT64_MAX / di ? INT64_MAX : numel * di);
    }
    if (info->class_type != MAT_C_CELL && info->class_type != MAT_C_STRUCT)
      check_memory(saturating_bytes(numel, 8 * (info->isComplex ? 2 : 1)),
                   path_.string() + ": variable '" + name + "'");
  }

  bool has(const std::string& name) const { return names_.count(name) > 0; }

  [[noreturn]] void fail(const std::string& name, const std::string& what) const {
    throw InputError(path_.string() + ": variable '" + name + "': " + what);
  }

  Var read(const std::string& name) const {
    Var v(Mat_VarRead(mat_, name.c_str()));
    if (!v) fail(name, "cannot be read (" + matio_message() + ")");
    return v;
  }

  /// Real numeric array as doubles with its dimensions (rank 2 or 3).
  std::vector<double> numbers(const std::string& name, const matvar_t* v,
                              std::vector<size_t>& dims) const {
    if (!v) fail(name, "is missing");
    if (v->isComplex) fail(name, "is complex, expected a real matrix");
    if (v->class_type == MAT_C_SPARSE)
      fail(name, "is sparse, expected a full matrix (use full() before saving)");
    if (v->rank > 3) fail(name, "has " + std::to_string(v->rank) + " dimensions, expected 2 or 3");
    dims.assign(v->dims, v->dims + v->rank);
    size_t n = 1;
    for (size_t d : dims) n *= d;
    std::vector<double> out(n);
    auto copy = [&](auto* p) {
      for (size_t i = 0; i < n; ++i) out[i] = static_cast<double>(p[i]);
    };
    if (n == 0) return out;
    if (!v->data || v->data_size <= 0 || v->nbytes / static_cast<size_t>(v->data_size) < n)
      fail(name, "holds " + std::to_string(v->data ? v->nbytes : 0) + " bytes of data for " +
                     std::to_string(n) + " entries (file damaged or truncated)");
    switch (v->class_type) {
      case MAT_C_DOUBLE:
        copy(static_cast<const double*>(v->data));
        break;
      case MAT_C_SINGLE:
        copy(static_cast<const float*>(v->data));
        break;
      case MAT_C_INT8:
        copy(static_cast<const int8_t*>(v->data));
        break;
      case MAT_C_UINT8:
        copy(static_cast<const uint8_t*>(v->data));
        break;
      case MAT_C_INT16:
        copy(static_cast<const int16_t*>(v->data));
        break;
      case MAT_C_UINT16:
        copy(static_cast<const uint16_t*>(v->data));
        break;
      case MAT_C_INT32:
        copy(static_cast<const int32_t*>(v->data));
        break;
      case MAT_C_UINT32:
        copy(static_cast<const uint32_t*>(v->data));
        break;
      default:
        fail(name, "is not a numeric array (class " + std::to_string(v->class_type) + ")");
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
      fail(name, "has " + std::to_string(pages) + " pages (3rd dimension), expected " +
                     std::to_string(n) + " as there are azimuths");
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
    if (n == 0) return out;
    if (!v->data || (v->data_size != 1 && v->data_size != 2) ||
        v->nbytes / static_cast<size_t>(v->data_size) < n)
      fail(name, "holds " + std::to_string(v->data ? v->nbytes : 0) + " bytes of text for " +
                     std::to_string(n) + " characters (file damaged or truncated)");
    if (v->data_size == 2) {
      const auto* u = static_cast<const char16_t*>(v->data);
      for (size_t i = 0; i < n; ++i) {
        char32_t cp = u[i];
        if (cp >= 0xD800 && cp < 0xDC00 && i + 1 < n)
          cp = 0x10000 + ((cp - 0xD800) << 10) + (u[++i] - 0xDC00);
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
    if (v->class_type == MAT_C_CHAR)
      return {text_of(name, v.get())};  // a single name saved as text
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
    SignalList list = default_signals(p == "state"         ? "x"
                                      : p == "input"       ? "u"
                                      : p == "disturbance" ? "w"
                                      : p == "dof"         ? "q"
                                                           : "y",
                                      n);
    auto check = [&](const std::string& name, size_t size) {
      if (static_cast<Eigen::Index>(size) != n)
        fail(name, "has " + std::to_string(size) + " entries, expected " + std::to_string(n) +
                       " (one per " + p + ")");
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
        if (v != std::floor(v) || v < 0 || v > 1e6)
          fail(name, "entry " + std::to_string(i + 1) + " is not a count");
        set(list[i], static_cast<int>(v), name);
      }
    };
    texts("_names", [](Signal& s, const std::string& t, const std::string&) { s.name = t; });
    texts("_units", [](Signal& s, const std::string& t, const std::string&) { s.unit = t; });
    texts("_descriptions",
          [](Signal& s, const std::string& t, const std::string&) { s.description = t; });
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
  OperatingPoint op_from(const std::string& name, matvar_t* values, matvar_t* units,
                         matvar_t* info) const {
    OperatingPoint op;
    auto fields = [&](matvar_t* st, const std::string& what) {
      std::vector<std::string> out;
      if (!st) return out;
      if (st->class_type != MAT_C_STRUCT) fail(what, "is not a struct");
      const unsigned nf = Mat_VarGetNumberOfFields(st);
      char* const* fn = Mat_VarGetStructFieldnames(st);
      if (nf > 0 && !fn) fail(what, "has fields without names");
      for (unsigned i = 0; i < nf; ++i) {
        if (!fn[i]) fail(what, "field " + std::to_string(i + 1) + " has no name");
        out.emplace_back(fn[i]);
      }
      return out;
    };
    for (const auto& f : fields(values, name)) {
      matvar_t* v = Mat_VarGetStructFieldByName(values, f.c_str(), 0);
      std::vector<size_t> dims;
      const auto d = numbers(name + "." + f, v, dims);
      if (d.size() != 1) fail(name + "." + f, "expected one number");
      std::string unit;
      if (units)
        if (matvar_t* u = Mat_VarGetStructFieldByName(units, f.c_str(), 0))
          unit = text_of(name + "_units." + f, u);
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

  std::vector<OperatingPoint> sample_operating_points(size_t n,
                                                      const OperatingPoint& common) const {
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
        fail(c->name ? c->name : "sample_operating_point",
             "expected a cell array with one struct per azimuth");
      return Mat_VarGetCell(c.get(), static_cast<int>(k));
    };
    for (size_t k = 0; k < n; ++k)
      out[k] = op_from("sample_operating_point{" + std::to_string(k + 1) + "}", cell(v, k),
                       cell(u, k), cell(i, k));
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
  // asekit writes asekit_kind first and asekit_version last: a file cut at a variable boundary
  // passes the byte checks but would lose its names and operating point without a word.
  if (r.has("asekit_kind") && !r.has("asekit_version"))
    throw InputError(path.string() +
                     ": found 'asekit_kind' but not 'asekit_version', the variable asekit writes "
                     "last, expected a complete file (truncated? names and operating point may be "
                     "missing)");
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
        r.fail("dof_first_order",
               "has " + std::to_string(fo.size()) + " entries, expected one per DOF");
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
                     w = r.signals("disturbance", n ? G[0].cols() : 0),
                     y = r.signals("output", n ? C[0].rows() : 0);
    return located(path, [&] {
      std::vector<StateSpace> samples;
      for (size_t k = 0; k < n; ++k)
        samples.emplace_back(A[k], B[k], G[k], C[k], D[k], H[k], x, u, w, y, ops[k]);
      return PeriodicStateSpace(std::move(samples), az, omega[0]);
    });
  }
  if (kind != "state_space")
    r.fail("asekit_kind", "is '" + kind + "', expected state_space, second_order or periodic");
  if (!r.has("A"))
    throw InputError(path.string() + ": no variable 'A' (a state-space .mat needs at least A)");
  Matrix A = r.matrix("A"), B = r.matrix("B"), G = r.matrix("G"), C = r.matrix("C"),
         D = r.matrix("D"), H = r.matrix("H");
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
