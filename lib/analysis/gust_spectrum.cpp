#include "asekit/analysis/gust_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <sstream>

#include "asekit/core/error.hpp"
#include "asekit/linalg/lyapunov.hpp"

namespace ase {
namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

constexpr double kPi = std::numbers::pi;

double ln_shape_model(const std::vector<double>& zeros, const std::vector<double>& poles,
                      double u) {
  double s = 0;
  for (double z : zeros) s += std::log1p(u * u / (z * z));
  for (double p : poles) s -= std::log1p(u * u / (p * p));
  return s;
}

// Cascade of first-order sections, input side first: p0/(s + p0), then
// (1 + s/z_k)/(1 + s/p_k) = (p_k/z_k) [1 + (z_k - p_k)/(s + p_k)]. Frequencies scaled by 1/tau.
ShapingFilter cascade(const RationalShape& shape, double gain, double tau) {
  const int n = static_cast<int>(shape.poles.size());
  ShapingFilter f;
  f.A = Matrix::Zero(n, n);
  f.B = Matrix::Zero(n, 1);
  f.B(0, 0) = 1.0;
  Eigen::RowVectorXd c = Eigen::RowVectorXd::Zero(n);
  const double p0 = shape.poles[0] / tau;
  f.A(0, 0) = -p0;
  c(0) = p0;
  for (int k = 1; k < n; ++k) {
    const double p = shape.poles[static_cast<std::size_t>(k)] / tau;
    const double z = shape.zeros[static_cast<std::size_t>(k - 1)] / tau;
    f.A.row(k) = c;
    f.A(k, k) = -p;
    Eigen::RowVectorXd next = (p / z) * c;
    next(k) += (p / z) * (z - p);
    c = next;
  }
  f.C = gain * c;
  f.shape = &shape;
  return f;
}

double filter_variance(const RationalShape& shape) {
  const ShapingFilter f = cascade(shape, 1.0, 1.0);
  const auto lyap = solve_lyapunov(f.A, f.B * f.B.transpose());
  return (f.C * lyap.X * f.C.transpose())(0, 0);
}

RationalShape dryden_shape() {
  RationalShape s;
  s.zeros = {1.0 / std::sqrt(3.0)};
  s.poles = {1.0, 1.0};
  s.description = "Dryden, exact: sqrt(L/V) (1 + sqrt(3) L s/V) / (1 + L s/V)^2";
  s.variance_ratio = filter_variance(s);
  return s;
}

// Levenberg-Marquardt on theta = ln(corner frequencies), residual ln|R|^2 - ln F on a log grid.
RationalShape fit_von_karman(int order) {
  const double a = von_karman_a();
  const double u_max = std::pow(10.0, std::min(0.5 * order, 4.0));
  std::vector<double> u;
  for (double e = -3.0; e <= std::log10(u_max) + 1e-12; e += 1.0 / 60.0)
    u.push_back(std::pow(10.0, e));
  const int nz = order - 1, np = order, m = nz + np;
  const int nk = static_cast<int>(u.size());
  Eigen::VectorXd target(nk);
  for (int k = 0; k < nk; ++k)
    target(k) = std::log(spectrum_shape(SpectrumKind::von_karman, u[static_cast<std::size_t>(k)]));
  // Start from the Dryden-like shape (a zero below a double pole gives the bump of F above 1
  // near u = 0.5/a), then zero-pole pairs spread to u_max, each zero 2/3 of the way to the next
  // pole (slope -2 over 2/3 and -1 over 1/3 of each step: the mean -5/3 of the tail).
  Eigen::VectorXd theta(m);
  const double rho = order > 2 ? std::pow(u_max * a, 1.0 / (order - 1)) : 1.0;
  for (int j = 0; j < np; ++j)
    theta(nz + j) = std::log((1.0 / a) * std::pow(rho, std::max(j - 1, 0)));
  if (nz > 0) theta(0) = std::log(0.55 / a);
  for (int i = 1; i < nz; ++i) theta(i) = theta(nz + i) + (2.0 / 3.0) * std::log(rho);
  auto unpack = [&](const Eigen::VectorXd& t, std::vector<double>& zs, std::vector<double>& ps) {
    zs.resize(static_cast<std::size_t>(nz));
    ps.resize(static_cast<std::size_t>(np));
    for (int i = 0; i < nz; ++i) zs[static_cast<std::size_t>(i)] = std::exp(t(i));
    for (int j = 0; j < np; ++j) ps[static_cast<std::size_t>(j)] = std::exp(t(nz + j));
  };
  auto residual = [&](const Eigen::VectorXd& t) {
    std::vector<double> zs, ps;
    unpack(t, zs, ps);
    Eigen::VectorXd r(nk);
    for (int k = 0; k < nk; ++k)
      r(k) = ln_shape_model(zs, ps, u[static_cast<std::size_t>(k)]) - target(k);
    return r;
  };
  double lambda = 1e-3;
  Eigen::VectorXd r = residual(theta);
  double cost = r.squaredNorm();
  bool converged = false;
  for (int it = 0; it < 500 && !converged; ++it) {
    Eigen::MatrixXd J(nk, m);
    for (int k = 0; k < nk; ++k) {
      const double uk = u[static_cast<std::size_t>(k)];
      for (int i = 0; i < m; ++i) {
        const double q = uk * uk * std::exp(-2.0 * theta(i));
        const double d = 2.0 * q / (1.0 + q);
        J(k, i) = i < nz ? -d : d;
      }
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 20 && !improved; ++tries) {
      Eigen::MatrixXd Mlm = JtJ;
      Mlm.diagonal() += lambda * (JtJ.diagonal().array() + 1e-12).matrix();
      const Eigen::VectorXd step = Mlm.ldlt().solve(-g);
      Eigen::VectorXd trial = (theta + step).cwiseMax(std::log(1e-6)).cwiseMin(std::log(1e7));
      const Eigen::VectorXd rt = residual(trial);
      const double ct = rt.squaredNorm();
      if (ct < cost) {
        const double rel = (cost - ct) / cost;
        theta = trial;
        r = rt;
        cost = ct;
        lambda = std::max(lambda / 3.0, 1e-12);
        improved = true;
        converged = rel < 1e-14;
      } else {
        lambda *= 4.0;
      }
    }
    if (!improved) break;
  }
  RationalShape s;
  unpack(theta, s.zeros, s.poles);
  // Sort poles ascending and zeros ascending: any pairing gives the same |R|, the cascade
  // only needs p and z paired per section.
  std::sort(s.zeros.begin(), s.zeros.end());
  std::sort(s.poles.begin(), s.poles.end());
  s.max_log_error = r.cwiseAbs().maxCoeff();
  s.fit_band_max = u_max;
  s.variance_ratio = filter_variance(s);
  s.description = "von Karman, rational fit of order " + std::to_string(order) +
                  " (least squares of ln Phi on L omega / V in [1e-3, " +
                  std::to_string(static_cast<long long>(u_max)) + "])";
  return s;
}

}  // namespace

std::string_view to_string(SpectrumKind k) {
  return k == SpectrumKind::dryden ? "dryden" : "vonkarman";
}

SpectrumKind spectrum_from_string(std::string_view text) {
  if (text == "dryden") return SpectrumKind::dryden;
  if (text == "vonkarman" || text == "von-karman" || text == "von_karman" || text == "karman")
    return SpectrumKind::von_karman;
  throw InputError("spectrum '" + std::string(text) + "': expected dryden or vonkarman");
}

double von_karman_a() {
  static const double a = std::tgamma(1.0 / 3.0) / (std::sqrt(kPi) * std::tgamma(5.0 / 6.0));
  return a;
}

void validate(const Turbulence& t) {
  auto check = [](double v, const char* what, const char* hint) {
    if (!(std::isfinite(v) && v > 0))
      throw InputError(std::string(what) + " = " + fmt(v) + ": expected a positive finite value" +
                       hint);
  };
  if (!(t.velocity > 0))
    throw InputError("velocity: missing or not positive (found " + fmt(t.velocity) +
                     "); the gust spectra are spatial and need the true airspeed V (m/s) to become "
                     "temporal: give --velocity or an operating point 'V' in the model");
  check(t.velocity, "velocity", " (m/s)");
  check(t.scale_length, "scale length L", " (m)");
  check(t.sigma, "sigma", " (RMS gust velocity, m/s)");
}

double spectrum_shape(SpectrumKind kind, double u) {
  if (kind == SpectrumKind::dryden) {
    const double q = u * u;
    return (1.0 + 3.0 * q) / ((1.0 + q) * (1.0 + q));
  }
  const double aq = von_karman_a() * u;
  const double q = aq * aq;
  return (1.0 + (8.0 / 3.0) * q) / std::pow(1.0 + q, 11.0 / 6.0);
}

double temporal_psd(const Turbulence& t, double omega) {
  const double tau = t.scale_length / t.velocity;
  return t.sigma * t.sigma * tau / kPi * spectrum_shape(t.kind, tau * omega);
}

const RationalShape& rational_shape(SpectrumKind kind, int order) {
  if (kind == SpectrumKind::dryden) {
    static const RationalShape dryden = dryden_shape();
    return dryden;
  }
  if (order < 1 || order > 12)
    throw InputError("von Karman approximation order " + std::to_string(order) +
                     ": expected 1..12");
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<RationalShape>> cache;
  std::lock_guard lock(mutex);
  auto& slot = cache[order];
  if (!slot) slot = std::make_unique<RationalShape>(fit_von_karman(order));
  return *slot;
}

ShapingFilter shaping_filter(const Turbulence& t, int von_karman_order) {
  validate(t);
  const RationalShape& shape = rational_shape(t.kind, von_karman_order);
  const double tau = t.scale_length / t.velocity;
  return cascade(shape, t.sigma * std::sqrt(tau), tau);
}

}  // namespace ase
