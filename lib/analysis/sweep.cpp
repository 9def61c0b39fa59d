#include "asekit/analysis/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>

#include "asekit/analysis/detail/sweep_values.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/finite_result.hpp"
#include "asekit/core/frequency_damping.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/linalg/blas_threads.hpp"
#include "asekit/linalg/parallel_for.hpp"

namespace ase {

double Crossing::frequency_hz() const { return hz_of_rad_per_s(omega); }

namespace {


/// One evaluated point: eigenvalues (in branch order once tracked), the Hessenberg form they
/// came from (shared by copies) and its labels.
struct Point {
  double p = 0.0;
  /// Kept so that eigenvectors of single eigenvalues can be computed when tracking needs them.
  std::shared_ptr<const HessenbergEigenvalues> form;
  std::vector<int> index;  ///< d.values(i) = form->values()(index[i])
  /// Eigenvalues; `vectors` empty, or n x n with the columns ensure_vectors() filled.
  EigenDecomposition d;
  std::vector<std::string> labels;
  bool refined = false;
  bool failed = false;  ///< A(p) threw NumericalError (skip_failed_points): no values
};

std::vector<std::string> reorder_labels(const std::vector<std::string>& labels,
                                        const std::vector<int>& order) {
  if (labels.empty()) return {};
  std::vector<std::string> out(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) out[i] = labels[order[i]];
  return out;
}

/// Puts a point in branch order: entry i continues branch i (labels and form indices follow).
void reorder_point(Point& pt, const std::vector<int>& order) {
  pt.d = reorder(pt.d, order);
  pt.labels = reorder_labels(pt.labels, order);
  std::vector<int> index(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) index[i] = pt.index[order[i]];
  pt.index = std::move(index);
}

class Engine {
 public:
  Engine(const StateMatrixFunction& f, const SweepOptions& o, int threads, bool ascending)
      : f_(f), o_(o), threads_(threads), ascending_(ascending) {}

  /// evaluate(), or with skip_failed_points a point marked failed (and recorded) when A(p)
  /// throws NumericalError. Safe on the worker threads.
  Point evaluate_or_fail(double p, bool with_labels, bool refinement) {
    if (!o_.skip_failed_points) return evaluate(p, with_labels);
    try {
      return evaluate(p, with_labels);
    } catch (const NumericalError& e) {
      ++evaluations_;
      const std::lock_guard<std::mutex> lock(failed_mutex_);
      failed_.push_back({p, e.what(), refinement});
      Point pt;
      pt.p = p;
      pt.failed = true;
      return pt;
    }
  }

  /// The first recorded failure (for the message when no grid point evaluates).
  std::string first_failure() const {
    return failed_.empty() ? std::string() : failed_.front().message;
  }

  Point evaluate(double p, bool with_labels) {
    const Matrix A = f_(p);
    if (A.rows() != A.cols()) {
      throw DimensionError("sweep: A(" + std::to_string(p) + ") is " + std::to_string(A.rows()) +
                           "x" + std::to_string(A.cols()) + ", expected square");
    }
    if (n_ >= 0 && A.rows() != n_) {
      throw DimensionError("sweep: A(" + std::to_string(p) + ") has " + std::to_string(A.rows()) +
                           " states, the first point had " + std::to_string(n_));
    }
    // A(p) that overflows (a huge gain on a badly scaled plant) is a failed point of the
    // sweep, named by its parameter value, not bad input "A(2,1) is Inf".
    require_finite_result(
        A, "eigenvalue sweep: state matrix at parameter value " + format_double(p), "A");
    Point pt;
    pt.p = p;
    // Eigenvalues only (about 2x cheaper than with vectors); eigenvectors of single eigenvalues
    // are added from the Hessenberg form where tracking is ambiguous.
    pt.form = std::make_shared<const HessenbergEigenvalues>(A);
    pt.d.values = pt.form->values();
    pt.index.resize(static_cast<std::size_t>(pt.d.values.size()));
    std::iota(pt.index.begin(), pt.index.end(), 0);
    if (with_labels && o_.labeler) {
      pt.labels = o_.labeler(A, pt.d.values);
      if (pt.labels.size() != static_cast<std::size_t>(pt.d.values.size())) {
        throw DimensionError("sweep: the labeler gave " + std::to_string(pt.labels.size()) +
                             " labels for " + std::to_string(pt.d.values.size()) + " eigenvalues");
      }
    }
    ++evaluations_;
    return pt;
  }

  /// Decomposes parameters[begin, end) on the worker threads, and the first refinement
  /// midpoints of the intervals that look ambiguous by distance alone (kept for advance()).
  std::vector<Point> evaluate_parallel(const std::vector<double>& params, std::size_t begin,
                                       std::size_t end) {
    std::vector<Point> out(end - begin);
    parallel_for(end - begin, threads_,
                 [&](std::size_t i) { out[i] = evaluate_or_fail(params[begin + i], true, false); });
    midpoints_.clear();
    if (o_.max_refinement_depth <= 0) return out;
    std::vector<double> mids;
    const Point* left = &last_;  // the last point that evaluated
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (out[i].failed) continue;
      if (ambiguous(left->d, out[i].d, match_branches(left->d, out[i].d, o_.tracking)))
        mids.push_back(midpoint(left->p, out[i].p));
      left = &out[i];
    }
    std::vector<Point> points(mids.size());
    parallel_for(mids.size(), threads_,
                 [&](std::size_t i) { points[i] = evaluate_or_fail(mids[i], true, true); });
    for (auto& pt : points) midpoints_.emplace(pt.p, std::move(pt));
    return out;
  }

  void start(Point first) {
    n_ = first.d.values.rows();
    // Branch numbering: by |Im|, then Im > 0 before Im < 0, then Re.
    std::vector<int> order(static_cast<std::size_t>(n_));
    std::iota(order.begin(), order.end(), 0);
    const auto& v = first.d.values;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      const double ia = std::abs(v(a).imag()), ib = std::abs(v(b).imag());
      if (ia != ib) return ia < ib;
      if ((v(a).imag() > 0) != (v(b).imag() > 0)) return v(a).imag() > 0;
      return v(a).real() < v(b).real();
    });
    reorder_point(first, order);
    keep(std::move(first));
  }

  /// Tracks from the last kept point to `right`, refining the interval where identities are
  /// ambiguous, and records crossings on every final sub-interval.
  void advance(Point right, int depth) {
    std::vector<int> direct = track(last_, right);
    if (depth < o_.max_refinement_depth && ambiguous(last_.d, right.d, direct)) {
      Point mid = evaluated_midpoint(last_.p, right.p);
      if (mid.failed) {  // the interval stays as it is (the failure is recorded)
        reorder_point(right, direct);
        settle(std::move(right));
        return;
      }
      mid.refined = true;
      const std::vector<int> to_mid = track(last_, mid);
      Point mid_tracked = mid;
      reorder_point(mid_tracked, to_mid);
      const std::vector<int> via = track(mid_tracked, right);
      if (!same_assignment(right.d, direct, via)) {
        advance(std::move(mid), depth + 1);
        advance(std::move(right), depth + 1);
        return;
      }
      // Consistent through the midpoint: keep it as a refinement point, stop halving.
      settle(std::move(mid_tracked));
      direct = via;
    }
    reorder_point(right, direct);
    settle(std::move(right));
  }

  /// Runs the crossing searches queued since the last call, in parallel (each one is a chain
  /// of dependent evaluations; different crossings are independent).
  void run_searches() {
    std::vector<std::optional<Crossing>> results(searches_.size());
    parallel_for(searches_.size(), threads_, [&](std::size_t i) {
      results[i] = bisect(searches_[i].branch, *searches_[i].left, *searches_[i].right);
    });
    for (std::size_t i = 0; i < searches_.size(); ++i)
      if (results[i]) found_.emplace_back(searches_[i].sequence, *results[i]);
    searches_.clear();
  }

  SweepResult finish() {
    SweepResult r;
    r.parameters = std::move(params_);
    r.refined = std::move(refined_);
    r.eigenvalues.resize(static_cast<Eigen::Index>(values_.size()), n_);
    for (std::size_t k = 0; k < values_.size(); ++k) {
      r.eigenvalues.row(static_cast<Eigen::Index>(k)) = values_[k].transpose();
    }
    if (o_.labeler) r.labels = std::move(labels_);
    // In sweep order (the order in which the intervals were settled), whatever thread ran them.
    std::stable_sort(found_.begin(), found_.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& [sequence, c] : found_) r.crossings.push_back(c);
    r.evaluations = evaluations_;
    r.failed = std::move(failed_);
    std::stable_sort(r.failed.begin(), r.failed.end(),
                     [&](const FailedPoint& a, const FailedPoint& b) {
                       return ascending_ ? a.parameter < b.parameter : a.parameter > b.parameter;
                     });
    return r;
  }

 private:
  /// A refinement midpoint: the one evaluate_parallel() computed ahead, else evaluated now.
  Point evaluated_midpoint(double a, double b) {
    const double pm = midpoint(a, b);
    if (auto it = midpoints_.find(pm); it != midpoints_.end()) {
      Point pt = std::move(it->second);
      midpoints_.erase(it);
      return pt;
    }
    return evaluate_or_fail(pm, true, true);
  }

  static bool has_vectors(const Point& pt, const std::vector<int>& which) {
    if (pt.d.vectors.cols() != pt.d.values.size()) return false;
    for (const int k : which)
      if (pt.d.vectors.col(k).squaredNorm() == 0.0) return false;
    return true;
  }

  /// Adds unit right eigenvectors of eigenvalues `which` (positions in pt.d) by inverse
  /// iteration on the point's Hessenberg form: O(n^2) each, no second eigenvalue problem.
  static void ensure_vectors(Point& pt, const std::vector<int>& which) {
    const Eigen::Index n = pt.d.values.size();
    if (n == 0 || has_vectors(pt, which)) return;
    if (pt.d.vectors.cols() != n) pt.d.vectors = ComplexMatrix::Zero(n, n);
    std::vector<int> missing, form_index;
    for (const int k : which) {
      if (pt.d.vectors.col(k).squaredNorm() > 0.0) continue;
      missing.push_back(k);
      form_index.push_back(pt.index[static_cast<std::size_t>(k)]);
    }
    const ComplexMatrix v = pt.form->vectors(form_index);
    for (std::size_t c = 0; c < missing.size(); ++c)
      pt.d.vectors.col(missing[c]) = v.col(static_cast<Eigen::Index>(c));
  }

  /// match_branches by distance; where eigenvalues are ambiguous, again with the eigenvectors
  /// of the ambiguous group.
  std::vector<int> track(Point& left, Point& right) const {
    AmbiguousGroup group;
    std::vector<int> order = match_branches(left.d, right.d, o_.tracking, &group);
    if (group.previous.empty() ||
        (has_vectors(left, group.previous) && has_vectors(right, group.next)))
      return order;
    ensure_vectors(left, group.previous);
    ensure_vectors(right, group.next);
    return match_branches(left.d, right.d, o_.tracking);
  }

  double midpoint(double a, double b) const {
    if (o_.logarithmic && a * b > 0.0) return std::copysign(std::sqrt(a * b), a);
    return 0.5 * (a + b);
  }

  double axis_tol(std::complex<double> z) const {
    return o_.axis_tolerance * std::max(1.0, std::abs(z));
  }

  /// Some branch moves more than ambiguity_fraction times its distance to the nearest other
  /// eigenvalue of the left point (and by more than round-off).
  bool ambiguous(const EigenDecomposition& left, const EigenDecomposition& right,
                 const std::vector<int>& order) const {
    const Eigen::Index n = left.values.size();
    // Squared distances (std::norm, no hypot): this O(n^2) test runs at every point.
    const double fraction2 = o_.ambiguity_fraction * o_.ambiguity_fraction;
    for (Eigen::Index b = 0; b < n; ++b) {
      const std::complex<double> z = left.values(b);
      const double move2 = std::norm(right.values(order[static_cast<std::size_t>(b)]) - z);
      const double round_off = 1e3 * axis_tol(z);
      if (move2 <= round_off * round_off) continue;
      double separation2 = std::numeric_limits<double>::infinity();
      for (Eigen::Index c = 0; c < n; ++c) {
        if (c != b) separation2 = std::min(separation2, std::norm(left.values(c) - z));
      }
      if (move2 > fraction2 * separation2) return true;
    }
    return false;
  }

  /// Two assignments agree when they pick the same eigenvalue for every branch (identical
  /// eigenvalues may be interchanged).
  bool same_assignment(const EigenDecomposition& right, const std::vector<int>& a,
                       const std::vector<int>& b) const {
    for (std::size_t i = 0; i < a.size(); ++i) {
      const auto za = right.values(a[i]), zb = right.values(b[i]);
      if (a[i] != b[i] && std::abs(za - zb) > 1e3 * axis_tol(za)) return false;
    }
    return true;
  }

  /// Sign of Re z: -1, +1, or 0 within the axis tolerance.
  int real_sign(std::complex<double> z) const {
    return z.real() < -axis_tol(z) ? -1 : z.real() > axis_tol(z) ? +1 : 0;
  }

  /// `right` is tracked (branch order): queue the crossing searches in (last_, right] (run by
  /// run_searches()), then keep it.
  void settle(Point right) {
    const Eigen::Index n = right.d.values.size();
    std::shared_ptr<const Point> left_copy, right_copy;
    for (Eigen::Index b = 0; b < n; ++b) {
      const auto zl = last_.d.values(b), zr = right.d.values(b);
      const int sl = real_sign(zl), sr = real_sign(zr);
      // A complex pair crosses together: locate it once, on its member with Im > 0.
      const bool lower_member = zl.imag() < -axis_tol(zl) && zr.imag() < -axis_tol(zr);
      if (sl != 0 && sr != 0 && sl != sr && !lower_member) {
        if (!left_copy) {
          left_copy = std::make_shared<const Point>(last_);
          right_copy = std::make_shared<const Point>(right);
        }
        searches_.push_back({sequence_++, static_cast<int>(b), left_copy, right_copy});
      } else if (sl == 0 && sr != 0 && last_sign_[static_cast<std::size_t>(b)] == -sr &&
                 !(zl.imag() < -axis_tol(zl))) {
        // The branch sat on the axis at the previous point and has now left it on the other
        // side from where it came: that point is the crossing (to the axis tolerance).
        found_.emplace_back(sequence_++, make_crossing(static_cast<int>(b), last_.p, last_.p,
                                                       last_.p, std::abs(zl.imag()), sr));
      }
    }
    keep(std::move(right));
  }

  static Crossing make_crossing(int b, double parameter, double low, double high, double omega,
                                int direction) {
    Crossing c;
    c.branch = b;
    c.parameter = parameter;
    c.omega = omega;
    c.direction = direction;
    c.bracket_low = low;
    c.bracket_high = high;
    return c;
  }

  /// Locates Re lambda_b = 0 between last_ and `right`: a bracketing secant (Illinois) iteration,
  /// falling back to halving when the secant step leaves the inner part of the bracket, with the
  /// branch tracked from the start side at every trial point. Reads no engine state but the
  /// options, so searches run concurrently; nothing when the crossing belongs to the partner.
  std::optional<Crossing> bisect(int b, const Point& left, const Point& right) {
    Point lo = left;
    double lo_p = left.p, hi_p = right.p;
    std::complex<double> lo_z = lo.d.values(b), hi_z = right.d.values(b);
    double f_lo = lo_z.real(), f_hi = hi_z.real();  // Illinois-scaled function values
    const bool start_negative = lo_z.real() < 0.0;
    int side = 0;           // which end moved last: -1 lo, +1 hi
    double previous = 0.0;  // last trial point
    for (int it = 0; it < o_.max_bisections; ++it) {
      const double scale = std::max({std::abs(lo_p), std::abs(hi_p), 1.0});
      if (std::abs(hi_p - lo_p) <= o_.crossing_tolerance * scale) break;
      double pm = lo_p + (hi_p - lo_p) * f_lo / (f_lo - f_hi);
      const double t = (pm - lo_p) / (hi_p - lo_p);
      if (!(t > 0.0 && t < 1.0)) pm = midpoint(lo_p, hi_p);
      if (pm == lo_p || pm == hi_p) break;
      // Converged: successive estimates agree to the tolerance.
      if (it > 0 && std::abs(pm - previous) <= o_.crossing_tolerance * scale) break;
      previous = pm;
      Point mid = evaluate_or_fail(pm, false, true);
      if (mid.failed) break;  // the bracket reached so far (the failure is recorded)
      const std::vector<int> order = track(lo, mid);
      reorder_point(mid, order);
      const std::complex<double> z = mid.d.values(b);
      if (std::abs(z.real()) <= 1e-15 * std::max(1.0, std::abs(z))) {
        lo_p = hi_p = pm;
        lo_z = hi_z = z;
        break;
      }
      if ((z.real() < 0.0) == start_negative) {
        lo = std::move(mid);
        lo_p = pm;
        lo_z = z;
        f_lo = z.real();
        if (side == -1) f_hi *= 0.5;
        side = -1;
      } else {
        hi_p = pm;
        hi_z = z;
        f_hi = z.real();
        if (side == +1) f_lo *= 0.5;
        side = +1;
      }
    }
    const double t = lo_p == hi_p ? 0.0 : lo_z.real() / (lo_z.real() - hi_z.real());
    const double im = lo_z.imag() + t * (hi_z.imag() - lo_z.imag());
    // A complex pair crosses together: report it once, by its member with Im >= 0.
    if (im < 0.0 && std::abs(im) > axis_tol(lo_z)) return std::nullopt;
    return make_crossing(b, lo_p + t * (hi_p - lo_p), lo_p, hi_p, std::abs(im),
                         start_negative ? +1 : -1);
  }

  void keep(Point pt) {
    // Last sign off the axis of each branch, so a crossing that lands on a point is still seen.
    last_sign_.resize(static_cast<std::size_t>(pt.d.values.size()), 0);
    for (Eigen::Index b = 0; b < pt.d.values.size(); ++b)
      if (const int s = real_sign(pt.d.values(b)); s != 0)
        last_sign_[static_cast<std::size_t>(b)] = s;
    params_.push_back(pt.p);
    refined_.push_back(pt.refined ? 1 : 0);
    values_.push_back(pt.d.values);
    if (o_.labeler) labels_.push_back(std::move(pt.labels));
    last_ = std::move(pt);
  }

  /// A queued crossing search: branch and the tracked ends of its interval.
  struct Search {
    std::size_t sequence;
    int branch;
    std::shared_ptr<const Point> left, right;
  };

  const StateMatrixFunction& f_;
  const SweepOptions& o_;
  const int threads_;
  const bool ascending_;
  Eigen::Index n_ = -1;
  std::mutex failed_mutex_;
  std::vector<FailedPoint> failed_;
  std::atomic<std::size_t> evaluations_{0};
  Point last_;
  std::vector<double> params_;
  std::vector<char> refined_;
  std::vector<ComplexVector> values_;
  std::vector<std::vector<std::string>> labels_;
  std::vector<Search> searches_;
  std::size_t sequence_ = 0;  ///< order of the crossings in the sweep
  std::vector<std::pair<std::size_t, Crossing>> found_;
  std::map<double, Point> midpoints_;  ///< refinement midpoints evaluated ahead, by parameter
  std::vector<int> last_sign_;
};

}  // namespace

SweepResult sweep_eigenvalues(const StateMatrixFunction& state_matrix,
                              const std::vector<double>& parameters, const SweepOptions& options) {
  detail::check_sweep_values(parameters);
  const int threads = thread_count(options.threads);
  const bool ascending = parameters.size() < 2 || parameters[1] > parameters[0];
  Engine engine(state_matrix, options, threads, ascending);
  const std::size_t total = parameters.size();
  // The first point that evaluates numbers the branches (every point when failures propagate).
  std::size_t first = 0;
  Point start = engine.evaluate_or_fail(parameters[0], true, false);
  while (start.failed && ++first < total)
    start = engine.evaluate_or_fail(parameters[first], true, false);
  if (start.failed)
    throw NumericalError("sweep: none of the " + std::to_string(total) +
                         " points could be evaluated; the first: " + engine.first_failure());
  engine.start(std::move(start));
  const std::size_t chunk = static_cast<std::size_t>(std::max(2 * threads, 1));
  for (std::size_t begin = first + 1; begin < total; begin += chunk) {
    const std::size_t end = std::min(total, begin + chunk);
    std::vector<Point> points = engine.evaluate_parallel(parameters, begin, end);
    for (auto& pt : points)
      if (!pt.failed) engine.advance(std::move(pt), 0);
    engine.run_searches();
    if (options.progress) options.progress(end, total);
  }
  if (total == 1 && options.progress) options.progress(1, 1);
  return engine.finish();
}

}  // namespace ase
