#pragma once
/// @file
/// Stopping a long computation from its progress hook. Every progress callback the library takes
/// (sweeps, studies, tuning iterations, DLM pairs, Campbell points, condition sweeps) may throw
/// Cancelled; the computation then stops at the next case boundary and the exception reaches the
/// caller unchanged: a study does not record it as a failed case, the tuning solvers stop their
/// optimizer cleanly (Ipopt: user stop, NLopt: forced stop) and rethrow it, nothing is written.
/// The Python package uses this for Ctrl-C (python/src/interrupt.hpp); a tool may do the same.

#include <string>

#include "asekit/core/error.hpp"

namespace ase {

/// The caller asked the computation to stop (thrown by a progress hook, never by the library).
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
  using Error::Error;
};

}  // namespace ase
