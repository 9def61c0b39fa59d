#pragma once
/// @file
/// One BLAS thread per worker while asekit runs its own parallel loops.
///
/// Sweeps, studies and fan plots parallelize over cases with std::thread. A multi-threaded BLAS
/// (Debian's default OpenBLAS, pthread build) would then start its own threads inside every
/// worker: on a 2-core machine that is 2 x 2 threads busy-waiting on each other, and small dense
/// solves were seen to run about 100 times slower. Case-level parallelism is the better split for
/// these loops, so BLAS is asked for one thread while a guard is alive. Single large problems
/// (one 2000-state balanced truncation) keep BLAS's own threading.
///
/// The OpenBLAS control functions are looked up at run time, so any other BLAS (reference BLAS,
/// BLIS, MKL through the Debian alternatives) works unchanged: the guard then does nothing and
/// the user controls threading through that library's environment variables.

namespace ase {

/// While at least one guard exists, BLAS runs single-threaded; the thread count found before the
/// first guard is restored when the last one ends. Guards may nest and may be created on any
/// thread.
class SingleThreadedBlas {
 public:
  SingleThreadedBlas();
  ~SingleThreadedBlas();
  SingleThreadedBlas(const SingleThreadedBlas&) = delete;
  SingleThreadedBlas& operator=(const SingleThreadedBlas&) = delete;
};

/// Threads the loaded BLAS will use, or 0 when the library does not say (not OpenBLAS).
int blas_thread_count();

}  // namespace ase
