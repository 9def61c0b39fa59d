#include "asekit/core/signal.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include "asekit/core/error.hpp"
#include "asekit/core/limits.hpp"

namespace ase {

std::string_view to_string(Frame f) { return f == Frame::fixed ? "fixed" : "rotating"; }

std::string_view to_string(StateKind k) {
  switch (k) {
    case StateKind::displacement:
      return "displacement";
    case StateKind::rate:
      return "rate";
    case StateKind::none:
      break;
  }
  return "none";
}

Frame frame_from_string(std::string_view s) {
  if (s == "fixed") return Frame::fixed;
  if (s == "rotating") return Frame::rotating;
  throw InputError("frame '" + std::string(s) + "': expected 'fixed' or 'rotating'");
}

StateKind state_kind_from_string(std::string_view s) {
  if (s == "none" || s.empty()) return StateKind::none;
  if (s == "displacement") return StateKind::displacement;
  if (s == "rate") return StateKind::rate;
  throw InputError("state kind '" + std::string(s) +
                   "': expected 'none', 'displacement' or 'rate'");
}

SignalList default_signals(std::string_view prefix, std::int64_t n) {
  check_size(SizeLimit::signals, n, "default names " + std::string(prefix) + "1..");
  SignalList list(static_cast<size_t>(std::max<std::int64_t>(n, 0)));
  for (std::int64_t i = 0; i < n; ++i)
    list[static_cast<size_t>(i)].name = std::string(prefix) + std::to_string(i + 1);
  return list;
}

int find_signal(const SignalList& list, std::string_view name) {
  for (size_t i = 0; i < list.size(); ++i)
    if (list[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {

std::string suggestion_text(const SignalList& list, std::string_view name) {
  auto close = close_matches(list, name);
  if (close.empty()) return " (the model has none)";
  std::string s = "; closest: ";
  for (size_t i = 0; i < close.size(); ++i) s += (i ? ", '" : "'") + close[i] + "'";
  return s;
}

size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t up = row[j];
      size_t sub = diag + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, sub});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

int require_signal(const SignalList& list, std::string_view name, std::string_view what) {
  int i = find_signal(list, name);
  if (i < 0)
    throw SignalError("unknown " + std::string(what) + " '" + std::string(name) + "'" +
                      suggestion_text(list, name));
  return i;
}

bool glob_match(std::string_view p, std::string_view t) {
  size_t pi = 0, ti = 0, star = std::string_view::npos, mark = 0;
  while (ti < t.size()) {
    // '*' first: a pattern star is a wildcard even against a literal '*' in a name (one read
    // from a file may hold one).
    if (pi < p.size() && p[pi] == '*') {
      star = pi++;
      mark = ti;
    } else if (pi < p.size() && (p[pi] == '?' || p[pi] == t[ti])) {
      ++pi;
      ++ti;
    } else if (star != std::string_view::npos) {
      pi = star + 1;
      ti = ++mark;
    } else {
      return false;
    }
  }
  while (pi < p.size() && p[pi] == '*') ++pi;
  return pi == p.size();
}

std::vector<int> select_signals(const SignalList& list, std::string_view selection,
                                std::string_view what) {
  std::vector<int> out;
  if (selection.empty()) {
    for (size_t i = 0; i < list.size(); ++i) out.push_back(static_cast<int>(i));
    return out;
  }
  std::set<int> seen;
  size_t start = 0;
  while (start <= selection.size()) {
    size_t comma = selection.find(',', start);
    if (comma == std::string_view::npos) comma = selection.size();
    std::string_view item = selection.substr(start, comma - start);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (!item.empty()) {
      bool any = false;
      bool is_pattern = item.find_first_of("*?") != std::string_view::npos;
      for (size_t i = 0; i < list.size(); ++i) {
        bool hit = is_pattern ? glob_match(item, list[i].name) : list[i].name == item;
        if (hit) {
          any = true;
          if (seen.insert(static_cast<int>(i)).second) out.push_back(static_cast<int>(i));
        }
      }
      if (!any && item != "*")  // '*' means "all", also when there are none
        throw SignalError("no " + std::string(what) + " matches '" + std::string(item) + "'" +
                          suggestion_text(list, item));
    }
    start = comma + 1;
  }
  return out;
}

std::vector<std::string> close_matches(const SignalList& list, std::string_view name, int count) {
  std::vector<std::pair<size_t, std::string>> scored;
  for (const auto& s : list) scored.emplace_back(edit_distance(name, s.name), s.name);
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (size_t i = 0; i < scored.size() && static_cast<int>(i) < count; ++i)
    out.push_back(scored[i].second);
  return out;
}

void require_unique_names(const SignalList& list, std::string_view what) {
  std::set<std::string_view> names;
  for (const auto& s : list)
    if (!names.insert(s.name).second)
      throw InputError("duplicate " + std::string(what) + " name '" + s.name + "'");
}

}  // namespace ase
