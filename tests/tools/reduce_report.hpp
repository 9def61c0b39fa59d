#pragma once
// ase-reduce's JSON report (tables summary, hsv, modes; docs/reduce.md "Tool") as one flat
// object for the tool tests: the first summary row's fields, "hsv" the Hankel singular values
// in order, "modes" the modes rows and "plants" every summary row.
#include <nlohmann/json.hpp>

namespace ase::test {

inline nlohmann::json flat_reduce_report(const nlohmann::json& doc) {
  const auto& tables = doc.at("tables");
  nlohmann::json j = tables.at("summary").at("rows").at(0);
  j["plants"] = tables.at("summary").at("rows");
  j["hsv"] = nlohmann::json::array();
  if (tables.contains("hsv"))
    for (const auto& row : tables.at("hsv").at("rows")) j["hsv"].push_back(row.at("hsv"));
  if (tables.contains("modes")) j["modes"] = tables.at("modes").at("rows");
  return j;
}

}  // namespace ase::test
