#include "asekit/analysis/gust_rms.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "asekit/analysis/eigen_decomposition.hpp"
#include "asekit/analysis/gust_plant.hpp"
#include "asekit/analysis/gust_statistics.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/finite_result.hpp"
#include "asekit/linalg/lyapunov.hpp"

namespace ase {

std::string_view to_string(Method m) {
  switch (m) {
    case Method::lyapunov:
      return "lyapunov";
    case Method::frequency:
      return "frequency";
    case Method::both:
      return "both";
  }
  return "both";
}

Method method_from_string(std::string_view text) {
  if (text == "lyapunov") return Method::lyapunov;
  if (text == "frequency") return Method::frequency;
  if (text == "both") return Method::both;
  throw InputError("method '" + std::string(text) + "': expected lyapunov, frequency or both");
}

void fill_statistics(MethodResult& r, const GustPlant& plant, const Matrix& covariance,
                     const Vector& rate_variance, double sigma_w) {
  const int ny = plant.num_outputs();
  const std::string step = "gust response (" + r.method + ")";
  require_finite_result(covariance, step, "output covariance");
  r.covariance = 0.5 * (covariance + covariance.transpose());
  r.correlation = Matrix::Zero(ny, ny);
  r.outputs.resize(static_cast<std::size_t>(ny));
  for (int i = 0; i < ny; ++i) {
    auto& o = r.outputs[static_cast<std::size_t>(i)];
    o.name = plant.output_names[static_cast<std::size_t>(i)];
    o.unit = plant.output_units[static_cast<std::size_t>(i)];
    o.rms = std::sqrt(std::max(0.0, r.covariance(i, i)));
    o.abar = o.rms / sigma_w;
    o.rate_rms = std::isinf(rate_variance(i)) ? rate_variance(i)
                                              : std::sqrt(std::max(0.0, rate_variance(i)));
    require_finite_result(o.rms, step, "rms of output '" + o.name + "'");
    // n0 = sigma_y' / (2 pi sigma_y) (Rice) is 0/0 for an output the gust does not reach (the
    // row of an excluded rigid-body state, say): left missing (NaN, written as an empty field or
    // null) and named by zero_outputs(), never a NaN computed from finite values.
    o.n0 = o.rms > 0 ? o.rate_rms / (2.0 * std::numbers::pi * o.rms)
                     : std::numeric_limits<double>::quiet_NaN();
    if (o.rms > 0 && std::isnan(o.n0))
      require_finite_result(o.n0, step, "n0 of output '" + o.name + "'");
  }
  for (int i = 0; i < ny; ++i)
    for (int j = 0; j < ny; ++j) {
      const double s =
          r.outputs[static_cast<std::size_t>(i)].rms * r.outputs[static_cast<std::size_t>(j)].rms;
      r.correlation(i, j) =
          s > 0 ? r.covariance(i, j) / s : std::numeric_limits<double>::quiet_NaN();
    }
}

std::vector<std::string> zero_outputs(const MethodResult& r) {
  std::vector<std::string> names;
  for (const auto& o : r.outputs)
    if (!(o.rms > 0)) names.push_back(o.name);
  return names;
}

namespace {

/// The Lyapunov path. Only the output covariances are needed, so they are computed in the
/// Schur basis of the augmented matrix (output_covariance: no n x n transformations of
/// the right-hand side and the solution). With `check_stability` the plant's stability is
/// checked on the eigenvalues of that Schur form (the augmented matrix: the plant's eigenvalues
/// and the strictly stable filter's) before the solution is used: the check then costs no
/// separate eigenvalue decomposition (about a third of the Lyapunov solve).
MethodResult lyapunov_path(const GustPlant& plant, const Turbulence& turbulence,
                           int von_karman_order, bool check_stability) {
  const ShapingFilter f = shaping_filter(turbulence, von_karman_order);
  const int n = plant.num_states(), nf = static_cast<int>(f.A.rows());
  const int na = n + nf, ny = plant.num_outputs();
  // x_a = [x; x_f]:  x' = A x + g C_f x_f,  x_f' = A_f x_f + B_f n,  y = C x + d C_f x_f.
  Matrix Aa = Matrix::Zero(na, na), Ba = Matrix::Zero(na, 1), Ca(ny, na);
  Aa.topLeftCorner(n, n) = plant.A;
  Aa.topRightCorner(n, nf) = plant.g * f.C;
  Aa.bottomRightCorner(nf, nf) = f.A;
  Ba.bottomRows(nf) = f.B;
  Ca.leftCols(n) = plant.C;
  Ca.rightCols(nf) = plant.d * f.C;
  // Outputs y = Ca x_a and their rates y' = Ca Aa x_a + Ca Ba n in one solve.
  Matrix outputs(2 * ny, na);
  outputs.topRows(ny) = Ca;
  outputs.bottomRows(ny) = Ca * Aa;
  const auto lyap = output_covariance(Aa, Ba, outputs);
  if (check_stability && lyap.status != LyapunovStatus::schur_failed)
    require_stable_eigenvalues(lyap.eigenvalues);
  if (!lyap.ok())
    throw NumericalError("gust Lyapunov solve failed: " +
                         std::string(to_string(lyap.status)));
  const Matrix cov = lyap.P.topLeftCorner(ny, ny);
  // y' is white (infinite variance) where Ca Ba != 0.
  const Vector direct = Ca * Ba;
  Vector rate(ny);
  for (int i = 0; i < ny; ++i) {
    if (plant.d(i) != 0.0 && direct(i) != 0.0)
      rate(i) = std::numeric_limits<double>::infinity();
    else
      rate(i) = lyap.P(ny + i, ny + i);
  }
  MethodResult r;
  r.method = "lyapunov";
  r.error_estimate = lyap.residual;
  fill_statistics(r, plant, cov, rate, turbulence.sigma);
  return r;
}

}  // namespace

MethodResult gust_response_lyapunov(const GustPlant& plant, const Turbulence& turbulence,
                                    int von_karman_order) {
  return lyapunov_path(plant, turbulence, von_karman_order, false);
}

GustResult gust_response(const GustPlant& plant, const Turbulence& turbulence,
                         const GustOptions& options) {
  validate(turbulence);
  GustResult out;
  out.turbulence = turbulence;
  out.filter = &rational_shape(turbulence.kind, options.von_karman_order);
  if (options.method == Method::lyapunov) {
    // Stability from the Schur form of the Lyapunov solve: no eigenvalue decomposition of its own.
    out.lyapunov = lyapunov_path(plant, turbulence, options.von_karman_order, true);
    return out;
  }
  // One eigenvalue computation serves the stability check and the frequency break points.
  const ComplexVector eig =
      plant.num_states() > 0 ? eigen_decomposition(plant.A, false).values : ComplexVector();
  require_stable_eigenvalues(eig);
  if (options.method != Method::frequency)
    out.lyapunov = gust_response_lyapunov(plant, turbulence, options.von_karman_order);
  if (options.method != Method::lyapunov)
    out.frequency = frequency_path(plant, turbulence, options, eig);
  if (out.lyapunov && out.frequency) {
    for (std::size_t i = 0; i < out.lyapunov->outputs.size(); ++i) {
      const double a = out.lyapunov->outputs[i].rms, b = out.frequency->outputs[i].rms;
      out.rms_relative_difference.push_back(b > 0 ? std::abs(a - b) / b : std::abs(a - b));
    }
  }
  return out;
}

}  // namespace ase
