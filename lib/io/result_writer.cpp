#include "asekit/io/result_writer.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

#include "asekit/core/error.hpp"
#include "asekit/io/atomic_file.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/io/text_fields.hpp"

namespace ase {

namespace {

/// A cell as text: numbers shortest round-trip, NaN and missing as "" (the caller decides how
/// an empty cell is shown), booleans true/false.
std::string cell_text(const TableCell& c, const ResultTable& t, std::size_t row, std::size_t col) {
  if (std::holds_alternative<std::monostate>(c)) return "";
  if (const auto* d = std::get_if<double>(&c)) {
    if (std::isnan(*d)) return "";
    if (std::isinf(*d))
      throw InputError("table '" + t.name + "', column '" + t.columns[col].name + "', row " +
                       std::to_string(row + 1) +
                       ": found an infinite value, expected a finite "
                       "number (the analysis diverged)");
    return format_double(*d);
  }
  if (const auto* i = std::get_if<long long>(&c)) return std::to_string(*i);
  if (const auto* b = std::get_if<bool>(&c)) return *b ? "true" : "false";
  return std::get<std::string>(c);
}

bool is_missing(const TableCell& c) {
  if (std::holds_alternative<std::monostate>(c)) return true;
  const auto* d = std::get_if<double>(&c);
  return d && std::isnan(*d);
}

void write_csv_table(std::ostream& out, const ResultTable& t) {
  for (std::size_t j = 0; j < t.columns.size(); ++j)
    out << (j ? "," : "") << csv_quote(t.columns[j].name);
  out << '\n';
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    for (std::size_t j = 0; j < t.columns.size(); ++j) {
      const TableCell& c = t.rows[r][j];
      const std::string s = cell_text(c, t, r, j);
      out << (j ? "," : "") << (std::holds_alternative<std::string>(c) ? csv_quote(s) : s);
    }
    out << '\n';
  }
}

void write_text_table(std::ostream& out, const ResultTable& t) {
  const std::size_t n = t.columns.size();
  std::vector<std::vector<std::string>> cells(t.rows.size(), std::vector<std::string>(n));
  std::vector<std::size_t> width(n, 0);
  bool any_unit = false;
  for (std::size_t j = 0; j < n; ++j) {
    width[j] = std::max(t.columns[j].name.size(), t.columns[j].unit.size() + 2);
    any_unit = any_unit || !t.columns[j].unit.empty();
  }
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    for (std::size_t j = 0; j < n; ++j) {
      const TableCell& c = t.rows[r][j];
      cells[r][j] = is_missing(c) ? "-" : cell_text(c, t, r, j);
      width[j] = std::max(width[j], cells[r][j].size());
    }
  auto line = [&](const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t j = 0; j < n; ++j) {
      std::string f = v[j];
      f.resize(width[j], ' ');
      s += (j ? "  " : "") + f;
    }
    while (!s.empty() && s.back() == ' ') s.pop_back();
    out << s << '\n';
  };
  std::vector<std::string> names(n), units(n);
  for (std::size_t j = 0; j < n; ++j) {
    names[j] = t.columns[j].name;
    units[j] = t.columns[j].unit.empty() ? "" : "[" + t.columns[j].unit + "]";
  }
  line(names);
  if (any_unit) line(units);
  for (const auto& row : cells) line(row);
}

void write_json_document(std::ostream& out, const ResultDocument& doc) {
  out << "{\"tool\": " << json_quote(doc.tool) << ",\n \"metadata\": {";
  for (std::size_t k = 0; k < doc.metadata.size(); ++k)
    out << (k ? ", " : "") << json_quote(doc.metadata[k].first) << ": "
        << json_quote(doc.metadata[k].second);
  out << "},\n \"tables\": {";
  for (std::size_t k = 0; k < doc.tables.size(); ++k) {
    const ResultTable& t = doc.tables[k];
    out << (k ? ",\n  " : "\n  ") << json_quote(t.name) << ": {\"columns\": [";
    for (std::size_t j = 0; j < t.columns.size(); ++j)
      out << (j ? ", " : "") << "{\"name\": " << json_quote(t.columns[j].name)
          << ", \"unit\": " << json_quote(t.columns[j].unit) << "}";
    out << "],\n   \"rows\": [";
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      out << (r ? ",\n    " : "\n    ") << "{";
      for (std::size_t j = 0; j < t.columns.size(); ++j) {
        const TableCell& c = t.rows[r][j];
        const std::string s = cell_text(c, t, r, j);
        out << (j ? ", " : "") << json_quote(t.columns[j].name) << ": "
            << (is_missing(c)                            ? std::string("null")
                : std::holds_alternative<std::string>(c) ? json_quote(s)
                                                         : s);
      }
      out << "}";
    }
    out << "]}";
  }
  out << "}}\n";
}

void write_csv_stream(std::ostream& out, const ResultDocument& doc) {
  for (std::size_t k = 0; k < doc.tables.size(); ++k) {
    if (k) out << "\n# " << doc.tables[k].name << '\n';
    write_csv_table(out, doc.tables[k]);
  }
}

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

OutputFormat resolve_output_format(std::string_view format, const std::filesystem::path& output,
                                   OutputFormat fallback) {
  if (!format.empty()) {
    if (format == "table" || format == "text") return OutputFormat::text;
    if (format == "csv") return OutputFormat::csv;
    if (format == "json") return OutputFormat::json;
    throw InputError("--format: found '" + std::string(format) +
                     "', expected one of table, csv, json");
  }
  if (output.empty()) return fallback;
  const std::string ext = lower(output.extension().string());
  if (ext == ".csv") return OutputFormat::csv;
  if (ext == ".json") return OutputFormat::json;
  return OutputFormat::text;
}

void write_result(std::ostream& out, const ResultDocument& doc, OutputFormat format) {
  // Formatting first, so an infinite value leaves the stream untouched.
  std::ostringstream s;
  switch (format) {
    case OutputFormat::json:
      write_json_document(s, doc);
      break;
    case OutputFormat::csv:
      write_csv_stream(s, doc);
      break;
    case OutputFormat::text:
      for (std::size_t k = 0; k < doc.tables.size(); ++k) {
        if (doc.tables.size() > 1) s << (k ? "\n" : "") << doc.tables[k].name << ":\n";
        write_text_table(s, doc.tables[k]);
      }
      break;
  }
  out << s.str();
}

std::filesystem::path csv_table_path(const std::filesystem::path& output, const ResultDocument& doc,
                                     std::size_t index) {
  if (index == 0) return output;
  std::filesystem::path p = output;
  return p.replace_filename(output.stem().string() + "." + doc.tables.at(index).name + ".csv");
}

void write_result(const std::filesystem::path& output, const ResultDocument& doc,
                  OutputFormat format, std::ostream& stdout_stream) {
  if (output.empty()) {
    write_result(stdout_stream, doc, format);
    return;
  }
  if (format != OutputFormat::csv || doc.tables.size() <= 1) {
    std::ostringstream s;
    write_result(s, doc, format);
    write_text_atomically(output, [&](std::ostream& f) { f << s.str(); });
    return;
  }
  // Every table is formatted before the first file is replaced, so bad values write nothing.
  std::vector<std::string> texts;
  for (const auto& t : doc.tables) {
    std::ostringstream s;
    write_csv_table(s, t);
    texts.push_back(s.str());
  }
  // The main file and its sidecars all or nothing: a sidecar that cannot be written leaves
  // no new file (io/atomic_file.hpp).
  OutputTransaction files;
  for (std::size_t k = 0; k < texts.size(); ++k)
    write_text_atomically(csv_table_path(output, doc, k), [&](std::ostream& f) { f << texts[k]; });
  files.commit();
}

}  // namespace ase
