#pragma once
/// @file
/// The one record and table of a crossing of the imaginary axis by an eigenvalue branch, as every
/// sweep reports it (ase-rlocus, ase-flutter; docs/tools.md "Crossings"): where a branch's
/// damping changes sign, at which parameter value and frequency, and in which direction.
///
/// Table `crossings` (crossing_table), one row per crossing in sweep order:
///   parameter     text   name of the swept parameter ("gain", "V", "velocity", "rotor_speed")
///   value         number its value at Re lambda = 0 (bracketing search)
///   branch        int    1-based branch number (column of the sweep's branches)
///   branch_name   text   mode name where the sweep has one (p-k), else missing
///   freq_hz       Hz     omega / 2 pi (= |lambda| / 2 pi there, Re lambda being 0)
///   omega         rad/s  |Im lambda| at the crossing
///   direction     text   to_unstable (Re lambda goes from < 0 to > 0 along the sweep) or
///                        to_stable
///   kind          text   flutter (oscillatory) or divergence (real root through 0) where the
///                        sweep classifies it (aeroelastic), else missing
///   bracket_low, bracket_high  number  final bracket of the search, where the sweep keeps it

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "asekit/core/result_table.hpp"

namespace ase {

struct AxisCrossing {
  std::string parameter;    ///< name of the swept parameter
  double value = 0.0;       ///< parameter value where Re lambda = 0
  int branch = 0;           ///< 1-based branch number
  std::string branch_name;  ///< empty: none
  double omega = 0.0;       ///< |Im lambda| at the crossing, rad/s
  int direction = 0;        ///< +1 becomes unstable, -1 becomes stable
  std::string kind;         ///< "flutter", "divergence" or empty
  double bracket_low = std::numeric_limits<double>::quiet_NaN();   ///< NaN: not kept
  double bracket_high = std::numeric_limits<double>::quiet_NaN();  ///< NaN: not kept
  /// omega / (2 pi), Hz.
  double frequency_hz() const;
};

/// "to_unstable" for direction > 0, else "to_stable".
std::string_view crossing_direction_name(int direction);

/// The table `crossings` above; `value_unit` is the unit of the swept parameter ("" when none).
/// Cost: linear in the crossings; throws nothing but std::bad_alloc.
ResultTable crossing_table(const std::vector<AxisCrossing>& crossings,
                           const std::string& value_unit = "");

}  // namespace ase
