#include "asekit/study/case_table.hpp"

#include <fstream>
#include <set>

#include "asekit/core/error.hpp"
#include "asekit/io/text_fields.hpp"

namespace ase {


namespace {

void check_names(const std::vector<std::string>& names, const std::string& where) {
  std::set<std::string> seen;
  for (const auto& n : names) {
    if (n.empty()) throw InputError(where + ": a parameter without a name");
    if (n == "case" || n == "error")
      throw InputError(where + ": parameter name '" + n +
                       "' is reserved (the result table's own columns are case and error)");
    if (!seen.insert(n).second) throw InputError(where + ": parameter '" + n + "' given twice");
  }
}

void check_value(const std::string& v, const std::string& name, const std::string& where) {
  if (v.find_first_of("\r\n") != std::string::npos)
    throw InputError(where + ": parameter '" + name +
                     "': a value holds a line break (one case is one line of the table)");
}

void check_axes(const std::vector<StudyAxis>& axes, const std::string& where) {
  if (axes.empty()) throw InputError(where + ": no parameters (expected at least one list)");
  std::vector<std::string> names;
  for (const auto& a : axes) {
    names.push_back(a.name);
    if (a.values.empty())
      throw InputError(where + ": parameter '" + a.name +
                       "' has zero values (a study needs at least one point per parameter)");
    for (const auto& v : a.values) check_value(v, a.name, where);
  }
  check_names(names, where);
}

}  // namespace

std::size_t CaseTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw InputError("study: no parameter '" + name + "' (parameters: " + list + ")");
}

bool CaseTable::has(const std::string& name) const {
  for (const auto& n : names)
    if (n == name) return true;
  return false;
}

const std::string& CaseTable::value(std::size_t k, const std::string& name) const {
  return cases.at(k)[column(name)];
}

CaseTable grid_cases(const std::vector<StudyAxis>& axes, const std::string& where) {
  check_axes(axes, where);
  CaseTable t;
  std::size_t n = 1;
  for (const auto& a : axes) {
    t.names.push_back(a.name);
    n *= a.values.size();
  }
  t.cases.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<std::string> row(axes.size());
    std::size_t rest = k;
    for (std::size_t i = axes.size(); i-- > 0;) {
      row[i] = axes[i].values[rest % axes[i].values.size()];
      rest /= axes[i].values.size();
    }
    t.cases.push_back(std::move(row));
  }
  return t;
}

CaseTable zip_cases(const std::vector<StudyAxis>& axes, const std::string& where) {
  check_axes(axes, where);
  CaseTable t;
  const std::size_t n = axes.front().values.size();
  for (const auto& a : axes) {
    if (a.values.size() != n)
      throw InputError(where + ": zip lists of unequal length: '" + axes.front().name + "' has " +
                       std::to_string(n) + " values, '" + a.name + "' has " +
                       std::to_string(a.values.size()) + " (expected the same number)");
    t.names.push_back(a.name);
  }
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<std::string> row;
    for (const auto& a : axes) row.push_back(a.values[k]);
    t.cases.push_back(std::move(row));
  }
  return t;
}

CaseTable list_cases(std::vector<std::string> names, std::vector<std::vector<std::string>> rows,
                     const std::string& where) {
  if (names.empty()) throw InputError(where + ": no parameters");
  check_names(names, where);
  if (rows.empty()) throw InputError(where + ": zero cases listed");
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].size() != names.size())
      throw InputError(where + ": case " + std::to_string(k + 1) + " has " +
                       std::to_string(rows[k].size()) + " values, expected " +
                       std::to_string(names.size()));
    for (std::size_t i = 0; i < names.size(); ++i) check_value(rows[k][i], names[i], where);
  }
  return CaseTable{std::move(names), std::move(rows)};
}

CaseTable csv_cases(const std::filesystem::path& file, const std::vector<std::string>& required) {
  std::ifstream in(file);
  const std::string f = file.string();
  if (!in) throw InputError(f + ": cannot open the CSV table of cases");
  std::string line;
  std::vector<std::string> header, fields;
  int lineno = 0;
  while (header.empty() && std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (!split_csv_line(line, header))
      throw InputError(f + ": line " + std::to_string(lineno) + ": unterminated quote");
  }
  if (header.empty()) throw InputError(f + ": empty (expected a header line of parameter names)");
  check_names(header, f + ": header");
  for (const auto& r : required) {
    bool found = false;
    for (const auto& h : header) found = found || h == r;
    if (!found) {
      std::string list;
      for (const auto& h : header) list += (list.empty() ? "" : ", ") + h;
      throw InputError(f + ": missing column '" + r + "' (columns found: " + list + ")");
    }
  }
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (!split_csv_line(line, fields))
      throw InputError(f + ": line " + std::to_string(lineno) + ": unterminated quote");
    if (fields.size() != header.size())
      throw InputError(f + ": line " + std::to_string(lineno) + ": " +
                       std::to_string(fields.size()) + " fields, expected " +
                       std::to_string(header.size()) + " (the header's columns)");
    rows.push_back(fields);
  }
  if (rows.empty()) throw InputError(f + ": zero cases (only a header line)");
  return CaseTable{std::move(header), std::move(rows)};
}

CaseTable combine_cases(const CaseTable& a, const CaseTable& b, const std::string& where) {
  CaseTable t;
  t.names = a.names;
  t.names.insert(t.names.end(), b.names.begin(), b.names.end());
  check_names(t.names, where);
  for (const auto& ra : a.cases)
    for (const auto& rb : b.cases) {
      auto row = ra;
      row.insert(row.end(), rb.begin(), rb.end());
      t.cases.push_back(std::move(row));
    }
  return t;
}

}  // namespace ase
