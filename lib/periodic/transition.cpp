#include "periodic/transition.hpp"

#include <cmath>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/error.hpp"

namespace ase {
namespace {

struct Stepper {
  const AzimuthFunction& A;
  double omega;
  double tol;
  int max_depth;

  Matrix eval(double t) const {
    Matrix a = A(omega * t);
    if (!a.allFinite()) throw NumericalError("Floquet: A(psi) is not finite at psi = " + std::to_string(omega * t));
    return a;
  }

  // Fourth-order Magnus step over [t0, t0 + h].
  Matrix magnus(double t0, double h) const {
    const double c = std::sqrt(3.0) / 6.0;
    const Matrix a1 = eval(t0 + (0.5 - c) * h), a2 = eval(t0 + (0.5 + c) * h);
    const Matrix om = 0.5 * h * (a1 + a2) + (std::sqrt(3.0) / 12.0) * h * h * (a2 * a1 - a1 * a2);
    return om.exp();
  }

  Matrix step(double t0, double h, const Matrix& whole, int depth) const {
    const Matrix first = magnus(t0, 0.5 * h), second = magnus(t0 + 0.5 * h, 0.5 * h);
    const Matrix halves = second * first;
    const double scale = std::max(1.0, halves.cwiseAbs().maxCoeff());
    const double err = (halves - whole).cwiseAbs().maxCoeff() / scale;
    if (err <= tol) return halves + (halves - whole) / 15.0;
    if (depth >= max_depth)
      throw NumericalError("Floquet: step error control failed near psi = " +
                           std::to_string(omega * t0) + " rad (error " + std::to_string(err) +
                           " after " + std::to_string(depth) + " halvings)");
    return step(t0 + 0.5 * h, 0.5 * h, second, depth + 1) * step(t0, 0.5 * h, first, depth + 1);
  }
};

}  // namespace

std::vector<Matrix> step_transition_matrices(const AzimuthFunction& A, int n, double omega,
                                             const TransitionOptions& options) {
  if (options.steps < 1)
    throw InputError("Floquet: " + std::to_string(options.steps) + " azimuth steps, expected >= 1");
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw InputError("Floquet: rotor speed " + std::to_string(omega) + " rad/s, expected > 0");
  const Stepper s{A, omega, options.tolerance, options.max_depth};
  const double period = 2.0 * std::numbers::pi / omega;
  const double h = period / options.steps;
  std::vector<Matrix> out;
  out.reserve(static_cast<size_t>(options.steps));
  for (int k = 0; k < options.steps; ++k) {
    const double t0 = k * h;
    Matrix phi = s.step(t0, h, s.magnus(t0, h), 0);
    if (phi.rows() != n || phi.cols() != n)
      throw DimensionError("Floquet: A(psi) is " + std::to_string(phi.rows()) + "x" +
                           std::to_string(phi.cols()) + ", expected " + std::to_string(n) + "x" +
                           std::to_string(n));
    out.push_back(std::move(phi));
  }
  return out;
}

}  // namespace ase
