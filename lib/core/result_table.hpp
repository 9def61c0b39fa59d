#pragma once
/// @file
/// The one result-table type (root loci, crossings, gust RMS rows, modes, tuning reports): named
/// columns with units, rows of numbers, integers, text or booleans. The library's analyses
/// return their tabular results as ResultTables and io/result_writer.hpp writes them, so a
/// column is spelled, ordered and formatted the same way in every tool (docs/tools.md, "Result
/// tables") and in the Python package.
///
/// Formats written by io/result_writer.hpp:
/// - text: one aligned table per table, the units in brackets under the names;
/// - CSV: RFC 4180 (a field with a comma, a quote or a line break is quoted), one header line
///   of names, no comment lines, so `pandas.read_csv` and `numpy.genfromtxt(names=True)` read
///   it as it is. A document with several tables writes the first to the named file and each
///   further table to `STEM.TABLE.csv` beside it (locus.csv, locus.crossings.csv); on stdout
///   the tables follow one another, each after a blank line and its name on a line `# TABLE`.
/// - JSON: `{"tool": ..., "metadata": {...}, "tables": {NAME: {"columns": [{"name", "unit"}],
///   "rows": [{NAME: value, ...}, ...]}}}`; `pandas.DataFrame(doc["tables"][NAME]["rows"])`.
/// Numbers are written in their shortest round-trip form (io/number_format.hpp); NaN is written
/// as an empty CSV field and as JSON null (a missing value, such as the damping of a pole at
/// the origin), infinities are refused.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace ase {

/// One cell. `std::monostate` is a missing value (empty CSV field, JSON null).
using TableCell = std::variant<std::monostate, double, long long, std::string, bool>;

struct TableColumn {
  std::string name;  ///< snake_case, the vocabulary of docs/tools.md (freq_hz, damping, ...)
  std::string unit;  ///< "" for dimensionless or text columns, else "Hz", "m/s", "rad/s", ...
};

/// A table with a name (the JSON key and the CSV sidecar suffix).
struct ResultTable {
  std::string name;
  std::vector<TableColumn> columns;
  std::vector<std::vector<TableCell>> rows;

  ResultTable() = default;
  ResultTable(std::string table_name, std::vector<TableColumn> cols)
      : name(std::move(table_name)), columns(std::move(cols)) {}

  /// Appends a row. Throws std::invalid_argument when its size is not the column count (a
  /// programming error of the caller, not bad input).
  void add_row(std::vector<TableCell> row);
  /// Index of column `name`; throws std::out_of_range naming the columns when there is none.
  std::size_t column(std::string_view column_name) const;
};

/// What a tool writes: its name, metadata (inputs, operating point, notes) and its tables, the
/// first being the main one.
struct ResultDocument {
  std::string tool;
  std::vector<std::pair<std::string, std::string>> metadata;
  std::vector<ResultTable> tables;

  /// The table called `name`; throws std::out_of_range when there is none.
  const ResultTable& table(std::string_view table_name) const;
};

}  // namespace ase
