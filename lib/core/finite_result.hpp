#pragma once
/// @file
/// The non-finite guard of a computation's result (docs/reliability.md): the counterpart for
/// computed values of require_finite() (core/state_space.hpp, for input), implemented beside it
/// with the same entry naming. A step whose result holds NaN or Inf throws NumericalError
/// "STEP: NAME(i,j) is NaN|Inf (the computation overflowed or divided by zero; ...)", so that
/// no NaN reaches an output file. Cost O(size); no allocation unless it throws.

#include <complex>
#include <string_view>

#include "asekit/core/state_space.hpp"

namespace ase {

/// `step` names the computation and, where known, the file (e.g. "Floquet analysis of
/// rotor.yaml: transition matrix of step 3"); `name` the matrix.
/// @throws NumericalError when `m` holds NaN or Inf.
void require_finite_result(const Matrix& m, std::string_view step, std::string_view name);
void require_finite_result(const ComplexMatrix& m, std::string_view step, std::string_view name);
/// Scalar forms: "STEP: NAME is NaN|Inf (...)".
void require_finite_result(double v, std::string_view step, std::string_view name);
void require_finite_result(std::complex<double> v, std::string_view step, std::string_view name);

}  // namespace ase
