#include "asekit/study/case_file.hpp"

#include <optional>

#include "asekit/core/error.hpp"

namespace ase {

namespace {

// A scalar's text; a nested list or mapping is an error.
std::string value_text(const Node& v) {
  if (!v.is_scalar()) v.fail_expected("a value (a scalar)");
  return v.text();
}

}  // namespace

CaseTable read_study_cases(const Node& cases) {
  if (!cases.is_mapping())
    cases.fail_expected("a 'cases' mapping (grid, zip, list or csv; docs/studies.md)");
  cases.keys({"grid", "zip", "list", "csv"});
  std::optional<CaseTable> all;
  for (const auto& [key, node] : cases.entries()) {
    const std::string where = node.ref().where();
    CaseTable t;
    if (key == "grid" || key == "zip") {
      if (!node.is_mapping()) node.fail_expected("a mapping of parameter names to lists");
      std::vector<StudyAxis> axes;
      for (const auto& [name, values] : node.entries()) {
        axes.push_back({name, {}});
        if (values.is_list())
          for (const Node& v : values.items()) axes.back().values.push_back(value_text(v));
        else if (values.exists())
          axes.back().values.push_back(value_text(values));
      }
      t = key == "grid" ? grid_cases(axes, where) : zip_cases(axes, where);
    } else if (key == "csv") {
      t = csv_cases(node.path(), {});
    } else {
      if (!node.is_list() || node.size() == 0 || !node[std::size_t{0}].is_mapping())
        node.fail_expected("a list of mappings (one case each)");
      const std::vector<std::string> names = node[std::size_t{0}].key_names();
      std::vector<std::vector<std::string>> rows;
      for (const Node& r : node.items()) {
        if (!r.is_mapping()) r.fail_expected("a mapping (one case)");
        rows.emplace_back();
        for (const auto& n : names) rows.back().push_back(r.has(n) ? value_text(r[n]) : "");
      }
      t = list_cases(names, rows, where);
    }
    all = all ? combine_cases(*all, t, where) : t;
  }
  if (!all) cases.fail("'cases' is empty; expected grid, zip, list or csv");
  return *all;
}

}  // namespace ase
