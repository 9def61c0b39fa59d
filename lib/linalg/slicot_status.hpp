#pragma once
/// @file
/// Outcome of one SLICOT call: the routine, its INFO and IWARN codes and what they mean.

#include <string>

namespace ase {

/// Status of a SLICOT routine. `info` < 0 means an illegal argument (a bug in the wrapper,
/// never the user's fault); `info` > 0 a numerical failure that `message` explains in words
/// taken from the routine's documentation; `iwarn` > 0 a warning (message says which).
struct Status {
  std::string routine;  ///< "AB09AD", ...
  int info = 0;
  int iwarn = 0;
  std::string message;  ///< empty when info == 0 and iwarn == 0
  bool ok() const { return info == 0; }
};

}  // namespace ase
