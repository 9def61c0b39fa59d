// asekit._asekit: the compiled part of the Python package (python/asekit/__init__.py wraps it).
// Errors: ase::InputError, SignalError and DimensionError -> asekit.InputError (a ValueError),
// ase::NumericalError -> asekit.NumericalError (an ArithmeticError), any other ase::Error ->
// asekit.Error; the library's message is kept.

#include <cmath>

#include "asekit/core/cancellation.hpp"
#include "asekit/core/error.hpp"
#include "bindings.hpp"
#include "interrupt.hpp"

namespace asepy {

namespace {

PyObject* new_exception(const char* name, PyObject* bases, const char* doc) {
  PyObject* type = PyErr_NewExceptionWithDoc(name, doc, bases, nullptr);
  if (type == nullptr) throw py::error_already_set();
  return type;
}

}  // namespace

ase::Matrix to_matrix(const py::handle& obj, const std::string& what) {
  if (obj.is_none()) throw ase::InputError(what + ": a 2-D array is required, got None");
  if (PyComplex_Check(obj.ptr()) || (py::isinstance<py::array>(obj) &&
                                     py::reinterpret_borrow<py::array>(obj).dtype().kind() == 'c'))
    throw ase::InputError(what + ": complex entries (expected a real array)");
  auto arr = py::array_t<double, py::array::forcecast>::ensure(obj);
  if (!arr)
    throw ase::InputError(what + ": expected a numeric 2-D array, got " +
                          std::string(py::str(py::type::of(obj).attr("__name__"))));
  if (arr.ndim() != 2) {
    std::string shape = "(";
    for (py::ssize_t k = 0; k < arr.ndim(); ++k)
      shape += (k ? ", " : "") + std::to_string(arr.shape(k));
    shape += arr.ndim() == 1 ? ",)" : ")";
    throw ase::InputError(what + ": expected a 2-D array, got shape " + shape);
  }
  ase::Matrix out(arr.shape(0), arr.shape(1));
  auto r = arr.unchecked<2>();
  for (py::ssize_t i = 0; i < arr.shape(0); ++i)
    for (py::ssize_t j = 0; j < arr.shape(1); ++j) out(i, j) = r(i, j);
  return out;
}

ase::Matrix to_matrix_or_empty(const py::handle& obj, const std::string& what) {
  return obj.is_none() ? ase::Matrix() : to_matrix(obj, what);
}

std::vector<double> to_vector(const py::handle& obj, const std::string& what) {
  auto arr = py::array_t<double, py::array::forcecast>::ensure(obj);
  if (!arr || arr.ndim() > 1)
    throw ase::InputError(what + ": expected a number or a 1-D array of numbers");
  std::vector<double> out(static_cast<std::size_t>(arr.size()));
  const double* p = arr.data();
  for (std::size_t k = 0; k < out.size(); ++k) {
    out[k] = p[k];
    if (!std::isfinite(out[k]))
      throw ase::InputError(what + "[" + std::to_string(k) + "] = " + std::to_string(out[k]) +
                            " is not finite");
  }
  return out;
}

py::array_t<double> to_numpy(const ase::Matrix& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  auto w = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) w(i, j) = m(i, j);
  return a;
}
py::array_t<double> to_numpy(const ase::Vector& v) {
  py::array_t<double> a(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) a.mutable_at(i) = v(i);
  return a;
}
py::array_t<double> to_numpy(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) a.mutable_at(static_cast<py::ssize_t>(i)) = v[i];
  return a;
}
py::array_t<std::complex<double>> to_numpy(const ase::ComplexMatrix& m) {
  py::array_t<std::complex<double>> a({m.rows(), m.cols()});
  auto w = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) w(i, j) = m(i, j);
  return a;
}
py::array_t<std::complex<double>> to_numpy(const ase::ComplexVector& v) {
  py::array_t<std::complex<double>> a(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) a.mutable_at(i) = v(i);
  return a;
}

ase::SignalList to_signals(const py::handle& obj, const std::string& what) {
  ase::SignalList out;
  if (obj.is_none()) return out;
  if (py::isinstance<py::str>(obj))
    throw ase::InputError(what + ": expected a list of names, got the string '" +
                          obj.cast<std::string>() + "'");
  if (!py::isinstance<py::sequence>(obj))
    throw ase::InputError(what + ": expected a list of names, Signal objects or dicts");
  std::size_t k = 0;
  for (const auto& item : obj) {
    const std::string where = what + "[" + std::to_string(k++) + "]";
    if (py::isinstance<py::str>(item)) {
      ase::Signal s;
      s.name = item.cast<std::string>();
      out.push_back(std::move(s));
    } else if (py::isinstance<ase::Signal>(item)) {
      out.push_back(item.cast<ase::Signal>());
    } else if (py::isinstance<py::dict>(item)) {
      ase::Signal s;
      for (const auto& [key, value] : item.cast<py::dict>()) {
        const std::string k2 = py::str(key);
        try {
          if (k2 == "name")
            s.name = value.cast<std::string>();
          else if (k2 == "unit")
            s.unit = value.cast<std::string>();
          else if (k2 == "description")
            s.description = value.cast<std::string>();
          else if (k2 == "frame")
            s.frame = ase::frame_from_string(value.cast<std::string>());
          else if (k2 == "blade")
            s.blade = value.cast<int>();
          else if (k2 == "derivative_order")
            s.derivative_order = value.cast<int>();
          else if (k2 == "kind")
            s.kind = ase::state_kind_from_string(value.cast<std::string>());
          else
            throw ase::InputError("unknown key '" + k2 +
                                  "' (expected name, unit, description, frame, blade, "
                                  "derivative_order, kind)");
        } catch (const py::cast_error&) {
          throw ase::InputError(where + ": '" + k2 + "' has the wrong type (" +
                                std::string(py::str(py::type::of(value).attr("__name__"))) + ")");
        } catch (const ase::InputError& e) {
          throw ase::InputError(where + ": " + e.what());
        }
      }
      if (s.name.empty()) throw ase::InputError(where + ": no 'name'");
      out.push_back(std::move(s));
    } else {
      throw ase::InputError(where + ": expected a name, a Signal or a dict, got " +
                            std::string(py::str(py::type::of(item).attr("__name__"))));
    }
  }
  return out;
}

py::list to_list(const std::vector<std::string>& v) {
  py::list l;
  for (const auto& s : v) l.append(s);
  return l;
}

py::list names_of(const ase::SignalList& list) {
  py::list out;
  for (const auto& s : list) out.append(s.name);
  return out;
}

ase::OperatingPoint to_operating_point(const py::handle& obj) {
  ase::OperatingPoint op;
  if (obj.is_none()) return op;
  if (!py::isinstance<py::dict>(obj))
    throw ase::InputError("operating_point: expected a dict {name: value or (value, unit)}");
  for (const auto& [key, value] : obj.cast<py::dict>()) {
    const std::string name = py::str(key);
    if (py::isinstance<py::str>(value)) {
      op.set_info(name, value.cast<std::string>());
      continue;
    }
    double v = 0;
    std::string unit;
    try {
      if (py::isinstance<py::tuple>(value) || py::isinstance<py::list>(value)) {
        auto t = value.cast<py::sequence>();
        if (t.size() != 2) throw py::cast_error();
        v = t[0].cast<double>();
        unit = t[1].cast<std::string>();
      } else {
        v = value.cast<double>();
      }
    } catch (const py::cast_error&) {
      throw ase::InputError("operating_point['" + name +
                            "']: expected a number, (number, unit) "
                            "or a text, got " +
                            std::string(py::str(py::repr(value))));
    }
    if (!std::isfinite(v))
      throw ase::InputError("operating_point['" + name + "'] = " + std::to_string(v) +
                            " is not finite");
    op.set(name, v, unit);
  }
  return op;
}

std::string selection_text(const py::handle& obj) {
  if (obj.is_none()) return "";
  if (py::isinstance<py::str>(obj)) return obj.cast<std::string>();
  std::string out;
  for (const auto& item : obj) {
    if (!out.empty()) out += ",";
    out += py::str(item).cast<std::string>();
  }
  return out;
}

}  // namespace asepy

PYBIND11_MODULE(_asekit, m) {
  namespace py = pybind11;
  m.doc() = "Compiled core of asekit; use the `asekit` package.";
  static PyObject* error =
      asepy::new_exception("asekit.Error", PyExc_Exception, "Base of every asekit error.");
  py::tuple input_bases = py::make_tuple(py::handle(error), py::handle(PyExc_ValueError));
  static PyObject* input = asepy::new_exception(
      "asekit.InputError", input_bases.ptr(),
      "Bad input: wrong array shape, non-finite entry, unknown signal name, bad file. The "
      "message names the matrix, key or file, the value found and what was expected.");
  py::tuple num_bases = py::make_tuple(py::handle(error), py::handle(PyExc_ArithmeticError));
  static PyObject* numerical = asepy::new_exception(
      "asekit.NumericalError", num_bases.ptr(),
      "A numerical procedure without a meaningful result (singular mass matrix, solver failure).");
  m.attr("Error") = py::handle(error);
  m.attr("InputError") = py::handle(input);
  m.attr("NumericalError") = py::handle(numerical);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ase::Cancelled& e) {  // a hook outside run_interruptible: still Ctrl-C
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch (const ase::NumericalError& e) {
      PyErr_SetString(numerical, e.what());
    } catch (const ase::InputError& e) {
      PyErr_SetString(input, e.what());
    } catch (const ase::DimensionError& e) {
      PyErr_SetString(input, e.what());
    } catch (const ase::Error& e) {
      PyErr_SetString(error, e.what());
    }
  });
  m.def(
      "set_progress",
      [](py::object on) { asepy::progress_mode() = on.is_none() ? -1 : (on.cast<bool>() ? 1 : 0); },
      py::arg("on"));
  asepy::bind_models(m);
  asepy::bind_analysis(m);
  asepy::bind_studies(m);
  asepy::bind_aero(m);
  asepy::bind_rotor(m);
}
