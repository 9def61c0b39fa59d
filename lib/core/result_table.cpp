#include "asekit/core/result_table.hpp"

#include <stdexcept>

namespace ase {

void ResultTable::add_row(std::vector<TableCell> row) {
  if (row.size() != columns.size())
    throw std::invalid_argument("table '" + name + "': a row of " + std::to_string(row.size()) +
                                " cells for " + std::to_string(columns.size()) + " columns");
  rows.push_back(std::move(row));
}

std::size_t ResultTable::column(std::string_view column_name) const {
  std::string names;
  for (std::size_t j = 0; j < columns.size(); ++j) {
    if (columns[j].name == column_name) return j;
    names += (j ? ", " : "") + columns[j].name;
  }
  throw std::out_of_range("table '" + name + "' has no column '" + std::string(column_name) +
                          "' (columns: " + names + ")");
}

const ResultTable& ResultDocument::table(std::string_view table_name) const {
  for (const auto& t : tables)
    if (t.name == table_name) return t;
  throw std::out_of_range("no table '" + std::string(table_name) + "' in the results of " + tool);
}

}  // namespace ase
