#include "asekit/panel/dlm_gaf.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

#include "asekit/core/error.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/linalg/blas_threads.hpp"

namespace ase {

namespace {

using cdouble = std::complex<double>;

void check_model(const DlmModel& m) {
  const auto nb = static_cast<Eigen::Index>(m.layout.num_boxes());
  if (nb == 0) throw InputError(m.source + ": the doublet-lattice model has no boxes");
  if (!(m.reference_chord > 0.0))
    throw InputError(m.source + ": reference chord " + format_double(m.reference_chord) +
                     ", expected > 0 (Nastran AERO REFC)");
  if (m.num_modes() == 0) throw InputError(m.source + ": the model has no modes");
  if (m.displacement.rows() != nb || m.slope.rows() != nb ||
      m.displacement.cols() != m.num_motions() || m.slope.cols() != m.num_motions())
    throw InputError(m.source + ": box motions are " + std::to_string(m.displacement.rows()) +
                     " x " + std::to_string(m.displacement.cols()) + ", expected " +
                     std::to_string(nb) + " boxes x " + std::to_string(m.num_motions()) +
                     " modes and controls");
}

ComplexMatrix normalwash_columns(const DlmModel& m, double omega_over_u) {
  const int nb = m.layout.num_boxes(), nm = m.num_motions();
  const int ng = static_cast<int>(m.gust_names.size());
  ComplexMatrix w(nb, nm + ng);
  for (int j = 0; j < nb; ++j) {
    const AeroBox& b = m.layout.boxes[static_cast<std::size_t>(j)];
    for (int c = 0; c < nm; ++c) {
      const double s = m.slope(j, c), h34 = m.displacement(j, c) + 0.25 * b.chord * s;
      w(j, c) = cdouble(s, omega_over_u * h34);
    }
    const double phase = -omega_over_u * (b.downwash_point.x() - m.gust_reference_x);
    for (int g = 0; g < ng; ++g)
      w(j, nm + g) = -b.normal.z() * cdouble(std::cos(phase), std::sin(phase));
  }
  return w;
}

ComplexMatrix forces_at(const DlmModel& m, double mach, double k, const DlmOptions& o) {
  const double omega_over_u = k / (0.5 * m.reference_chord);
  const ComplexMatrix cp = dlm_pressures(m, mach, k, normalwash_columns(m, omega_over_u), o);
  const int nb = m.layout.num_boxes(), nmodes = m.num_modes();
  Eigen::MatrixXd h14(nb, nmodes);
  for (int j = 0; j < nb; ++j) {
    const AeroBox& b = m.layout.boxes[static_cast<std::size_t>(j)];
    for (int c = 0; c < nmodes; ++c)
      h14(j, c) = b.area * (m.displacement(j, c) - 0.25 * b.chord * m.slope(j, c));
  }
  return h14.transpose().cast<cdouble>() * cp;
}

}  // namespace

ComplexMatrix dlm_pressures(const DlmModel& model, double mach, double k, const ComplexMatrix& w,
                            const DlmOptions& options) {
  if (!(model.reference_chord > 0.0))
    throw InputError(model.source + ": reference chord " + format_double(model.reference_chord) +
                     ", expected > 0 (Nastran AERO REFC)");
  if (!(k >= 0.0) || !std::isfinite(k))
    throw InputError("reduced frequency k = " + format_double(k) + ", expected k >= 0");
  return solve_normalwash(normalwash_matrix(model.layout, model.symmetry, mach,
                                            k / (0.5 * model.reference_chord), options),
                          w);
}

std::vector<ComplexMatrix> dlm_generalized_forces(const DlmModel& model,
                                                  const std::vector<MachK>& pairs,
                                                  const DlmOptions& options,
                                                  const DlmProgress& progress) {
  check_model(model);
  for (const MachK& p : pairs) {  // refuse bad input before any work
    if (!(p.mach >= 0.0 && p.mach < 1.0))
      throw InputError("Mach " + format_double(p.mach) +
                       ": the doublet-lattice method is subsonic; expected 0 <= Mach < 1");
    if (!(p.k >= 0.0) || !std::isfinite(p.k))
      throw InputError("reduced frequency k = " + format_double(p.k) + ", expected k >= 0");
  }
  const int n = static_cast<int>(pairs.size());
  std::vector<ComplexMatrix> q(pairs.size());
  std::mutex lock;
  int done = 0;
  auto report = [&] {
    if (!progress) return;
    std::lock_guard g(lock);
    progress(++done, n);
  };
  const int cores = options.threads > 0
                        ? options.threads
                        : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (model.layout.num_boxes() > 1000 || n < 2 || cores < 2) {
    for (int i = 0; i < n; ++i) {
      q[static_cast<std::size_t>(i)] = forces_at(model, pairs[static_cast<std::size_t>(i)].mach,
                                                 pairs[static_cast<std::size_t>(i)].k, options);
      report();
    }
    return q;
  }
  // Small influence matrices: the pairs in parallel, one thread and one BLAS thread each.
  const SingleThreadedBlas single_blas;
  DlmOptions serial = options;
  serial.threads = 1;
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  auto work = [&] {
    try {
      for (int i = next++; i < n && !failed; i = next++) {
        q[static_cast<std::size_t>(i)] = forces_at(model, pairs[static_cast<std::size_t>(i)].mach,
                                                   pairs[static_cast<std::size_t>(i)].k, serial);
        report();
      }
    } catch (...) {
      if (!failed.exchange(true)) error = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(cores, n); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return q;
}

GafSet dlm_gaf_set(const DlmModel& model, const std::vector<MachK>& pairs,
                   const DlmOptions& options, const DlmProgress& progress) {
  const std::vector<ComplexMatrix> q = dlm_generalized_forces(model, pairs, options, progress);
  std::vector<double> machs;
  for (const MachK& p : pairs)
    if (std::find(machs.begin(), machs.end(), p.mach) == machs.end()) machs.push_back(p.mach);
  const int nm = model.num_modes(), nc = static_cast<int>(model.control_names.size());
  const int ng = static_cast<int>(model.gust_names.size());
  GafSet set;
  for (double mach : machs) {
    GafTable t;
    t.mach = mach;
    t.reference_length = model.reference_chord;
    t.reference_kind = ReferenceLength::chord;
    t.gust_reference_x = model.gust_reference_x;
    t.mode_names = model.mode_names;
    t.control_names = model.control_names;
    t.gust_names = model.gust_names;
    t.source = model.source + " (doublet lattice, " + to_string(options.kernel) + " kernel, " +
               to_string(options.integrals) + " integrals)";
    std::vector<std::pair<double, std::size_t>> byk;
    for (std::size_t i = 0; i < pairs.size(); ++i)
      if (pairs[i].mach == mach) byk.emplace_back(pairs[i].k, i);
    std::stable_sort(byk.begin(), byk.end());
    for (const auto& [k, i] : byk) {
      if (!t.k.empty() && t.k.back() == k) continue;  // a pair listed twice
      t.k.push_back(k);
      t.qhh.push_back(q[i].leftCols(nm));
      t.qhc.push_back(q[i].middleCols(nm, nc));
      t.qhg.push_back(q[i].rightCols(ng));
    }
    set.tables.push_back(std::move(t));
  }
  set.validate(model.source);
  return set;
}

}  // namespace ase
