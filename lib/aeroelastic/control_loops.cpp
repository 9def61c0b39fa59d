// Control-loop chains of controller elements (control/controller_element.hpp) and their closure
// on the aeroservoelastic plant (control_loops.hpp).
#include "asekit/aeroelastic/control_loops.hpp"

#include <cmath>

#include "asekit/core/error.hpp"
#include "asekit/core/interconnect.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

namespace {


std::vector<int> first_indices(Eigen::Index n) {
  std::vector<int> v(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<int>(i);
  return v;
}

void require_finite(const Matrix& m, const char* name, const std::string& where) {
  if (!m.allFinite()) throw InputError(where + ": " + name + " has a non-finite entry");
}

/// second after first: x = [x1; x2].
Realization cascade(const Realization& a, const Realization& b) {
  const Eigen::Index n1 = a.A.rows(), n2 = b.A.rows();
  Realization s{Matrix::Zero(n1 + n2, n1 + n2), Matrix::Zero(n1 + n2, a.B.cols()),
                         Matrix::Zero(b.C.rows(), n1 + n2), b.D * a.D};
  s.A.topLeftCorner(n1, n1) = a.A;
  s.A.bottomLeftCorner(n2, n1) = b.B * a.C;
  s.A.bottomRightCorner(n2, n2) = b.A;
  s.B.topRows(n1) = a.B;
  s.B.bottomRows(n2) = b.B * a.D;
  s.C.leftCols(n1) = b.D * a.C;
  s.C.rightCols(n2) = b.C;
  return s;
}

Signal named(std::string name, std::string description) {
  Signal s;
  s.name = std::move(name);
  s.description = std::move(description);
  return s;
}

SignalList numbered(const std::string& base, Eigen::Index n, const std::string& description) {
  SignalList v;
  for (Eigen::Index i = 0; i < n; ++i)
    v.push_back(named(n == 1 ? base : base + std::to_string(i + 1), description));
  return v;
}

StateSpace to_model(const Realization& r, const std::string& prefix, SignalList inputs,
                    SignalList outputs) {
  SignalList states;
  for (Eigen::Index i = 0; i < r.A.rows(); ++i)
    states.push_back(named(prefix + "_x" + std::to_string(i + 1), "control-law state"));
  return StateSpace(r.A, r.B, Matrix::Zero(r.A.rows(), 0), r.C, r.D, Matrix::Zero(r.C.rows(), 0),
                    std::move(states), std::move(inputs), {}, std::move(outputs), {});
}

}  // namespace

ControllerElement loop_element(ElementKind kind, std::vector<double> theta,
                               const std::string& where) {
  const auto names = element_parameter_names(kind);
  const std::string w = where + " (" + to_string(kind) + ")";
  if (kind == ElementKind::state_space || theta.size() != names.size())
    throw InputError(w + ": " + std::to_string(theta.size()) + " parameters, expected " +
                     std::to_string(names.size()));
  for (std::size_t j = 0; j < names.size(); ++j) {
    const double v = theta[j];
    const bool positive = names[j] == "T1" || names[j] == "T2" || names[j] == "tau" ||
                          names[j] == "omega" || names[j] == "zeta_p";
    if (!std::isfinite(v) || (positive && !(v > 0.0)) || (names[j] == "zeta_z" && v < 0.0) ||
        (names[j] == "zeta" && !(v > 0.0)))
      throw InputError(w + ": " + names[j] + " = " + format_double(v) + ", expected " +
                       (names[j] == "zeta_z"             ? "a finite value >= 0"
                        : positive || names[j] == "zeta" ? "a finite value > 0"
                                                         : "a finite value"));
  }
  return ControllerElement::siso(
      to_string(kind), kind, 0, 0,
      Eigen::Map<const Eigen::VectorXd>(theta.data(), static_cast<Eigen::Index>(theta.size())));
}

ControllerElement transfer_function_element(std::vector<double> num, std::vector<double> den,
                                            const std::string& where) {
  const std::string w = where + " (tf)";
  while (!num.empty() && num.front() == 0.0) num.erase(num.begin());
  if (den.empty() || den.front() == 0.0 || !std::isfinite(den.front()))
    throw InputError(w + ": the denominator needs a non-zero leading coefficient");
  for (double v : num)
    if (!std::isfinite(v)) throw InputError(w + ": non-finite numerator coefficient");
  for (double v : den)
    if (!std::isfinite(v)) throw InputError(w + ": non-finite denominator coefficient");
  const int n = static_cast<int>(den.size()) - 1;
  if (static_cast<int>(num.size()) - 1 > n)
    throw InputError(w + ": improper transfer function (numerator degree " +
                     std::to_string(num.size() - 1) + " > denominator degree " + std::to_string(n) +
                     ")");
  // Controllable canonical form: pad the numerator to n + 1 coefficients, scale by den0.
  std::vector<double> b(static_cast<std::size_t>(n) + 1, 0.0);
  for (std::size_t i = 0; i < num.size(); ++i) b[n + 1 - num.size() + i] = num[i] / den[0];
  Matrix A = Matrix::Zero(n, n), B = Matrix::Zero(n, 1), C = Matrix::Zero(1, n);
  const Matrix D = Matrix::Constant(1, 1, b[0]);
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1.0;
  for (int i = 0; i < n; ++i) {
    const double ai = den[n - i] / den[0];  // coefficient of s^i
    A(n - 1, i) = -ai;
    C(0, i) = b[n - i] - ai * b[0];  // b_i - a_i b_n (direct term removed)
  }
  if (n > 0) B(n - 1, 0) = 1.0;
  return state_space_element(A, B, C, D, where);
}

ControllerElement state_space_element(const Matrix& A, const Matrix& B, const Matrix& C,
                                      const Matrix& D, const std::string& where) {
  const std::string w = where + " (state_space)";
  const Eigen::Index n = A.rows();
  if (A.cols() != n || B.rows() != n || C.cols() != n || D.rows() != C.rows() ||
      D.cols() != B.cols() || D.rows() == 0 || D.cols() == 0)
    throw InputError(w +
                     ": expected A (n x n), B (n x m), C (l x n), D (l x m) with m, l >= 1, "
                     "found A " +
                     std::to_string(A.rows()) + " x " + std::to_string(A.cols()) + ", B " +
                     std::to_string(B.rows()) + " x " + std::to_string(B.cols()) + ", C " +
                     std::to_string(C.rows()) + " x " + std::to_string(C.cols()) + ", D " +
                     std::to_string(D.rows()) + " x " + std::to_string(D.cols()));
  require_finite(A, "A", w);
  require_finite(B, "B", w);
  require_finite(C, "C", w);
  require_finite(D, "D", w);
  return ControllerElement::state_space("state_space", first_indices(B.cols()),
                                        first_indices(C.rows()), A, B, C, D);
}

StateSpace control_element_model(const ControllerElement& e) {
  const Realization r = e.realize(e.theta);
  return to_model(r, "element", numbered("in", r.B.cols(), "control-law input"),
                  numbered("out", r.C.rows(), "control-law output"));
}

StateSpace control_loop_model(const ControlLoop& loop) {
  const std::string where = "control loop '" + loop.name + "'";
  if (loop.elements.empty()) throw InputError(where + ": no elements");
  Realization chain;
  for (std::size_t i = 0; i < loop.elements.size(); ++i) {
    const Realization r = loop.elements[i].realize(loop.elements[i].theta);
    const Eigen::Index width =
        i == 0 ? static_cast<Eigen::Index>(loop.from.size()) : chain.C.rows();
    if (r.B.cols() != width)
      throw InputError(
          where + ", element " + std::to_string(i + 1) + " (" +
          to_string(loop.elements[i].kind) + "): " + std::to_string(r.B.cols()) +
          " inputs, expected " + std::to_string(width) +
          (i == 0 ? " (the signals of `from`)" : " (the outputs of the element before)"));
    chain = i == 0 ? r : cascade(chain, r);
  }
  if (chain.C.rows() != static_cast<Eigen::Index>(loop.to.size()))
    throw InputError(where + ": the last element has " + std::to_string(chain.C.rows()) +
                     " outputs, expected " + std::to_string(loop.to.size()) +
                     " (the signals of `to`)");
  SignalList in, out;
  for (const auto& f : loop.from) in.push_back(named(f, "control-law input"));
  for (const auto& t : loop.to) out.push_back(named(t, "control-law output"));
  return to_model(chain, loop.name, std::move(in), std::move(out));
}

StateSpace close_control_loops(const StateSpace& plant, const std::vector<ControlLoop>& loops) {
  StateSpace sys = plant;
  for (const ControlLoop& loop : loops) {
    for (const auto& f : loop.from)
      require_signal(sys.outputs(), f, "plant output (control loop '" + loop.name + "')");
    for (const auto& t : loop.to)
      require_signal(sys.inputs(), t, "plant input (control loop '" + loop.name + "')");
    const StateSpace closed = dynamic_feedback(sys, control_loop_model(loop));
    // The controller outputs (named as the inputs they drive) are reported as `<loop>` or,
    // for a loop driving several inputs, `<loop>.<input>`.
    SignalList outputs = closed.outputs();
    const std::size_t first = outputs.size() - loop.to.size();
    for (std::size_t k = 0; k < loop.to.size(); ++k) {
      Signal& s = outputs[first + k];
      s.name = loop.to.size() == 1 ? loop.name : loop.name + "." + loop.to[k];
      s.description = "control loop output, added to " + loop.to[k];
    }
    sys = StateSpace(closed.A(), closed.B(), closed.G(), closed.C(), closed.D(), closed.H(),
                     closed.states(), closed.inputs(), closed.disturbances(), std::move(outputs),
                     closed.operating_point());
  }
  return sys;
}

}  // namespace ase
