// Frequency-domain path of the gust RMS: adaptive Gauss-Kronrod integration of
// |H(jw)|^2 Phi(w) over 0..inf, with H evaluated through a Hessenberg form of A (O(n^2) per
// frequency after one O(n^3) reduction).
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <numbers>
#include <queue>

#include "asekit/analysis/eigen_decomposition.hpp"
#include "asekit/analysis/gust_rms.hpp"
#include "asekit/analysis/gust_statistics.hpp"
#include "asekit/core/error.hpp"

namespace ase {
namespace {

using cd = std::complex<double>;

// h(w) = C (jw I - A)^-1 g + d with A = Q H Q^T (H upper Hessenberg).
class HessenbergResponse {
 public:
  explicit HessenbergResponse(const GustPlant& p) : d_(p.d) {
    const int n = p.num_states();
    if (n > 0) {
      Eigen::HessenbergDecomposition<Matrix> hd(p.A);
      H_ = hd.matrixH();
      const Matrix Q = hd.matrixQ();
      gq_ = Q.transpose() * p.g;
      cq_ = p.C * Q;
    }
    M_.resize(n, n);
    z_.resize(n);
  }
  // Solves (jw I - H) z = gq by Gaussian elimination with adjacent-row pivoting (Hessenberg
  // structure: one subdiagonal entry per column), then h = CQ z + d.
  Eigen::VectorXcd operator()(double w) {
    const Eigen::Index n = H_.rows();
    Eigen::VectorXcd h = d_.cast<cd>();
    if (n == 0) return h;
    M_ = -H_.cast<cd>();
    M_.diagonal().array() += cd(0.0, w);
    z_ = gq_.cast<cd>();
    for (Eigen::Index k = 0; k + 1 < n; ++k) {
      if (std::abs(M_(k + 1, k)) > std::abs(M_(k, k))) {
        M_.row(k).tail(n - k).swap(M_.row(k + 1).tail(n - k));
        std::swap(z_(k), z_(k + 1));
      }
      if (M_(k + 1, k) == cd(0.0)) continue;
      if (M_(k, k) == cd(0.0)) throw NumericalError("gust frequency path: singular jwI - A");
      const cd f = M_(k + 1, k) / M_(k, k);
      M_.row(k + 1).tail(n - k - 1) -= f * M_.row(k).tail(n - k - 1);
      M_(k + 1, k) = 0.0;
      z_(k + 1) -= f * z_(k);
    }
    for (Eigen::Index k = n - 1; k >= 0; --k) {
      if (M_(k, k) == cd(0.0)) throw NumericalError("gust frequency path: singular jwI - A");
      cd s = z_(k);
      if (k + 1 < n) s -= (M_.row(k).tail(n - k - 1) * z_.tail(n - k - 1))(0, 0);
      z_(k) = s / M_(k, k);
    }
    h += cq_.cast<cd>() * z_;
    return h;
  }

 private:
  Matrix H_, cq_;
  Vector gq_, d_;
  Eigen::MatrixXcd M_;
  Eigen::VectorXcd z_;
};

double spectrum_value(const Turbulence& t, const RationalShape* rational, double w) {
  if (!rational) return temporal_psd(t, w);
  const double tau = t.scale_length / t.velocity, u = tau * w;
  double r = 1.0;
  for (double z : rational->zeros) r *= 1.0 + u * u / (z * z);
  for (double p : rational->poles) r /= 1.0 + u * u / (p * p);
  return t.sigma * t.sigma * tau / std::numbers::pi * r;
}

// Gauss-Kronrod 7/15 nodes and weights on [-1, 1] (QUADPACK QK15).
constexpr std::array<double, 8> kXgk = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kWgk = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kWg = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Piece {
  double a = 0, b = 0;  // in the integration variable (omega, or t for the tail)
  bool tail = false;
  Vector value, error;
  double key = 0;
  bool operator<(const Piece& o) const { return key < o.key; }
};

class Integrator {
 public:
  Integrator(const GustPlant& p, const Turbulence& t, const RationalShape* rational,
             GustFrequencyResponse response)
      : response_(std::move(response)), turb_(t), rational_(rational), ny_(p.num_outputs()) {
    white_rate_.resize(static_cast<std::size_t>(ny_));
    for (int i = 0; i < ny_; ++i) white_rate_[static_cast<std::size_t>(i)] = p.d(i) != 0.0;
    ncov_ = ny_ * (ny_ + 1) / 2;
  }
  int size() const { return ncov_ + ny_; }
  int evaluations = 0;
  bool white_rate(int i) const { return white_rate_[static_cast<std::size_t>(i)]; }

  // Integrand in omega: upper triangle of Re(h conj h^T) Phi, then w^2 |h_i|^2 Phi.
  Vector integrand(double w) {
    ++evaluations;
    const Eigen::VectorXcd h = response_(w);
    const double phi = spectrum_value(turb_, rational_, w);
    Vector f(size());
    int k = 0;
    for (int i = 0; i < ny_; ++i)
      for (int j = i; j < ny_; ++j) f(k++) = (h(i) * std::conj(h(j))).real() * phi;
    for (int i = 0; i < ny_; ++i) f(k++) = white_rate(i) ? 0.0 : w * w * std::norm(h(i)) * phi;
    return f;
  }

  // Tail: w = w_t / t^3, dw = 3 w_t / t^4 dt (smooth at t -> 0 for spectra decaying like
  // w^-5/3 or faster).
  Vector mapped(const Piece& pc, double x) {
    if (!pc.tail) return integrand(x);
    const double w = tail_start_ / (x * x * x);
    return integrand(w) * (3.0 * tail_start_ / (x * x * x * x));
  }

  void evaluate(Piece& pc) {
    const double c = 0.5 * (pc.a + pc.b), hl = 0.5 * (pc.b - pc.a);
    Vector fc = mapped(pc, c);
    Vector k15 = kWgk[7] * fc, g7 = kWg[3] * fc;
    for (int j = 0; j < 7; ++j) {
      const Vector f1 = mapped(pc, c - hl * kXgk[static_cast<std::size_t>(j)]);
      const Vector f2 = mapped(pc, c + hl * kXgk[static_cast<std::size_t>(j)]);
      k15 += kWgk[static_cast<std::size_t>(j)] * (f1 + f2);
      if (j % 2 == 1) g7 += kWg[static_cast<std::size_t>(j / 2)] * (f1 + f2);
    }
    pc.value = k15 * hl;
    pc.error = ((k15 - g7) * hl).cwiseAbs();
  }

  double tail_start_ = 1.0;

 private:
  GustFrequencyResponse response_;
  Turbulence turb_;
  const RationalShape* rational_;
  int ny_, ncov_;
  std::vector<bool> white_rate_;
};

ComplexVector plant_eigenvalues(const GustPlant& p) {
  return p.num_states() > 0 ? eigen_decomposition(p.A, false).values : ComplexVector();
}

std::vector<double> breakpoints(const ComplexVector& eig, const Turbulence& t) {
  std::vector<double> b;
  {
    for (Eigen::Index i = 0; i < eig.size(); ++i) {
      const double wd = std::abs(eig(i).imag()), s = std::abs(eig(i).real());
      b.push_back(std::abs(eig(i)));
      if (wd > 0) {
        b.push_back(wd);
        for (double k : {1.0, 5.0}) {
          if (wd - k * s > 0) b.push_back(wd - k * s);
          b.push_back(wd + k * s);
        }
      }
    }
  }
  b.push_back(t.velocity / t.scale_length);
  b.erase(
      std::remove_if(b.begin(), b.end(), [](double x) { return !(x > 0) || !std::isfinite(x); }),
      b.end());
  std::sort(b.begin(), b.end());
  std::vector<double> u;
  for (double x : b)
    if (u.empty() || x > u.back() * (1 + 1e-6)) u.push_back(x);
  return u;
}

}  // namespace

MethodResult gust_response_frequency(const GustPlant& plant, const Turbulence& turbulence,
                                     const GustOptions& options) {
  return frequency_path(plant, turbulence, options, plant_eigenvalues(plant));
}

MethodResult frequency_path(const GustPlant& plant, const Turbulence& turbulence,
                            const GustOptions& options, const ComplexVector& eigenvalues) {
  // One Hessenberg form per call; the integrator calls it from one thread.
  auto hessenberg = std::make_shared<HessenbergResponse>(plant);
  return frequency_path(plant, turbulence, options, eigenvalues,
                        [hessenberg](double w) { return (*hessenberg)(w); });
}

MethodResult frequency_path(const GustPlant& plant, const Turbulence& turbulence,
                            const GustOptions& options, const ComplexVector& eigenvalues,
                            const GustFrequencyResponse& response) {
  validate(turbulence);
  const RationalShape* rational = options.frequency_spectrum == FrequencySpectrum::rational
                                      ? &rational_shape(turbulence.kind, options.von_karman_order)
                                      : nullptr;
  Integrator integ(plant, turbulence, rational, response);
  const int ny = plant.num_outputs(), K = integ.size();
  const std::vector<double> bp = breakpoints(eigenvalues, turbulence);
  integ.tail_start_ = 4.0 * bp.back();
  std::vector<Piece> pieces;
  double lo = 0.0;
  for (double x : bp) {
    pieces.push_back({lo, x, false, {}, {}, 0});
    lo = x;
  }
  pieces.push_back({lo, integ.tail_start_, false, {}, {}, 0});
  pieces.push_back({0.0, 1.0, true, {}, {}, 0});
  for (auto& pc : pieces) integ.evaluate(pc);

  Vector total = Vector::Zero(K), err = Vector::Zero(K);
  auto scales = [&](const Vector& tot) {
    // Diagonal variances and rates scale themselves; covariances scale with sqrt(var_i var_j).
    Vector s(K);
    std::vector<double> var(static_cast<std::size_t>(ny));
    int k = 0;
    for (int i = 0; i < ny; ++i)
      for (int j = i; j < ny; ++j, ++k)
        if (i == j) var[static_cast<std::size_t>(i)] = std::abs(tot(k));
    k = 0;
    for (int i = 0; i < ny; ++i)
      for (int j = i; j < ny; ++j, ++k)
        s(k) = std::sqrt(var[static_cast<std::size_t>(i)] * var[static_cast<std::size_t>(j)]);
    for (int i = 0; i < ny; ++i, ++k) s(k) = std::abs(tot(k));
    const double floor = std::max(1e-300, 1e-14 * s.maxCoeff());
    return Vector(s.cwiseMax(floor));
  };
  for (const auto& pc : pieces) {
    total += pc.value;
    err += pc.error;
  }
  Vector scale = scales(total);
  std::priority_queue<Piece> heap;
  for (auto& pc : pieces) {
    pc.key = pc.error.cwiseQuotient(scale).maxCoeff();
    heap.push(std::move(pc));
  }
  bool converged = false;
  std::size_t rebuild_at = heap.size() * 2;
  while (true) {
    if ((err.cwiseQuotient(scale)).maxCoeff() <= options.relative_tolerance) {
      converged = true;
      break;
    }
    if (integ.evaluations + 30 > options.max_evaluations) break;
    Piece top = heap.top();
    heap.pop();
    const double mid = 0.5 * (top.a + top.b);
    if (!(mid > top.a && mid < top.b)) {  // cannot split further: keep its error
      top.key = 0;
      heap.push(std::move(top));
      break;
    }
    Piece left{top.a, mid, top.tail, {}, {}, 0}, right{mid, top.b, top.tail, {}, {}, 0};
    integ.evaluate(left);
    integ.evaluate(right);
    total += left.value + right.value - top.value;
    err += left.error + right.error - top.error;
    left.key = left.error.cwiseQuotient(scale).maxCoeff();
    right.key = right.error.cwiseQuotient(scale).maxCoeff();
    heap.push(std::move(left));
    heap.push(std::move(right));
    if (heap.size() >= rebuild_at) {  // rescale keys with the refined totals
      scale = scales(total);
      std::vector<Piece> all;
      while (!heap.empty()) {
        all.push_back(heap.top());
        heap.pop();
      }
      total.setZero();
      err.setZero();
      for (auto& pc : all) {
        total += pc.value;
        err += pc.error;
        pc.key = pc.error.cwiseQuotient(scale).maxCoeff();
        heap.push(std::move(pc));
      }
      rebuild_at = heap.size() * 2;
    }
  }
  scale = scales(total);
  Matrix cov(ny, ny);
  Vector rate(ny);
  int k = 0;
  for (int i = 0; i < ny; ++i)
    for (int j = i; j < ny; ++j, ++k) cov(i, j) = cov(j, i) = total(k);
  for (int i = 0; i < ny; ++i, ++k)
    rate(i) = integ.white_rate(i) ? std::numeric_limits<double>::infinity() : total(k);
  MethodResult r;
  r.method = "frequency";
  r.evaluations = integ.evaluations;
  r.converged = converged;
  r.error_estimate = err.cwiseQuotient(scale).maxCoeff();
  fill_statistics(r, plant, cov, rate, turbulence.sigma);
  return r;
}

PsdTable output_psd(const GustPlant& plant, const Turbulence& turbulence,
                    const std::vector<double>& omegas) {
  validate(turbulence);
  HessenbergResponse resp(plant);
  PsdTable t;
  t.omega = omegas;
  t.outputs.resize(static_cast<Eigen::Index>(omegas.size()), plant.num_outputs());
  for (std::size_t k = 0; k < omegas.size(); ++k) {
    const double phi = temporal_psd(turbulence, omegas[k]);
    t.gust.push_back(phi);
    const Eigen::VectorXcd h = resp(omegas[k]);
    for (int i = 0; i < plant.num_outputs(); ++i)
      t.outputs(static_cast<Eigen::Index>(k), i) = std::norm(h(i)) * phi;
  }
  return t;
}

std::vector<double> default_psd_grid(const GustPlant& plant, const Turbulence& turbulence,
                                     int points) {
  const std::vector<double> bp = breakpoints(plant_eigenvalues(plant), turbulence);
  const double lo = 1e-2 * bp.front(), hi = 1e2 * bp.back();
  std::vector<double> w;
  const int n = std::max(points, 2);
  for (int i = 0; i < n; ++i) w.push_back(lo * std::pow(hi / lo, static_cast<double>(i) / (n - 1)));
  return w;
}

}  // namespace ase
