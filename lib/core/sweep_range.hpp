#pragma once
/// @file
/// Parameter ranges of the sweep tools: `START:STEP:STOP`, linear or logarithmic.

#include <string>
#include <string_view>
#include <vector>

namespace ase {

/// A swept parameter's values.
///
/// Linear: p_i = START + i STEP, i = 0, 1, ... while p_i does not pass STOP (a last point within
/// 1e-9 STEP of STOP is snapped onto STOP, so 0:0.1:1 ends at exactly 1). When START and STEP
/// were written as plain decimals (`decimals` >= 0, set by parse_sweep_range), p_i is the double
/// nearest to the exact decimal START + i STEP, computed as (S + i H) / 10^d with the integers
/// S = START 10^d, H = STEP 10^d: 0:0.05:1 gives 0.15, not 0.15000000000000002, and the values
/// print as they were meant.
/// Logarithmic: p_i = START FACTOR^i with FACTOR = STEP (a ratio, not a difference), same rule;
/// START and STOP must be non-zero and of the same sign.
struct SweepRange {
  std::string name;  ///< parameter name ("gain", "V", ...)
  double start = 0.0;
  double step = 0.0;  ///< difference (linear) or ratio (logarithmic)
  double stop = 0.0;
  bool logarithmic = false;
  /// Digits after the decimal point of START and STEP (the larger), when both are plain decimals
  /// (no exponent, at most 15 digits after the point); -1: unknown, values by floating point.
  int decimals = -1;

  /// Every value of the range, START first. START == STOP gives one value.
  std::vector<double> values() const;
};

/// Parses `NAME=START:STEP:STOP` (or `START:STEP:STOP` when `default_name` is given and the text
/// has no '='). Numbers use parse_double-style syntax (no locale).
/// @throws InputError naming `what` (the option, e.g. "--sweep") and the text when a field is not
/// a number, a step is zero (or a ratio is 1 or <= 0), the step points away from STOP, the range
/// holds more than `max_points` values, or a logarithmic range includes zero or changes sign.
SweepRange parse_sweep_range(std::string_view text, bool logarithmic, std::string_view what,
                             std::string_view default_name = "", std::size_t max_points = 10000000);

/// Parses `START:STOP:N` (N >= 2 points, both ends included) as used by --freq; logarithmic
/// spacing when `logarithmic` (START, STOP > 0). @throws InputError as parse_sweep_range.
std::vector<double> parse_point_count_range(std::string_view text, bool logarithmic,
                                            std::string_view what);

}  // namespace ase
