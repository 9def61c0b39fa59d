// Operating-point sweeps that follow a few branches by shift-and-invert (tracked_sweep.hpp).
#include "asekit/analysis/tracked_sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>

#include "asekit/analysis/assignment.hpp"
#include "asekit/analysis/detail/shift_invert.hpp"
#include "asekit/analysis/detail/sweep_values.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/finite_result.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/linalg/parallel_for.hpp"

namespace ase {
namespace {

using detail::cd;

double damping_of(cd z) { return z.real() == 0.0 ? 0.0 : -z.real() / std::abs(z); }

/// One followed branch: its column, and the column mirroring it (its conjugate), or -1.
struct Item {
  int column = -1, mirror = -1;
  cd value, previous;  ///< at the last and the one-before-last point
  double p = 0.0, p_previous = 0.0;
  ComplexVector vector;  ///< unit eigenvector at the last point
  int last_sign = 0;     ///< last sign of Re off the axis
  bool have_previous = false;
};

/// A tracked point: the eigenpair of every item.
struct ItemState {
  cd value;
  ComplexVector vector;
};

class Tracker {
 public:
  Tracker(const StateMatrixFunction& f, const std::vector<double>& params, const TrackOptions& o)
      : f_(f), params_(params), o_(o), threads_(thread_count(o.sweep.threads)) {}

  TrackedSweepResult run() {
    TrackedSweepResult out;
    const std::size_t total = params_.size();
    const std::size_t chunk = static_cast<std::size_t>(std::max(2 * threads_, 1));
    std::vector<Matrix> a(1);
    a[0] = evaluate(params_[0]);
    start(a[0], out);
    values_.assign(total, ComplexVector(static_cast<Eigen::Index>(out.branches.size())));
    record(0);
    for (std::size_t begin = 1; begin < total; begin += chunk) {
      const std::size_t end = std::min(total, begin + chunk);
      a.assign(end - begin, Matrix());
      parallel_for(end - begin, threads_,
                           [&](std::size_t i) { a[i] = evaluate(params_[begin + i]); });
      for (std::size_t i = begin; i < end; ++i) {
        advance(a[i - begin], params_[i], out);
        record(i);
      }
      run_searches();
      if (o_.sweep.progress) o_.sweep.progress(end, total);
    }
    if (total == 1 && o_.sweep.progress) o_.sweep.progress(1, 1);
    SweepResult& r = out.sweep;
    r.parameters = params_;
    r.refined.assign(total, 0);
    r.eigenvalues.resize(static_cast<Eigen::Index>(total),
                         static_cast<Eigen::Index>(out.branches.size()));
    for (std::size_t k = 0; k < total; ++k)
      r.eigenvalues.row(static_cast<Eigen::Index>(k)) = values_[k].transpose();
    std::stable_sort(found_.begin(), found_.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& [sequence, c] : found_) r.crossings.push_back(c);
    r.evaluations = evaluations_;
    out.factorizations = factorizations_;
    out.solves = solves_;
    return out;
  }

 private:
  Matrix evaluate(double p) {
    Matrix A = f_(p);
    if (A.rows() != A.cols())
      throw DimensionError("tracked sweep: A(" + std::to_string(p) + ") is " +
                           std::to_string(A.rows()) + "x" + std::to_string(A.cols()) +
                           ", expected square");
    if (n_ >= 0 && A.rows() != n_)
      throw DimensionError("tracked sweep: A(" + std::to_string(p) + ") has " +
                           std::to_string(A.rows()) + " states, the first point had " +
                           std::to_string(n_));
    require_finite_result(
        A, "tracked eigenvalue sweep: state matrix at parameter value " + format_double(p), "A");
    ++evaluations_;
    return A;
  }

  int sign(cd z) const {
    const double t = o_.sweep.axis_tolerance * std::max(1.0, std::abs(z));
    return z.real() < -t ? -1 : z.real() > t ? +1 : 0;
  }

  /// The first point: full decomposition, numbering as sweep_eigenvalues(), selection.
  void start(const Matrix& A, TrackedSweepResult& out) {
    n_ = A.rows();
    const EigenDecomposition d = eigen_decomposition(A, true);
    const Eigen::Index n = d.values.size();
    std::vector<int> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      const cd va = d.values(a), vb = d.values(b);
      const double ia = std::abs(va.imag()), ib = std::abs(vb.imag());
      if (ia != ib) return ia < ib;
      if ((va.imag() > 0) != (vb.imag() > 0)) return va.imag() > 0;
      return va.real() < vb.real();
    });
    auto value = [&](int branch) { return d.values(order[static_cast<std::size_t>(branch)]); };
    // The conjugate partner of a complex branch (numbered next to it: same |Im|).
    auto partner = [&](int b) {
      const cd z = value(b);
      for (const int c : {b - 1, b + 1})
        if (c >= 0 && c < n && z.imag() != 0.0 && value(c) == std::conj(z)) return c;
      return -1;
    };
    std::vector<int> chosen;
    if (!o_.branches.empty()) {
      for (const int b : o_.branches) {
        if (b < 0 || b >= n)
          throw InputError("tracked sweep: branch " + std::to_string(b + 1) + " does not exist (" +
                           std::to_string(n) + " branches, numbered from 1)");
        chosen.push_back(b);
      }
    } else {
      if (o_.least_damped < 1)
        throw InputError("tracked sweep: the number of branches to follow must be >= 1 (found " +
                         std::to_string(o_.least_damped) + ")");
      std::vector<int> modes;  // one member per mode: Im >= 0
      for (int b = 0; b < n; ++b)
        if (value(b).imag() >= 0.0) modes.push_back(b);
      std::stable_sort(modes.begin(), modes.end(),
                       [&](int a, int b) { return damping_of(value(a)) < damping_of(value(b)); });
      modes.resize(std::min<std::size_t>(modes.size(), static_cast<std::size_t>(o_.least_damped)));
      chosen = modes;
    }
    for (const int b : std::vector<int>(chosen))
      if (const int c = partner(b); c >= 0) chosen.push_back(c);
    std::sort(chosen.begin(), chosen.end());
    chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
    out.branches = chosen;
    // Follow the member with Im > 0 of a pair whose both members are reported; mirror the other.
    std::vector<int> column_of(static_cast<std::size_t>(n), -1);
    for (std::size_t c = 0; c < chosen.size(); ++c)
      column_of[static_cast<std::size_t>(chosen[c])] = static_cast<int>(c);
    for (std::size_t c = 0; c < chosen.size(); ++c) {
      const int b = chosen[c];
      const int pb = partner(b);
      if (value(b).imag() < 0.0 && pb >= 0 && column_of[static_cast<std::size_t>(pb)] >= 0)
        continue;
      Item it;
      it.column = static_cast<int>(c);
      if (value(b).imag() > 0.0 && pb >= 0) it.mirror = column_of[static_cast<std::size_t>(pb)];
      it.value = value(b);
      it.p = params_[0];
      it.vector = d.vectors.col(order[static_cast<std::size_t>(b)]);
      it.last_sign = sign(it.value);
      items_.push_back(it);
    }
    sparse_ = detail::ShiftedOperator(A, o_.sparse_density).sparse();
    out.sparse = sparse_;
  }

  cd predicted(const Item& it, double p) const {
    if (!it.have_previous || it.p == it.p_previous) return it.value;
    return it.value + (it.value - it.previous) * ((p - it.p) / (it.p - it.p_previous));
  }

  void record(std::size_t k) {
    ComplexVector& v = values_[k];
    for (const Item& it : items_) {
      v(it.column) = it.value;
      if (it.mirror >= 0) v(it.mirror) = std::conj(it.value);
    }
  }

  /// Tracks every item to p; the dense decomposition when any of them is in doubt.
  void advance(const Matrix& A, double p, TrackedSweepResult& out) {
    const detail::ShiftedOperator op(A, o_.sparse_density);
    std::vector<detail::Eigenpair> pairs(items_.size());
    parallel_for(items_.size(), std::min<int>(threads_, static_cast<int>(items_.size())),
                         [&](std::size_t i) {
                           const Item& it = items_[i];
                           pairs[i] = detail::inverse_iteration(op, predicted(it, p), it.vector,
                                                                o_.tolerance, o_.max_iterations,
                                                                o_.max_shifts);
                         });
    std::string doubt;
    for (std::size_t i = 0; i < items_.size(); ++i) {
      factorizations_ += static_cast<std::size_t>(pairs[i].factorizations);
      solves_ += static_cast<std::size_t>(pairs[i].solves);
      if (!pairs[i].converged) {
        doubt = "inverse iteration did not converge";
      } else if (std::abs(items_[i].vector.dot(pairs[i].vector)) < o_.min_correlation) {
        doubt = "the eigenvector changed (another branch came close)";
      }
    }
    // Two items on one eigenvalue: one of them jumped.
    for (std::size_t i = 0; i < items_.size() && doubt.empty(); ++i)
      for (std::size_t j = i + 1; j < items_.size(); ++j)
        if (std::abs(pairs[i].value - pairs[j].value) <=
            1e-8 * std::max(1.0, std::abs(pairs[i].value)))
          doubt = "two branches met";
    if (!doubt.empty()) {
      dense_point(A, p, pairs);
      ++out.dense_points;
      out.fallbacks.emplace_back(p, doubt);
    }
    for (std::size_t i = 0; i < items_.size(); ++i)
      settle(items_[i], p, pairs[i].value, pairs[i].vector, i);
  }

  /// Each item takes an eigenvalue among the few nearest to its prediction: an optimal
  /// assignment (solve_assignment) on 1 - |x_prev^H x| over the candidates, so that the
  /// eigenvector correlation decides between close eigenvalues.
  void dense_point(const Matrix& A, double p, std::vector<detail::Eigenpair>& pairs) {
    const EigenDecomposition d = eigen_decomposition(A, true);
    const Eigen::Index n = d.values.size();
    std::vector<Eigen::Index> candidates;
    for (std::size_t i = 0; i < items_.size(); ++i) {
      const cd guess = predicted(items_[i], p);
      std::vector<Eigen::Index> near;
      for (Eigen::Index j = 0; j < n; ++j)  // the upper member of a mirrored pair
        if (items_[i].mirror < 0 || d.values(j).imag() >= 0.0) near.push_back(j);
      const std::size_t keep = std::min<std::size_t>(near.size(), 8);
      std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(keep), near.end(),
                        [&](Eigen::Index a, Eigen::Index b) {
                          return std::abs(d.values(a) - guess) < std::abs(d.values(b) - guess);
                        });
      candidates.insert(candidates.end(), near.begin(),
                        near.begin() + static_cast<std::ptrdiff_t>(keep));
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    // Square cost: item rows, then free rows (cost 0); a column outside an item's candidates or
    // of the wrong half-plane costs more than any correlation term.
    const auto size = static_cast<Eigen::Index>(std::max(candidates.size(), items_.size()));
    Matrix cost = Matrix::Zero(size, size);
    for (std::size_t i = 0; i < items_.size(); ++i)
      for (Eigen::Index c = 0; c < size; ++c) {
        if (static_cast<std::size_t>(c) >= candidates.size()) {
          cost(static_cast<Eigen::Index>(i), c) = 4.0;
          continue;
        }
        const Eigen::Index j = candidates[static_cast<std::size_t>(c)];
        const bool allowed = items_[i].mirror < 0 || d.values(j).imag() >= 0.0;
        cost(static_cast<Eigen::Index>(i), c) =
            allowed ? 1.0 - std::abs(items_[i].vector.dot(d.vectors.col(j))) : 2.0;
      }
    const std::vector<int> assignment = solve_assignment(cost);
    for (std::size_t i = 0; i < items_.size(); ++i) {
      const auto c = static_cast<std::size_t>(assignment[i]);
      if (c >= candidates.size()) continue;  // fewer eigenvalues than items: keep the iteration's
      pairs[i].value = d.values(candidates[c]);
      pairs[i].vector = d.vectors.col(candidates[c]);
    }
  }

  /// Stores the new eigenpair of item i at p and queues the crossing search of a sign change.
  void settle(Item& it, double p, cd value, const ComplexVector& vector, std::size_t i) {
    const int sl = sign(it.value), sr = sign(value);
    // A complex pair crosses together: it is reported once, by its member with Im > 0.
    const double tl = o_.sweep.axis_tolerance * std::max(1.0, std::abs(it.value)),
                 tr = o_.sweep.axis_tolerance * std::max(1.0, std::abs(value));
    const bool lower = it.value.imag() < -tl && value.imag() < -tr;
    if (lower) {
      // no crossing of its own
    } else if (sl != 0 && sr != 0 && sl != sr) {
      searches_.push_back({sequence_++, i, it.p, p, it.value, value, it.vector, vector});
    } else if (sl == 0 && sr != 0 && it.last_sign == -sr) {
      Crossing c;
      c.branch = it.column;
      c.parameter = c.bracket_low = c.bracket_high = it.p;
      c.omega = std::abs(it.value.imag());
      c.direction = sr;
      found_.emplace_back(sequence_++, c);
    }
    if (sr != 0) it.last_sign = sr;
    it.previous = it.value;
    it.p_previous = it.p;
    it.have_previous = true;
    it.value = value;
    it.p = p;
    // Keep the phase of the previous vector (a smooth start for the next iteration).
    const cd phase = it.vector.dot(vector);
    it.vector = std::abs(phase) > 0.0 ? ComplexVector(vector * (std::conj(phase) / std::abs(phase)))
                                      : vector;
  }

  struct Search {
    std::size_t sequence, item;
    double p_lo, p_hi;
    cd lo, hi;
    ComplexVector x_lo, x_hi;
  };

  /// Re lambda = 0 between the ends of each queued bracket: Illinois secant steps (halving when
  /// a step would leave the inner bracket), each trial point A(p) and inverse iteration from
  /// the nearer end's eigenvector, the shift interpolated between the ends.
  void run_searches() {
    std::vector<std::optional<Crossing>> results(searches_.size());
    parallel_for(searches_.size(), threads_,
                         [&](std::size_t s) { results[s] = locate(searches_[s]); });
    for (std::size_t s = 0; s < searches_.size(); ++s)
      if (results[s]) found_.emplace_back(searches_[s].sequence, *results[s]);
    searches_.clear();
  }

  std::optional<Crossing> locate(Search s) {
    const Item& it = items_[s.item];
    const bool start_negative = s.lo.real() < 0.0;
    double f_lo = s.lo.real(), f_hi = s.hi.real(), previous = 0.0;
    int side = 0;
    for (int iter = 0; iter < o_.sweep.max_bisections; ++iter) {
      const double scale = std::max({std::abs(s.p_lo), std::abs(s.p_hi), 1.0});
      if (std::abs(s.p_hi - s.p_lo) <= o_.sweep.crossing_tolerance * scale) break;
      double pm = s.p_lo + (s.p_hi - s.p_lo) * f_lo / (f_lo - f_hi);
      const double t = (pm - s.p_lo) / (s.p_hi - s.p_lo);
      if (!(t > 0.0 && t < 1.0)) pm = midpoint(s.p_lo, s.p_hi);
      if (pm == s.p_lo || pm == s.p_hi) break;
      if (iter > 0 && std::abs(pm - previous) <= o_.sweep.crossing_tolerance * scale) break;
      previous = pm;
      const Matrix A = evaluate(pm);
      const detail::ShiftedOperator op(A, o_.sparse_density);
      const double tm = (pm - s.p_lo) / (s.p_hi - s.p_lo);
      const cd guess = s.lo + tm * (s.hi - s.lo);
      const detail::Eigenpair e = detail::inverse_iteration(
          op, guess, tm < 0.5 ? s.x_lo : s.x_hi, o_.tolerance, o_.max_iterations, o_.max_shifts);
      factorizations_ += static_cast<std::size_t>(e.factorizations);
      solves_ += static_cast<std::size_t>(e.solves);
      if (!e.converged) break;
      const cd z = e.value;
      if (std::abs(z.real()) <= 1e-15 * std::max(1.0, std::abs(z))) {
        s.p_lo = s.p_hi = pm;
        s.lo = s.hi = z;
        break;
      }
      if ((z.real() < 0.0) == start_negative) {
        s.p_lo = pm;
        s.lo = z;
        s.x_lo = e.vector;
        f_lo = z.real();
        if (side == -1) f_hi *= 0.5;
        side = -1;
      } else {
        s.p_hi = pm;
        s.hi = z;
        s.x_hi = e.vector;
        f_hi = z.real();
        if (side == +1) f_lo *= 0.5;
        side = +1;
      }
    }
    const double t = s.p_lo == s.p_hi ? 0.0 : s.lo.real() / (s.lo.real() - s.hi.real());
    const double im = s.lo.imag() + t * (s.hi.imag() - s.lo.imag());
    Crossing c;
    c.branch = it.column;
    c.parameter = s.p_lo + t * (s.p_hi - s.p_lo);
    c.omega = std::abs(im);
    c.direction = start_negative ? +1 : -1;
    c.bracket_low = s.p_lo;
    c.bracket_high = s.p_hi;
    return c;
  }

  double midpoint(double a, double b) const {
    if (o_.sweep.logarithmic && a * b > 0.0) return std::copysign(std::sqrt(a * b), a);
    return 0.5 * (a + b);
  }

  const StateMatrixFunction& f_;
  const std::vector<double>& params_;
  const TrackOptions& o_;
  const int threads_;
  Eigen::Index n_ = -1;
  bool sparse_ = false;
  std::vector<Item> items_;
  std::vector<ComplexVector> values_;
  std::vector<Search> searches_;
  std::vector<std::pair<std::size_t, Crossing>> found_;
  std::size_t sequence_ = 0;
  std::atomic<std::size_t> evaluations_{0}, factorizations_{0}, solves_{0};
};

}  // namespace

std::string TrackedSweepResult::summary() const {
  std::string s = "tracked " + std::to_string(branches.size()) + " branches by shift-and-invert (" +
                  std::string(sparse ? "sparse" : "dense") +
                  " LU): " + std::to_string(factorizations) + " factorizations, " +
                  std::to_string(solves) + " solves, dense decomposition at " +
                  std::to_string(dense_points) + " point(s)";
  for (std::size_t i = 0; i < fallbacks.size() && i < 3; ++i) {
    char b[64];
    std::snprintf(b, sizeof b, "%.6g", fallbacks[i].first);
    s += (i ? "; " : ": ") + std::string(b) + " (" + fallbacks[i].second + ")";
  }
  if (fallbacks.size() > 3) s += "; ...";
  return s;
}

TrackedSweepResult track_eigenvalues(const StateMatrixFunction& state_matrix,
                                     const std::vector<double>& parameters,
                                     const TrackOptions& options) {
  detail::check_sweep_values(parameters);
  Tracker t(state_matrix, parameters, options);
  return t.run();
}

}  // namespace ase
