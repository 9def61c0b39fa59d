#include "asekit/core/state_space.hpp"

#include <cmath>
#include <cstring>

#include "asekit/core/error.hpp"
#include "asekit/core/finite_result.hpp"

namespace ase {

namespace {

void check_dims(const Matrix& m, std::string_view name, Eigen::Index rows, Eigen::Index cols) {
  if (m.rows() != rows || m.cols() != cols)
    throw DimensionError("StateSpace: " + std::string(name) + " is " + std::to_string(m.rows()) +
                         " x " + std::to_string(m.cols()) + ", expected " + std::to_string(rows) +
                         " x " + std::to_string(cols));
}

SignalList names_or_default(SignalList s, std::string_view prefix, Eigen::Index n) {
  if (s.empty() && n > 0) return default_signals(prefix, n);
  return s;
}

void check_count(const SignalList& s, Eigen::Index n, std::string_view what) {
  if (static_cast<Eigen::Index>(s.size()) != n)
    throw DimensionError("StateSpace: " + std::to_string(s.size()) + " " + std::string(what) +
                         " names for " + std::to_string(n) + " " + std::string(what) + "s");
}

}  // namespace

void require_finite(const Matrix& m, std::string_view name) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!std::isfinite(m(i, j)))
        throw InputError(std::string(name) + "(" + std::to_string(i + 1) + "," +
                         std::to_string(j + 1) + ") is " + (std::isnan(m(i, j)) ? "NaN" : "Inf") +
                         ", expected a finite number");
}

namespace {
const char* const result_hint =
    " (the computation overflowed or divided by zero; check the model's scaling and for "
    "singular or zero matrices)";

[[noreturn]] void non_finite_result(std::string_view step, std::string what, bool nan) {
  throw NumericalError(std::string(step) + ": " + what + " is " + (nan ? "NaN" : "Inf") +
                       result_hint);
}

bool is_nan(double v) { return std::isnan(v); }
bool is_nan(std::complex<double> v) { return std::isnan(v.real()) || std::isnan(v.imag()); }
bool finite(double v) { return std::isfinite(v); }
bool finite(std::complex<double> v) { return std::isfinite(v.real()) && std::isfinite(v.imag()); }

template <class M>
void check_result(const M& m, std::string_view step, std::string_view name) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!finite(m(i, j)))
        non_finite_result(
            step,
            std::string(name) + "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")",
            is_nan(m(i, j)));
}
}  // namespace

void require_finite_result(const Matrix& m, std::string_view step, std::string_view name) {
  check_result(m, step, name);
}
void require_finite_result(const ComplexMatrix& m, std::string_view step, std::string_view name) {
  check_result(m, step, name);
}
void require_finite_result(double v, std::string_view step, std::string_view name) {
  if (!finite(v)) non_finite_result(step, std::string(name), is_nan(v));
}
void require_finite_result(std::complex<double> v, std::string_view step, std::string_view name) {
  if (!finite(v)) non_finite_result(step, std::string(name), is_nan(v));
}

StateSpace::StateSpace(Matrix A, Matrix B, Matrix G, Matrix C, Matrix D, Matrix H,
                       SignalList states, SignalList inputs, SignalList disturbances,
                       SignalList outputs, OperatingPoint op)
    : A_(std::move(A)), B_(std::move(B)), G_(std::move(G)), C_(std::move(C)), D_(std::move(D)),
      H_(std::move(H)), op_(std::move(op)) {
  const Eigen::Index nx = A_.rows();
  // Empty blocks may be given as 0 x 0; size them from the others.
  if (B_.cols() == 0) B_.resize(nx, 0);
  if (G_.cols() == 0) G_.resize(nx, 0);
  if (C_.rows() == 0) C_.resize(0, nx);
  if (D_.size() == 0) D_ = Matrix::Zero(C_.rows(), B_.cols());
  if (H_.size() == 0) H_ = Matrix::Zero(C_.rows(), G_.cols());
  states_ = names_or_default(std::move(states), "x", nx);
  inputs_ = names_or_default(std::move(inputs), "u", B_.cols());
  disturbances_ = names_or_default(std::move(disturbances), "w", G_.cols());
  outputs_ = names_or_default(std::move(outputs), "y", C_.rows());
  validate();
}

StateSpace StateSpace::without_disturbances(Matrix A, Matrix B, Matrix C, Matrix D,
                                            SignalList states, SignalList inputs,
                                            SignalList outputs, OperatingPoint op) {
  const Eigen::Index nx = A.rows(), ny = C.rows();
  return StateSpace(std::move(A), std::move(B), Matrix(nx, 0), std::move(C), std::move(D),
                    Matrix(ny, 0), std::move(states), std::move(inputs), {}, std::move(outputs),
                    std::move(op));
}

void StateSpace::validate() const {
  const Eigen::Index nx = A_.rows(), nu = B_.cols(), nw = G_.cols(), ny = C_.rows();
  check_dims(A_, "A", nx, nx);
  check_dims(B_, "B", nx, nu);
  check_dims(G_, "G", nx, nw);
  check_dims(C_, "C", ny, nx);
  check_dims(D_, "D", ny, nu);
  check_dims(H_, "H", ny, nw);
  check_count(states_, nx, "state");
  check_count(inputs_, nu, "input");
  check_count(disturbances_, nw, "disturbance");
  check_count(outputs_, ny, "output");
  require_finite(A_, "A");
  require_finite(B_, "B");
  require_finite(G_, "G");
  require_finite(C_, "C");
  require_finite(D_, "D");
  require_finite(H_, "H");
  require_unique_names(states_, "state");
  require_unique_names(inputs_, "input");
  require_unique_names(disturbances_, "disturbance");
  require_unique_names(outputs_, "output");
}

void StateSpace::set_states(SignalList s) {
  check_count(s, A_.rows(), "state");
  require_unique_names(s, "state");
  states_ = std::move(s);
}
void StateSpace::set_inputs(SignalList s) {
  check_count(s, B_.cols(), "input");
  require_unique_names(s, "input");
  inputs_ = std::move(s);
}
void StateSpace::set_disturbances(SignalList s) {
  check_count(s, G_.cols(), "disturbance");
  require_unique_names(s, "disturbance");
  disturbances_ = std::move(s);
}
void StateSpace::set_outputs(SignalList s) {
  check_count(s, C_.rows(), "output");
  require_unique_names(s, "output");
  outputs_ = std::move(s);
}

ComplexMatrix StateSpace::frequency_response(double omega) const {
  const Eigen::Index nx = A_.rows();
  ComplexMatrix sIA = std::complex<double>(0.0, omega) * ComplexMatrix::Identity(nx, nx) -
                      A_.cast<std::complex<double>>();
  Matrix BG(nx, B_.cols() + G_.cols());
  BG << B_, G_;
  Matrix DH(C_.rows(), D_.cols() + H_.cols());
  DH << D_, H_;
  ComplexMatrix X = sIA.partialPivLu().solve(BG.cast<std::complex<double>>());
  return C_.cast<std::complex<double>>() * X + DH.cast<std::complex<double>>();
}

}  // namespace ase

namespace ase {

bool identical(const StateSpace& a, const StateSpace& b) {
  auto same = [](const Matrix& x, const Matrix& y) {
    return x.rows() == y.rows() && x.cols() == y.cols() &&
           (x.size() == 0 || std::memcmp(x.data(), y.data(), sizeof(double) * x.size()) == 0);
  };
  return same(a.A(), b.A()) && same(a.B(), b.B()) && same(a.G(), b.G()) && same(a.C(), b.C()) &&
         same(a.D(), b.D()) && same(a.H(), b.H()) && a.states() == b.states() &&
         a.inputs() == b.inputs() && a.disturbances() == b.disturbances() &&
         a.outputs() == b.outputs() && a.operating_point() == b.operating_point();
}

}  // namespace ase
