#pragma once
/// @file
/// Small CSV tables with a header line (internal to lib/aero: GAF data, strip stations, mode
/// shapes). '#' lines and blank lines are skipped; errors give file and line.

#include <filesystem>
#include <string>
#include <vector>

namespace ase::aero_detail {

struct CsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  ///< 1-based line of each row

  /// Index of a header column; InputError naming the file and the columns found.
  std::size_t column(const std::string& name) const;
  bool has_column(const std::string& name) const;
  double number(std::size_t row, std::size_t col) const;  ///< InputError with line
  const std::string& text(std::size_t row, std::size_t col) const { return rows[row][col]; }
};

CsvTable read_csv_table(const std::filesystem::path& path);

}  // namespace ase::aero_detail
