#include "asekit/periodic/floquet.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <unsupported/Eigen/FFT>

#include "asekit/core/error.hpp"
#include "asekit/core/finite_result.hpp"
#include "asekit/core/frequency_damping.hpp"
#include "asekit/periodic/fourier.hpp"
#include "asekit/periodic/periodic_schur.hpp"

namespace ase {
namespace {

using Cplx = std::complex<double>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Block {
  int start, size;
};

std::vector<Block> blocks_of(const PeriodicSchur& ps) {
  std::vector<Block> b;
  for (const auto& e : ps.eigenvalues)
    if (b.empty() || b.back().start != e.block) b.push_back({e.block, e.block_size});
  return b;
}

// Eigenvector, in the Schur basis at t = 0, of M = T_1 ... T_p for the eigenvalue mu of the
// block at `top`: back substitution over the blocks above it. A block above with the same
// eigenvalue (a repeated multiplier) is a free direction: its component is set to zero
// (least-squares solution of the singular block), which gives one eigenvector per position.
ComplexVector schur_eigenvector(const Matrix& M, const std::vector<Block>& blocks, const ProductEigenvalue& e,
                                Cplx mu) {
  const int top = e.block;
  ComplexVector y = ComplexVector::Zero(M.rows());
  if (e.block_size == 1) {
    y(top) = 1.0;
  } else {
    const Cplx a = M(top, top), b = M(top, top + 1), c = M(top + 1, top), d = M(top + 1, top + 1);
    if (std::abs(b) + std::abs(a - mu) >= std::abs(c) + std::abs(d - mu)) {
      y(top) = b;
      y(top + 1) = mu - a;
    } else {
      y(top) = mu - d;
      y(top + 1) = c;
    }
    y /= y.norm();
  }
  const int end = top + e.block_size;
  const double scale = std::max(M.topLeftCorner(end, end).cwiseAbs().maxCoeff(), 1e-300);
  const double tiny = 1e-10 * std::max(std::abs(mu), 1e-300);
  for (auto it = blocks.rbegin(); it != blocks.rend(); ++it) {
    if (it->start >= top) continue;
    const int j = it->start, k = it->size;
    const ComplexVector rhs = -(M.block(j, j + k, k, end - j - k).cast<Cplx>() * y.segment(j + k, end - j - k));
    ComplexMatrix blk = M.block(j, j, k, k).cast<Cplx>();
    blk -= mu * ComplexMatrix::Identity(k, k);
    if (k == 1) {
      y(j) = std::abs(blk(0, 0)) > tiny ? rhs(0) / blk(0, 0) : Cplx(0.0);
    } else {
      Eigen::JacobiSVD<ComplexMatrix> svd(blk, Eigen::ComputeFullU | Eigen::ComputeFullV);
      svd.setThreshold(std::max(tiny / scale, 1e-14));
      y.segment(j, k) = svd.solve(rhs);
    }
  }
  return y;
}

// Harmonics -W..W (columns) of the periodic eigenvector p_m = exp(-eta0 t_m) x(t_m) at the step
// azimuths, x(t_m) = Z_{p+1-m} T_{p+1-m} ... T_p y, propagated with per-step scaling (real and
// imaginary parts separately: the factors are real). The harmonics c_n = (1/p) sum_m p_m
// e^{-j n psi_m}, psi_m = 2 pi m / p, are the FFT of each state's samples (W <= (p - 1) / 2).
ComplexMatrix shape_harmonics(const PeriodicSchur& ps, const ComplexVector& y0, Cplx eta0, double period, int W) {
  const int p = static_cast<int>(ps.T.size());
  const Eigen::Index nx = y0.size();
  const Cplx step_scale = std::exp(-eta0 * (period / p));
  Vector yr = y0.real(), yi = y0.imag();
  ComplexMatrix samples(p, nx);  // column i: state i at the p step azimuths
  for (int m = 0; m < p; ++m) {
    if (m > 0) {
      const Matrix& T = ps.T[static_cast<size_t>(p - m)];
      const Vector r = T * yr, i = T * yi;
      yr = step_scale.real() * r - step_scale.imag() * i;
      yi = step_scale.real() * i + step_scale.imag() * r;
    }
    const Matrix& Z = ps.Z[static_cast<size_t>(m == 0 ? 0 : p - m)];
    samples.row(m).real() = (Z * yr).transpose();
    samples.row(m).imag() = (Z * yi).transpose();
  }
  Eigen::FFT<double> fft;
  std::vector<Cplx> spectrum(static_cast<size_t>(p));
  ComplexMatrix c(nx, 2 * W + 1);
  for (Eigen::Index i = 0; i < nx; ++i) {
    fft.fwd(spectrum.data(), samples.col(i).data(), p);
    for (int n = -W; n <= W; ++n) c(i, n + W) = spectrum[static_cast<size_t>((n + p) % p)] / static_cast<double>(p);
  }
  return c;
}

// Builds a mode from its harmonics (columns -W..W) and principal harmonic n*.
FloquetMode make_mode(const ProductEigenvalue& e, const ComplexMatrix& c, int best, int H, int W, double omega) {
  FloquetMode mode;
  const double period = kTwoPi / omega;
  mode.log_multiplier = e.log_value;
  mode.multiplier = std::exp(e.log_value);
  mode.harmonic = best;
  mode.exponent = e.log_value / period + Cplx(0.0, best * omega);
  const int nx = static_cast<int>(c.rows());
  mode.shape_harmonics = ComplexMatrix::Zero(nx, 2 * H + 1);
  std::vector<double> norms(static_cast<size_t>(2 * H + 1), 0.0);
  double total = 0.0;
  for (int k = -H; k <= H; ++k) {
    const int n = k + best;
    if (n < -W || n > W) continue;
    mode.shape_harmonics.col(k + H) = c.col(n + W);
    norms[static_cast<size_t>(k + H)] = c.col(n + W).norm();
    total += norms[static_cast<size_t>(k + H)];
  }
  mode.participation.resize(norms.size());
  for (size_t i = 0; i < norms.size(); ++i) mode.participation[i] = total > 0.0 ? norms[i] / total : 0.0;
  const double s = mode.shape_harmonics.rowwise().sum().norm();
  if (s > 0.0) mode.shape_harmonics /= s;
  mode.frequency_hz = natural_frequency_hz(mode.exponent);
  mode.damping = damping_ratio(mode.exponent);
  return mode;
}

// Harmonic of largest norm among -H..H (ties, within round-off, to the lower harmonic).
int principal_harmonic(const ComplexMatrix& c, int H, int W) {
  int best = 0;
  double best_norm = -1.0;
  for (int n = -H; n <= H; ++n) {
    const double v = c.col(n + W).norm();
    const bool larger = v > best_norm * (1.0 + 1e-9);
    const bool tie_lower = v >= best_norm * (1.0 - 1e-9) && std::abs(n) < std::abs(best);
    if (larger || tie_lower) {
      best = n;
      best_norm = std::max(best_norm, v);
    }
  }
  return best;
}

// A cluster of k equal multipliers (modes whose exponents differ by multiples of j Omega, or
// repeat): any combination of its eigenvectors is an eigenvector of the monodromy. The Floquet
// modes are the combinations with the purest harmonic content: greedily, the combination a
// maximizing ||C_n a||^2 / sum_m ||C_m a||^2 over harmonics n (a generalized Hermitian
// eigenproblem), then the same in the complement of the chosen ones.
std::vector<std::pair<ComplexMatrix, int>> separate_cluster(const std::vector<ComplexMatrix>& basis, int H, int W) {
  const int k = static_cast<int>(basis.size());
  const int nx = static_cast<int>(basis[0].rows());
  std::vector<ComplexMatrix> Cn;  // per harmonic: nx x k
  for (int n = -W; n <= W; ++n) {
    ComplexMatrix m(nx, k);
    for (int i = 0; i < k; ++i) m.col(i) = basis[static_cast<size_t>(i)].col(n + W);
    Cn.push_back(std::move(m));
  }
  ComplexMatrix G = ComplexMatrix::Zero(k, k);
  for (const auto& m : Cn) G += m.adjoint() * m;
  const double gscale = std::max(G.cwiseAbs().maxCoeff(), 1e-300);
  ComplexMatrix V = ComplexMatrix::Identity(k, k);  // current search space (coefficients)
  std::vector<std::pair<ComplexMatrix, int>> out;
  for (int r = 0; r < k; ++r) {
    const ComplexMatrix Gv = V.adjoint() * G * V + 1e-13 * gscale * ComplexMatrix::Identity(V.cols(), V.cols());
    double best_sigma = -1.0;
    int best_n = 0;
    ComplexVector best_a;
    for (int n = -H; n <= H; ++n) {
      const ComplexMatrix& m = Cn[static_cast<size_t>(n + W)];
      const ComplexMatrix Gn = V.adjoint() * (m.adjoint() * m) * V;
      Eigen::GeneralizedSelfAdjointEigenSolver<ComplexMatrix> ges(Gn, Gv);
      const Eigen::Index top = ges.eigenvalues().size() - 1;
      const double sigma = ges.eigenvalues()(top);
      const bool larger = sigma > best_sigma * (1.0 + 1e-9);
      const bool tie_lower = sigma >= best_sigma * (1.0 - 1e-9) && std::abs(n) < std::abs(best_n);
      if (larger || tie_lower) {
        best_sigma = std::max(best_sigma, sigma);
        best_n = n;
        best_a = V * ges.eigenvectors().col(top);
      }
    }
    ComplexMatrix c = ComplexMatrix::Zero(nx, 2 * W + 1);
    for (int n = -W; n <= W; ++n) c.col(n + W) = Cn[static_cast<size_t>(n + W)] * best_a;
    out.emplace_back(std::move(c), best_n);
    if (r + 1 == k) break;
    // Next search space: the G-orthogonal complement of the chosen combination within V.
    const ComplexVector ga = G * best_a;
    const Cplx norm = best_a.dot(ga);
    ComplexMatrix W2 = V - best_a * (ga.adjoint() * V) / norm;
    Eigen::JacobiSVD<ComplexMatrix> svd(W2, Eigen::ComputeThinU);
    V = svd.matrixU().leftCols(V.cols() - 1);
  }
  return out;
}

}  // namespace

FloquetResult floquet(const AzimuthFunction& A, int n, double omega, const FloquetOptions& options) {
  FloquetResult r;
  r.rotor_speed = omega;
  r.period = kTwoPi / omega;
  r.steps = options.transition.steps;
  if (n == 0) return r;
  // Harmonics examined: at least those that can carry the fastest frequency of A(0) (an
  // estimate: |Im lambda(A(0))| / Omega plus a margin), limited by the number of steps.
  double fastest = 0.0;
  const Eigen::EigenSolver<Matrix> es0(A(0.0), false);
  for (Eigen::Index i = 0; i < es0.eigenvalues().size(); ++i)
    fastest = std::max(fastest, std::abs(es0.eigenvalues()(i)));
  const int needed = static_cast<int>(std::ceil(std::min(fastest / omega, 1e6))) + 3;
  r.max_harmonic = std::max(0, std::min(std::max(options.max_harmonic, needed), (r.steps - 1) / 2));
  const std::vector<Matrix> steps = step_transition_matrices(A, n, omega, options.transition);
  // Product Phi_{p-1} ... Phi_0 = A_1 A_2 ... A_p with A_j = Phi_{p-j}.
  std::vector<Matrix> factors(steps.rbegin(), steps.rend());
  const PeriodicSchur ps = periodic_schur(factors);
  Matrix M = ps.T[0];
  for (size_t j = 1; j < ps.T.size(); ++j) M = M * ps.T[j];
  const std::vector<Block> blocks = blocks_of(ps);
  const int p = static_cast<int>(ps.T.size());
  const int H = r.max_harmonic;
  const int W = std::max(0, std::min(2 * H, (p - 1) / 2));
  // Clusters of equal multipliers (log values within 1e-8).
  const size_t ne = ps.eigenvalues.size();
  std::vector<bool> done(ne, false);
  for (size_t i = 0; i < ne; ++i) {
    if (done[i]) continue;
    std::vector<size_t> cluster = {i};
    for (size_t j = i + 1; j < ne; ++j)
      if (!done[j] && std::abs(ps.eigenvalues[j].log_value - ps.eigenvalues[i].log_value) < 1e-8) cluster.push_back(j);
    std::vector<ComplexMatrix> basis;
    for (size_t j : cluster) {
      done[j] = true;
      const ProductEigenvalue& e = ps.eigenvalues[j];
      const ComplexVector y = schur_eigenvector(M, blocks, e, std::exp(e.log_value));
      basis.push_back(shape_harmonics(ps, y, e.log_value / r.period, r.period, W));
    }
    if (!options.resolve_frequency) {
      for (size_t q = 0; q < cluster.size(); ++q)
        r.modes.push_back(make_mode(ps.eigenvalues[cluster[q]], basis[q], 0, H, W, omega));
    } else if (cluster.size() == 1) {
      r.modes.push_back(make_mode(ps.eigenvalues[i], basis[0], principal_harmonic(basis[0], H, W), H, W, omega));
    } else {
      const auto parts = separate_cluster(basis, H, W);
      for (size_t q = 0; q < cluster.size(); ++q)
        r.modes.push_back(make_mode(ps.eigenvalues[cluster[q]], parts[q].first, parts[q].second, H, W, omega));
    }
  }
  // The steps are finite (step_transition_matrices checks them), but their product and the
  // shapes overflow for a badly scaled model (|eta| T > 709): no rows of NaN modes.
  for (size_t k = 0; k < r.modes.size(); ++k) {
    const std::string step = "Floquet analysis: mode " + std::to_string(k + 1);
    require_finite_result(r.modes[k].exponent, step, "characteristic exponent");
    require_finite_result(r.modes[k].shape_harmonics, step, "shape harmonics");
    for (double v : r.modes[k].participation)
      require_finite_result(v, step, "harmonic participation");
  }
  std::sort(r.modes.begin(), r.modes.end(), [](const FloquetMode& a, const FloquetMode& b) {
    if (a.frequency_hz != b.frequency_hz) return a.frequency_hz < b.frequency_hz;
    return a.exponent.imag() > b.exponent.imag();
  });
  return r;
}

FloquetResult floquet(const PeriodicStateSpace& model, const FloquetOptions& options) {
  const PeriodicInterpolation interp(model);
  return floquet([&](double psi) { return interp.A(psi); }, model.reference().num_states(),
                 model.rotor_speed(), options);
}

ComplexVector periodic_mode_shape(const FloquetMode& mode, double psi) {
  const int H = static_cast<int>(mode.shape_harmonics.cols() - 1) / 2;
  ComplexVector v = ComplexVector::Zero(mode.shape_harmonics.rows());
  for (int n = -H; n <= H; ++n) v += mode.shape_harmonics.col(n + H) * std::exp(Cplx(0.0, n * psi));
  return v;
}

std::vector<std::complex<double>> naive_multipliers(const std::vector<Matrix>& steps) {
  if (steps.empty()) return {};
  Matrix phi = steps.front();
  for (size_t k = 1; k < steps.size(); ++k) phi = steps[k] * phi;
  const Eigen::EigenSolver<Matrix> es(phi, false);
  std::vector<std::complex<double>> out(es.eigenvalues().data(), es.eigenvalues().data() + es.eigenvalues().size());
  return out;
}

}  // namespace ase
