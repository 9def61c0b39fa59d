// Roger and minimum-state least-squares fits (the equations are in docs/aero.md, "Methods").
#include <cmath>
#include <complex>

#include "asekit/aero/detail/constrained_lsq.hpp"
#include "asekit/aero/rational_fit.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/finite_result.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {
namespace {

using detail::constrained_least_squares;

// The columns of one table fitted together (motion or gust columns).
struct Block {
  std::vector<double> k;
  std::vector<ComplexMatrix> q;  // per k: rows x cols
  Matrix w_element;              // rows x cols
  std::vector<double> w_freq;    // per k
  Eigen::Index rows() const { return q.front().rows(); }
  Eigen::Index cols() const { return q.front().cols(); }
};

struct Constraints {
  bool zero = true;  // real part exact at the first k (k = 0 when tabulated)
  int exact = -1;    // index of the extra exact k, or -1
  bool use_a1 = true;
  bool use_a2 = true;
  // Powers of p in the polynomial part: 0, then 1 and 2 when used.
  std::vector<int> powers() const {
    std::vector<int> pw{0};
    if (use_a1) pw.push_back(1);
    if (use_a2) pw.push_back(2);
    return pw;
  }
};

struct BlockFit {
  Matrix A0, A1, A2;
  std::vector<Matrix> lag_matrices;  // Roger
  Matrix D, E;                       // minimum state
};

int num_poly(const Constraints& c) { return static_cast<int>(c.powers().size()); }

// Real and imaginary rows of the polynomial basis [1, p, p^2] (the powers used) at p = i k.
void poly_rows(double k, const Constraints& c, Eigen::Ref<Eigen::MatrixXd> re,
               Eigen::Ref<Eigen::MatrixXd> im) {
  const auto pw = c.powers();
  for (std::size_t n = 0; n < pw.size(); ++n) {
    const auto col = static_cast<Eigen::Index>(n);
    re(0, col) = pw[n] == 0 ? 1.0 : (pw[n] == 2 ? -k * k : 0.0);
    im(0, col) = pw[n] == 1 ? k : 0.0;
  }
}

// Stores the polynomial coefficients x[off..] of element (i, j).
void store_poly(const Constraints& c, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Index off,
                Eigen::Index i, Eigen::Index j, Matrix& A0, Matrix& A1, Matrix& A2) {
  const auto pw = c.powers();
  for (std::size_t n = 0; n < pw.size(); ++n) {
    Matrix& a = pw[n] == 0 ? A0 : (pw[n] == 1 ? A1 : A2);
    a(i, j) = x(off + static_cast<Eigen::Index>(n));
  }
}

// p / (p + b) at p = i k.
std::complex<double> lag_term(double k, double b) {
  const std::complex<double> p{0.0, k};
  return p / (p + b);
}

std::vector<int> constraint_points(const Constraints& c) {
  std::vector<int> pts;
  if (c.zero) pts.push_back(0);
  if (c.exact >= 0) pts.push_back(c.exact);
  return pts;
}

[[noreturn]] void singular(const Block& b, int unknowns, std::size_t lags, const Constraints& c,
                           const char* method) {
  throw InputError(std::string(method) + " fit is singular: " + std::to_string(unknowns) +
                   " unknowns (A0" + (c.use_a1 ? ", A1" : "") + (c.use_a2 ? ", A2" : "") + " and " +
                   std::to_string(lags) + " lag terms) from " + std::to_string(b.k.size()) +
                   " reduced frequencies; expected at least " + std::to_string((unknowns + 2) / 2) +
                   " distinct k (k = 0 counts once) and distinct lag roots; add reduced "
                   "frequencies or use fewer lags");
}

BlockFit roger_block(const Block& b, const std::vector<double>& lags, const Constraints& c) {
  const int np = num_poly(c), nl = static_cast<int>(lags.size()), n = np + nl;
  const int nk = static_cast<int>(b.k.size());
  const Eigen::Index R = b.rows(), C = b.cols();
  Matrix A = Matrix::Zero(2 * nk, n), Y(2 * nk, R * C);
  for (int l = 0; l < nk; ++l) {
    const double w = b.w_freq[static_cast<std::size_t>(l)], kk = b.k[static_cast<std::size_t>(l)];
    poly_rows(kk, c, A.block(2 * l, 0, 1, np), A.block(2 * l + 1, 0, 1, np));
    for (int m = 0; m < nl; ++m) {
      const auto t = lag_term(kk, lags[static_cast<std::size_t>(m)]);
      A(2 * l, np + m) = t.real();
      A(2 * l + 1, np + m) = t.imag();
    }
    for (Eigen::Index j = 0; j < C; ++j)
      for (Eigen::Index i = 0; i < R; ++i) {
        const auto q = b.q[static_cast<std::size_t>(l)](i, j);
        Y(2 * l, j * R + i) = q.real();
        Y(2 * l + 1, j * R + i) = q.imag();
      }
    A.middleRows(2 * l, 2) *= w;
    Y.middleRows(2 * l, 2) *= w;
  }
  // Constraint rows are the unweighted equations at the constrained points.
  std::vector<Eigen::Index> crow;
  for (int pnt : constraint_points(c)) {
    crow.push_back(2 * pnt);
    if (b.k[static_cast<std::size_t>(pnt)] > 0.0 && pnt == c.exact) crow.push_back(2 * pnt + 1);
  }
  Matrix Cm(static_cast<Eigen::Index>(crow.size()), n), Dc(Cm.rows(), R * C);
  for (std::size_t r = 0; r < crow.size(); ++r) {
    const int l = static_cast<int>(crow[r] / 2);
    const double w = b.w_freq[static_cast<std::size_t>(l)];
    Cm.row(static_cast<Eigen::Index>(r)) = A.row(crow[r]) / w;
    Dc.row(static_cast<Eigen::Index>(r)) = Y.row(crow[r]) / w;
  }
  const auto x = constrained_least_squares(A, Y, Cm, Dc);
  if (!x) singular(b, n, lags.size(), c, "Roger");
  BlockFit f;
  f.A0 = Matrix::Zero(R, C);
  f.A1 = Matrix::Zero(R, C);
  f.A2 = Matrix::Zero(R, C);
  f.lag_matrices.assign(lags.size(), Matrix::Zero(R, C));
  for (Eigen::Index j = 0; j < C; ++j)
    for (Eigen::Index i = 0; i < R; ++i) {
      const Eigen::VectorXd col = (*x).col(j * R + i);
      store_poly(c, col, 0, i, j, f.A0, f.A1, f.A2);
      for (int m = 0; m < nl; ++m) f.lag_matrices[static_cast<std::size_t>(m)](i, j) = col(np + m);
    }
  return f;
}

double block_error(const Block& b, const BlockFit& f, const std::vector<double>& lags,
                   bool minstate) {
  double J = 0.0;
  for (std::size_t l = 0; l < b.k.size(); ++l) {
    const std::complex<double> p{0.0, b.k[l]};
    ComplexMatrix q = f.A0.cast<std::complex<double>>() + p * f.A1.cast<std::complex<double>>() +
                      (p * p) * f.A2.cast<std::complex<double>>();
    for (std::size_t m = 0; m < lags.size(); ++m) {
      const Matrix lm = minstate ? Matrix(f.D.col(static_cast<Eigen::Index>(m)) *
                                          f.E.row(static_cast<Eigen::Index>(m)))
                                 : f.lag_matrices[m];
      q += (p / (p + lags[m])) * lm.cast<std::complex<double>>();
    }
    J += b.w_freq[l] * b.w_freq[l] *
         ((q - b.q[l]).cwiseAbs2().cwiseProduct(b.w_element.cwiseAbs2())).sum();
  }
  return J;
}

// One half-step of Karpel's alternating least squares. With `fixed` the lag-side factor held
// (E when solving D row by row, D^T when solving E column by column), solves for each line
// (a row of Q, or a column of Q when transposed) the polynomial coefficients of its elements and
// its own factor. Returns false on a singular solve.
bool alternate(const Block& b, const std::vector<double>& lags, const Constraints& c, bool solve_e,
               BlockFit& f) {
  const int np = num_poly(c), na = static_cast<int>(lags.size());
  const int nk = static_cast<int>(b.k.size());
  const Eigen::Index lines = solve_e ? b.cols() : b.rows();
  const Eigen::Index others = solve_e ? b.rows() : b.cols();
  const Matrix& fixed_factor = solve_e ? f.D : f.E;  // D: rows x na; E: na x cols
  const auto pts = constraint_points(c);
  for (Eigen::Index line = 0; line < lines; ++line) {
    const Eigen::Index n = others * np + na;
    Matrix A = Matrix::Zero(others * 2 * nk, n);
    Vector y(others * 2 * nk);
    Matrix Cm = Matrix::Zero(0, n);
    Vector dc(0);
    std::vector<std::pair<Matrix, Vector>> cons;
    for (Eigen::Index o = 0; o < others; ++o) {
      const Eigen::Index i = solve_e ? o : line, j = solve_e ? line : o;
      for (int l = 0; l < nk; ++l) {
        const auto ls = static_cast<std::size_t>(l);
        const double kk = b.k[ls];
        Matrix rows = Matrix::Zero(2, n);
        poly_rows(kk, c, rows.block(0, o * np, 1, np), rows.block(1, o * np, 1, np));
        for (int m = 0; m < na; ++m) {
          const auto t = lag_term(kk, lags[static_cast<std::size_t>(m)]);
          const double g = solve_e ? fixed_factor(i, m) : fixed_factor(m, j);
          rows(0, others * np + m) = t.real() * g;
          rows(1, others * np + m) = t.imag() * g;
        }
        const auto q = b.q[ls](i, j);
        const double w = b.w_freq[ls] * b.w_element(i, j);
        const Eigen::Index r0 = (o * nk + l) * 2;
        A.middleRows(r0, 2) = w * rows;
        y(r0) = w * q.real();
        y(r0 + 1) = w * q.imag();
        for (int pnt : pts) {
          if (pnt != l) continue;
          const bool both = pnt == c.exact && kk > 0.0;
          const Eigen::Index add = both ? 2 : 1;
          Cm.conservativeResize(Cm.rows() + add, Eigen::NoChange);
          dc.conservativeResize(dc.size() + add);
          Cm.bottomRows(add) = rows.topRows(add);
          dc(dc.size() - add) = q.real();
          if (both) dc(dc.size() - 1) = q.imag();
        }
      }
    }
    const auto x = constrained_least_squares(A, y, Cm, dc);
    if (!x) return false;
    for (Eigen::Index o = 0; o < others; ++o) {
      const Eigen::Index i = solve_e ? o : line, j = solve_e ? line : o;
      store_poly(c, *x, o * np, i, j, f.A0, f.A1, f.A2);
    }
    for (int m = 0; m < na; ++m) {
      if (solve_e)
        f.E(m, line) = (*x)(others * np + m);
      else
        f.D(line, m) = (*x)(others * np + m);
    }
  }
  return true;
}

// Karpel's alternation with the polynomial coefficients eliminated in closed form. Every
// element shares the polynomial basis P and the lag basis L (columns p/(p + b_m) at p = i k),
// so with a = Cp^+ (c - Lc g) + Np z (constraints Cp a + Lc g = c, g = D_i o E_j the lag
// coefficients of the element) the optimal z leaves the projected residual
//   Pi W [(L - P Cp^+ Lc) g - (y - P Cp^+ c)] = M g - r_ij,  Pi = I - Pn Pn^+, Pn = W P Np,
// and each half-step is a least-squares problem with only n_a unknowns. Returns false when the
// polynomial constraints are dependent (the caller then uses the general alternation).
bool minstate_projected(const Block& b, const std::vector<double>& lags, const Constraints& c,
                        const FitOptions& o, BlockFit& f) {
  const int np = num_poly(c), na = static_cast<int>(lags.size());
  const int nk = static_cast<int>(b.k.size());
  const Eigen::Index R = b.rows(), C = b.cols(), nr = 2 * nk;
  Matrix P = Matrix::Zero(nr, np), L(nr, na);
  Vector w(nr);
  for (int l = 0; l < nk; ++l) {
    const auto ls = static_cast<std::size_t>(l);
    poly_rows(b.k[ls], c, P.block(2 * l, 0, 1, np), P.block(2 * l + 1, 0, 1, np));
    for (int m = 0; m < na; ++m) {
      const auto t = lag_term(b.k[ls], lags[static_cast<std::size_t>(m)]);
      L(2 * l, m) = t.real();
      L(2 * l + 1, m) = t.imag();
    }
    w(2 * l) = w(2 * l + 1) = b.w_freq[ls];
  }
  std::vector<Eigen::Index> crow;
  for (int pnt : constraint_points(c)) {
    crow.push_back(2 * pnt);
    if (b.k[static_cast<std::size_t>(pnt)] > 0.0 && pnt == c.exact) crow.push_back(2 * pnt + 1);
  }
  const auto ncons = static_cast<Eigen::Index>(crow.size());
  Matrix Cp(ncons, np), Lc(ncons, na);
  for (Eigen::Index r = 0; r < ncons; ++r) {
    Cp.row(r) = P.row(crow[static_cast<std::size_t>(r)]);
    Lc.row(r) = L.row(crow[static_cast<std::size_t>(r)]);
  }
  Matrix Cpp = Matrix::Zero(np, ncons), Np = Matrix::Identity(np, np);
  if (ncons > 0) {
    Eigen::ColPivHouseholderQR<Matrix> qc(Cp.transpose());
    if (qc.rank() < ncons || ncons > np) return false;
    Cpp = Cp.completeOrthogonalDecomposition().pseudoInverse();
    const Matrix Q = qc.householderQ();
    Np = Q.rightCols(np - ncons);
  }
  const Matrix Pn = w.asDiagonal() * P * Np;
  Matrix Q1(nr, 0), Pn_pinv(0, nr);
  if (Pn.cols() > 0) {
    const Eigen::HouseholderQR<Matrix> qp(Pn);
    Q1 = Matrix(qp.householderQ()).leftCols(Pn.cols());
    Pn_pinv = Pn.completeOrthogonalDecomposition().pseudoInverse();
  }
  auto project = [&](const Matrix& x) { return Matrix(x - Q1 * (Q1.transpose() * x)); };
  const Matrix M = project(w.asDiagonal() * (L - P * Cpp * Lc));
  // Data of every element, column-major (i + R j).
  Matrix Y(nr, R * C), r(nr, R * C), Cv(ncons, R * C);
  for (Eigen::Index j = 0; j < C; ++j)
    for (Eigen::Index i = 0; i < R; ++i)
      for (int l = 0; l < nk; ++l) {
        const auto q = b.q[static_cast<std::size_t>(l)](i, j);
        Y(2 * l, i + R * j) = q.real();
        Y(2 * l + 1, i + R * j) = q.imag();
      }
  for (Eigen::Index k = 0; k < ncons; ++k) Cv.row(k) = Y.row(crow[static_cast<std::size_t>(k)]);
  r = project(w.asDiagonal() * (Y - P * Cpp * Cv));
  auto error = [&]() {
    double J = 0.0;
    for (Eigen::Index j = 0; j < C; ++j)
      for (Eigen::Index i = 0; i < R; ++i) {
        const Vector g = f.D.row(i).transpose().cwiseProduct(f.E.col(j));
        J += b.w_element(i, j) * b.w_element(i, j) * (M * g - r.col(i + R * j)).squaredNorm();
      }
    return J;
  };
  // One half-step: for each line (row i when solving D, column j when solving E) stack the
  // elements of the line, w_ij M diag(fixed factor), and solve for the line's factor.
  auto half_step = [&](bool solve_e) {
    const Eigen::Index lines = solve_e ? C : R, others = solve_e ? R : C;
    for (Eigen::Index line = 0; line < lines; ++line) {
      Matrix A(others * nr, na);
      Vector y(others * nr);
      for (Eigen::Index o2 = 0; o2 < others; ++o2) {
        const Eigen::Index i = solve_e ? o2 : line, j = solve_e ? line : o2;
        const Vector fixed = solve_e ? Vector(f.D.row(i).transpose()) : Vector(f.E.col(j));
        const double we = b.w_element(i, j);
        A.middleRows(o2 * nr, nr) = we * (M * fixed.asDiagonal());
        y.segment(o2 * nr, nr) = we * r.col(i + R * j);
      }
      const Vector x = A.completeOrthogonalDecomposition().solve(y);
      if (solve_e)
        f.E.col(line) = x;
      else
        f.D.row(line) = x.transpose();
    }
  };
  double J = error();
  for (int it = 0; it < o.max_iterations; ++it) {
    half_step(false);
    half_step(true);
    for (Eigen::Index m = 0; m < na; ++m) {
      const double dn = f.D.col(m).norm(), en = f.E.row(m).norm();
      if (dn > 0.0 && en > 0.0) {
        const double sc = std::sqrt(en / dn);
        f.D.col(m) *= sc;
        f.E.row(m) /= sc;
      }
    }
    const double Jn = error();
    const bool done = std::abs(J - Jn) <= o.tolerance * std::max(J, 1e-300);
    J = Jn;
    if (done) break;
  }
  // Recover the polynomial coefficients of every element at the final D, E.
  for (Eigen::Index j = 0; j < C; ++j)
    for (Eigen::Index i = 0; i < R; ++i) {
      const Vector g = f.D.row(i).transpose().cwiseProduct(f.E.col(j));
      const Vector a_p = Cpp * (Cv.col(i + R * j) - Lc * g);
      const Vector z = Pn_pinv * (w.asDiagonal() * (Y.col(i + R * j) - P * a_p - L * g));
      const Vector a = a_p + Np * z;
      store_poly(c, a, 0, i, j, f.A0, f.A1, f.A2);
    }
  return true;
}

BlockFit minstate_block(const Block& b, const std::vector<double>& lags, const Constraints& c,
                        const FitOptions& o) {
  // Start from a Roger fit with the same roots: the dominant singular pair of each Roger lag
  // matrix gives a column of D and a row of E.
  const BlockFit roger = roger_block(b, lags, c);
  BlockFit f = roger;
  const auto na = static_cast<Eigen::Index>(lags.size());
  f.D = Matrix::Zero(b.rows(), na);
  f.E = Matrix::Zero(na, b.cols());
  for (Eigen::Index m = 0; m < na; ++m) {
    Eigen::JacobiSVD<Matrix> svd(roger.lag_matrices[static_cast<std::size_t>(m)],
                                 Eigen::ComputeThinU | Eigen::ComputeThinV);
    const double s = svd.singularValues()(0);
    if (s > 0.0) {
      f.D.col(m) = std::sqrt(s) * svd.matrixU().col(0);
      f.E.row(m) = std::sqrt(s) * svd.matrixV().col(0).transpose();
    } else {
      f.D.col(m).setOnes();
      f.E.row(m).setOnes();
    }
  }
  f.lag_matrices.clear();
  if (minstate_projected(b, lags, c, o, f)) return f;
  double J = block_error(b, f, lags, true);
  for (int it = 0; it < o.max_iterations; ++it) {
    if (!alternate(b, lags, c, false, f) || !alternate(b, lags, c, true, f))
      singular(b, static_cast<int>(b.cols() * num_poly(c) + na), lags.size(), c, "minimum-state");
    // Balance D and E (the product is what matters) so neither drifts to extreme scales.
    for (Eigen::Index m = 0; m < na; ++m) {
      const double dn = f.D.col(m).norm(), en = f.E.row(m).norm();
      if (dn > 0.0 && en > 0.0) {
        const double s = std::sqrt(en / dn);
        f.D.col(m) *= s;
        f.E.row(m) /= s;
      }
    }
    const double Jn = block_error(b, f, lags, true);
    const bool done = std::abs(J - Jn) <= o.tolerance * std::max(J, 1e-300);
    J = Jn;
    if (done) break;
  }
  return f;
}

void check_lags(const std::vector<double>& lags, const char* what) {
  for (double b : lags)
    if (!(b > 0.0) || !std::isfinite(b))
      throw InputError(std::string(what) + " root " + format_double(b) +
                       ", expected a lag root > 0 (a pole at p = -b in the stable half plane)");
}

Block make_block(const GafTable& t, int col0, int ncols, const Matrix& w_el,
                 const std::vector<double>& w_freq) {
  Block b;
  b.k = t.k;
  for (int l = 0; l < t.num_k(); ++l) b.q.push_back(t.all_columns(l).middleCols(col0, ncols));
  b.w_element = w_el.middleCols(col0, ncols);
  b.w_freq = w_freq;
  return b;
}

struct Prepared {
  Matrix w_el;
  std::vector<double> w_freq, lags, gust_lags;
  Constraints cons;
};

Prepared prepare(const GafTable& t, const FitOptions& o) {
  Prepared p;
  const double k_max = t.k.back();
  p.lags = o.lags.empty() ? lag_roots_by_rule(o.lag_rule, o.num_lags, k_max) : o.lags;
  p.gust_lags = o.gust_lags;
  check_lags(p.lags, "lag");
  check_lags(p.gust_lags, "gust lag");
  p.cons.zero = o.exact_at_zero;
  p.cons.use_a1 = o.use_a1;
  p.cons.use_a2 = o.use_a2;
  if (o.exact_at_k > 0.0) {
    for (int l = 0; l < t.num_k(); ++l)
      if (std::abs(t.k[static_cast<std::size_t>(l)] - o.exact_at_k) <=
          1e-9 * std::max(1.0, o.exact_at_k))
        p.cons.exact = l;
    if (p.cons.exact < 0)
      throw InputError("exact-at k = " + format_double(o.exact_at_k) +
                       " is not a tabulated reduced frequency (the table has " +
                       std::to_string(t.num_k()) + " k from " + format_double(t.k.front()) +
                       " to " + format_double(k_max) + ")");
    // The lowest k constrained twice would make the constraints dependent.
    if (p.cons.exact == 0 && p.cons.zero) {
      if (t.k.front() == 0.0)
        p.cons.exact = -1;
      else
        p.cons.zero = false;
    }
  }
  const int nc = t.num_columns(), nm = t.num_modes();
  p.w_el = Matrix::Ones(nm, nc);
  if (o.normalize_elements) {
    double overall = 0.0;
    Matrix mx = Matrix::Zero(nm, nc);
    for (int l = 0; l < t.num_k(); ++l) mx = mx.cwiseMax(t.all_columns(l).cwiseAbs());
    overall = mx.maxCoeff();
    const double floor = std::max(o.normalization_floor, 0.0) * overall;
    for (int j = 0; j < nc; ++j)
      for (int i = 0; i < nm; ++i) {
        const double m = std::max(mx(i, j), floor);
        p.w_el(i, j) = m > 0.0 ? 1.0 / m : 1.0;
      }
  }
  if (o.element_weights.size() > 0) {
    if (o.element_weights.rows() != nm || o.element_weights.cols() != nc)
      throw InputError("element weights are " + std::to_string(o.element_weights.rows()) + " x " +
                       std::to_string(o.element_weights.cols()) + ", expected modes x columns " +
                       std::to_string(nm) + " x " + std::to_string(nc));
    p.w_el = p.w_el.cwiseProduct(o.element_weights);
  }
  p.w_freq =
      o.frequency_weights.empty() ? std::vector<double>(t.k.size(), 1.0) : o.frequency_weights;
  if (p.w_freq.size() != t.k.size())
    throw InputError("frequency weights: found " + std::to_string(p.w_freq.size()) +
                     " values, expected one per tabulated k (" + std::to_string(t.k.size()) + ")");
  for (double w : p.w_freq)
    if (!(w >= 0.0) || !std::isfinite(w))
      throw InputError("frequency weight " + format_double(w) + ", expected a finite weight >= 0");
  return p;
}

void place(Matrix& dst, const Matrix& src, int col0) { dst.middleCols(col0, src.cols()) = src; }

}  // namespace

RationalFit fit_rational(const GafTable& t, const FitOptions& o) {
  const Prepared p = prepare(t, o);
  RationalFit f;
  f.method = o.method;
  f.mach = t.mach;
  f.semichord = t.semichord();
  f.mode_names = t.mode_names;
  f.control_names = t.control_names;
  f.gust_names = t.gust_names;
  const int nm = t.num_modes(), nmc = nm + t.num_controls(), ng = t.num_gusts(), nc = nmc + ng;
  f.A0 = f.A1 = f.A2 = Matrix::Zero(nm, nc);
  const std::vector<double> glags = p.gust_lags.empty() ? p.lags : p.gust_lags;
  if (o.method == FitMethod::roger) {
    const BlockFit m = roger_block(make_block(t, 0, nmc, p.w_el, p.w_freq), p.lags, p.cons);
    place(f.A0, m.A0, 0), place(f.A1, m.A1, 0), place(f.A2, m.A2, 0);
    f.lags = p.lags;
    f.lag_matrices = m.lag_matrices;
    if (ng > 0) {
      const BlockFit g = roger_block(make_block(t, nmc, ng, p.w_el, p.w_freq), glags, p.cons);
      place(f.A0, g.A0, nmc), place(f.A1, g.A1, nmc), place(f.A2, g.A2, nmc);
      f.gust_lags = glags;
      f.gust_lag_matrices = g.lag_matrices;
    }
  } else if (ng == 0 || p.gust_lags.empty()) {
    const BlockFit m = minstate_block(make_block(t, 0, nc, p.w_el, p.w_freq), p.lags, p.cons, o);
    f.A0 = m.A0, f.A1 = m.A1, f.A2 = m.A2, f.D = m.D, f.E = m.E;
    f.lags = p.lags;
  } else {
    // Separate gust lags: two minimum-state blocks, E block-diagonal over [motion | gust].
    const BlockFit m = minstate_block(make_block(t, 0, nmc, p.w_el, p.w_freq), p.lags, p.cons, o);
    const BlockFit g = minstate_block(make_block(t, nmc, ng, p.w_el, p.w_freq), glags, p.cons, o);
    place(f.A0, m.A0, 0), place(f.A1, m.A1, 0), place(f.A2, m.A2, 0);
    place(f.A0, g.A0, nmc), place(f.A1, g.A1, nmc), place(f.A2, g.A2, nmc);
    const auto na = static_cast<Eigen::Index>(p.lags.size()),
               nga = static_cast<Eigen::Index>(glags.size());
    f.D = Matrix::Zero(nm, na + nga);
    f.D << m.D, g.D;
    f.E = Matrix::Zero(na + nga, nc);
    f.E.topLeftCorner(na, nmc) = m.E;
    f.E.bottomRightCorner(nga, ng) = g.E;
    f.lags = p.lags;
    f.lags.insert(f.lags.end(), glags.begin(), glags.end());
  }
  // An ill-conditioned least-squares problem (tabulated values near overflow, lags spanning
  // many decades) can give non-finite coefficients: a numerical failure of the fit, never NaN
  // in a fit file.
  const std::string step =
      "rational fit (" + to_string(o.method) + ", Mach " + format_double(t.mach) + ")";
  for (const auto& [m, name] :
       {std::pair{&f.A0, "A0"}, {&f.A1, "A1"}, {&f.A2, "A2"}, {&f.D, "D"}, {&f.E, "E"}})
    require_finite_result(*m, step, name);
  for (std::size_t l = 0; l < f.lag_matrices.size(); ++l)
    require_finite_result(f.lag_matrices[l], step, "lag matrix " + std::to_string(l + 1));
  for (std::size_t l = 0; l < f.gust_lag_matrices.size(); ++l)
    require_finite_result(f.gust_lag_matrices[l], step, "gust lag matrix " + std::to_string(l + 1));
  return f;
}

double weighted_fit_error(const GafTable& t, const RationalFit& f, const FitOptions& o) {
  const Prepared p = prepare(t, o);
  double J = 0.0;
  for (int l = 0; l < t.num_k(); ++l) {
    const auto ls = static_cast<std::size_t>(l);
    const ComplexMatrix e = f.at_k(t.k[ls]) - t.all_columns(l);
    J += p.w_freq[ls] * p.w_freq[ls] * e.cwiseAbs2().cwiseProduct(p.w_el.cwiseAbs2()).sum();
  }
  return J;
}

}  // namespace ase
