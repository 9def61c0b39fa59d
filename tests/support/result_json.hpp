#pragma once
/// @file
/// Reading the JSON result documents of the tools (io/result_writer.hpp: {"tool", "metadata",
/// "tables": {NAME: {"columns", "rows"}}}) in tool tests.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace ase::test {

/// The rows of table `name` (a JSON array of objects).
inline const nlohmann::json& table_rows(const nlohmann::json& doc, const std::string& name) {
  return doc.at("tables").at(name).at("rows");
}

/// The row of table `name` whose column `key` is `value`; throws when there is none.
inline const nlohmann::json& table_row(const nlohmann::json& doc, const std::string& name,
                                       const std::string& key, const std::string& value) {
  for (const auto& r : table_rows(doc, name))
    if (r.at(key).is_string() && r.at(key).get<std::string>() == value) return r;
  throw std::out_of_range("no row with " + key + " = " + value + " in table " + name);
}

}  // namespace ase::test
