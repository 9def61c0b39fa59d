#include "asekit/core/sweep_range.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "asekit/core/error.hpp"

namespace ase {
namespace {

std::vector<std::string_view> split(std::string_view text, char sep) {
  std::vector<std::string_view> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find(sep, begin);
    parts.push_back(text.substr(begin, end == std::string_view::npos ? end : end - begin));
    if (end == std::string_view::npos) break;
    begin = end + 1;
  }
  return parts;
}

double parse_field(std::string_view field, std::string_view label, std::string_view text,
                   std::string_view what) {
  double v = 0.0;
  const auto* first = field.data();
  const auto* last = field.data() + field.size();
  auto [ptr, ec] = std::from_chars(first, last, v);
  if (field.empty() || ec != std::errc() || ptr != last || !std::isfinite(v)) {
    throw InputError(std::string(what) + " '" + std::string(text) + "': " + std::string(label) +
                     " '" + std::string(field) + "' is not a finite number");
  }
  return v;
}

/// Digits after the point of a plain decimal ("-0.05" -> 2, "3" -> 0); -1 for other syntax.
int decimal_digits(std::string_view field) {
  std::size_t i = (!field.empty() && (field[0] == '-' || field[0] == '+')) ? 1 : 0;
  int digits = -1, integer = 0;
  for (; i < field.size(); ++i) {
    const char c = field[i];
    if (c == '.' && digits < 0) {
      digits = 0;
    } else if (c >= '0' && c <= '9') {
      if (digits >= 0)
        ++digits;
      else
        ++integer;
    } else {
      return -1;
    }
  }
  if (integer + std::max(digits, 0) == 0) return -1;
  return std::max(digits, 0) <= 15 ? std::max(digits, 0) : -1;
}

[[noreturn]] void fail(std::string_view what, std::string_view text, const std::string& why) {
  throw InputError(std::string(what) + " '" + std::string(text) + "': " + why);
}

}  // namespace

std::vector<double> SweepRange::values() const {
  std::vector<double> out;
  if (start == stop) return {start};
  if (!logarithmic) {
    const double count = (stop - start) / step;
    const auto n = static_cast<std::size_t>(std::floor(count + 1e-9));
    out.reserve(n + 1);
    // Exact decimals: S + i H in integers (|.| < 2^53, so exact), one correctly rounded division.
    const double scale = decimals >= 0 ? std::pow(10.0, decimals) : 0.0;
    const double s = std::round(start * scale), h = std::round(step * scale);
    const bool exact = decimals >= 0 && std::abs(s) + static_cast<double>(n) * std::abs(h) < 0x1p53;
    for (std::size_t i = 0; i <= n; ++i)
      out.push_back(exact ? (s + static_cast<double>(i) * h) / scale
                          : start + static_cast<double>(i) * step);
    if (std::abs(out.back() - stop) <= 1e-9 * std::abs(step)) out.back() = stop;
  } else {
    const double count = std::log(stop / start) / std::log(step);
    const auto n = static_cast<std::size_t>(std::floor(count + 1e-9));
    out.reserve(n + 1);
    for (std::size_t i = 0; i <= n; ++i) {
      out.push_back(start * std::pow(step, static_cast<double>(i)));
    }
    if (std::abs(std::log(out.back() / stop)) <= 1e-9 * std::abs(std::log(step))) out.back() = stop;
  }
  return out;
}

SweepRange parse_sweep_range(std::string_view text, bool logarithmic, std::string_view what,
                             std::string_view default_name, std::size_t max_points) {
  SweepRange r;
  r.logarithmic = logarithmic;
  std::string_view body = text;
  const std::size_t eq = text.find('=');
  if (eq != std::string_view::npos) {
    r.name = std::string(text.substr(0, eq));
    body = text.substr(eq + 1);
    if (r.name.empty())
      fail(what, text, "empty parameter name before '=' (expected NAME=START:STEP:STOP)");
  } else if (!default_name.empty()) {
    r.name = std::string(default_name);
  } else {
    fail(what, text, "expected NAME=START:STEP:STOP");
  }
  const auto fields = split(body, ':');
  if (fields.size() != 3) {
    fail(what, text,
         "expected START:STEP:STOP (three numbers separated by ':'), found " +
             std::to_string(fields.size()) + " field(s)");
  }
  r.start = parse_field(fields[0], "START", text, what);
  r.step = parse_field(fields[1], logarithmic ? "STEP (ratio)" : "STEP", text, what);
  r.stop = parse_field(fields[2], "STOP", text, what);
  if (!logarithmic) {
    const int ds = decimal_digits(fields[0]), dh = decimal_digits(fields[1]);
    r.decimals = ds < 0 || dh < 0 ? -1 : std::max(ds, dh);
    if (r.step == 0.0) fail(what, text, "STEP is zero (expected a non-zero step towards STOP)");
    if (r.start != r.stop && (r.stop - r.start) * r.step < 0.0) {
      fail(what, text,
           "STEP " + std::string(fields[1]) + " points away from STOP (expected a " +
               (r.stop > r.start ? "positive" : "negative") + " step)");
    }
  } else {
    if (r.start == 0.0 || r.stop == 0.0 || (r.start < 0.0) != (r.stop < 0.0)) {
      fail(what, text, "a logarithmic range needs START and STOP non-zero and of the same sign");
    }
    if (r.step <= 0.0 || r.step == 1.0) {
      fail(what, text,
           "with --log STEP is a ratio between successive values: expected > 0 and != 1, found " +
               std::string(fields[1]));
    }
    if (r.start != r.stop && (std::abs(r.stop) > std::abs(r.start)) != (r.step > 1.0)) {
      fail(what, text,
           "ratio " + std::string(fields[1]) + " moves away from STOP (expected a ratio " +
               (std::abs(r.stop) > std::abs(r.start) ? "> 1" : "< 1") + ")");
    }
  }
  const double count =
      logarithmic ? std::log(r.stop / r.start) / std::log(r.step) : (r.stop - r.start) / r.step;
  if (count + 1.0 > static_cast<double>(max_points)) {
    // A count beyond 64-bit integers (START:1e-300:STOP) in three significant digits.
    std::string n;
    if (count + 1.0 < 1e15) {
      n = std::to_string(static_cast<long long>(count + 1.0));
    } else {
      char buf[32];
      const auto r =
          std::to_chars(buf, buf + sizeof buf, count + 1.0, std::chars_format::general, 3);
      n.assign(buf, r.ptr);
    }
    fail(what, text,
         "the range has " + n + " values, more than the limit of " + std::to_string(max_points));
  }
  return r;
}

std::vector<double> parse_point_count_range(std::string_view text, bool logarithmic,
                                            std::string_view what) {
  const auto fields = split(text, ':');
  if (fields.size() != 3) {
    fail(what, text,
         "expected START:STOP:N (three fields separated by ':'), found " +
             std::to_string(fields.size()) + " field(s)");
  }
  const double a = parse_field(fields[0], "START", text, what);
  const double b = parse_field(fields[1], "STOP", text, what);
  const double nd = parse_field(fields[2], "N", text, what);
  if (nd < 2.0 || nd != std::floor(nd) || nd > 1e7) {
    fail(what, text,
         "N must be an integer >= 2 (number of points, both ends included), found " +
             std::string(fields[2]));
  }
  if (!(b > a)) fail(what, text, "STOP must be greater than START");
  if (logarithmic && a <= 0.0) fail(what, text, "logarithmic spacing needs START > 0");
  const auto n = static_cast<std::size_t>(nd);
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n - 1);
    out[i] = logarithmic ? a * std::pow(b / a, t) : a + t * (b - a);
  }
  out.back() = b;
  return out;
}

}  // namespace ase
