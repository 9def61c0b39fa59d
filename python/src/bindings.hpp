#pragma once
// Shared helpers of the asekit Python module: NumPy <-> Eigen copies, signal lists and operating
// points from Python objects. The binding layer only converts; every check and computation is
// the library's (lib/), so its messages reach Python unchanged.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "asekit/core/operating_point.hpp"
#include "asekit/core/result_table.hpp"
#include "asekit/core/signal.hpp"
#include "asekit/core/state_space.hpp"

namespace asepy {

namespace py = pybind11;

/// A 2-D float array as a Matrix; None gives a rows x cols zero-size-or-empty default.
/// Throws ase::InputError naming `what` for a non-numeric or non-2-D input.
ase::Matrix to_matrix(const py::handle& obj, const std::string& what);
/// Same, None allowed: returns an empty (0 x 0) matrix for None.
ase::Matrix to_matrix_or_empty(const py::handle& obj, const std::string& what);
/// A 1-D float array (a scalar counts as one value) as a std::vector.
std::vector<double> to_vector(const py::handle& obj, const std::string& what);

py::array_t<double> to_numpy(const ase::Matrix& m);
py::array_t<double> to_numpy(const ase::Vector& v);
py::array_t<double> to_numpy(const std::vector<double>& v);
py::array_t<std::complex<double>> to_numpy(const ase::ComplexMatrix& m);
py::array_t<std::complex<double>> to_numpy(const ase::ComplexVector& v);

/// Signals from None (default names), or a list of str, Signal or dict entries.
ase::SignalList to_signals(const py::handle& obj, const std::string& what);
py::list names_of(const ase::SignalList& list);
/// A list of texts as a Python list of str.
py::list to_list(const std::vector<std::string>& v);

/// Operating point from None or a dict: number -> parameter, (number, unit) -> parameter with
/// unit, str -> info text.
ase::OperatingPoint to_operating_point(const py::handle& obj);

/// A comma-separated selection (str) or a list of names as one selection text.
std::string selection_text(const py::handle& obj);

/// A result table as a dict of equal-length columns (NumPy float arrays for numeric columns,
/// NaN for a missing number; lists otherwise); a ResultDocument as {"tool", "metadata",
/// "tables", "units"} (python/src/studies.cpp).
py::dict table_to_dict(const ase::ResultTable& t);
py::dict document_to_dict(const ase::ResultDocument& d);

void bind_models(py::module_& m);
void bind_analysis(py::module_& m);
void bind_studies(py::module_& m);
void bind_aero(py::module_& m);
void bind_rotor(py::module_& m);

}  // namespace asepy
