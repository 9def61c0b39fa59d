#pragma once
/// @file
/// Reading the keys of a study file (YAML, io/yaml_model.hpp load_yaml_tree) shared by the
/// study readers of the library, kinds/gust_run.hpp and kinds/root_locus_study.hpp: a key holds
/// one scalar or a list of scalars, and each list is a dimension of the grid of cases. Errors
/// name the file, line, column and key. Header-only: two small functions.

#include <string>
#include <vector>

#include "asekit/core/error.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/io/yaml_model.hpp"

namespace ase {

/// The scalar or list of scalars at JSON pointer `ptr` (whose node is `node`) as text.
/// @throws InputError for a nested mapping/list or an empty list.
inline std::vector<std::string> study_text_list(const YamlTree& y, const nlohmann::json& node,
                                                const std::string& ptr, const std::string& file) {
  std::vector<std::string> out;
  auto one = [&](const nlohmann::json& n, const std::string& p) {
    if (!n.is_string())
      throw InputError(file + ": " + y.locate(p) + ": " + p + ": expected a scalar value");
    out.push_back(n.get<std::string>());
  };
  if (node.is_array()) {
    for (std::size_t i = 0; i < node.size(); ++i) one(node[i], ptr + "/" + std::to_string(i));
  } else {
    one(node, ptr);
  }
  if (out.empty()) throw InputError(file + ": " + y.locate(ptr) + ": " + ptr + ": empty list");
  return out;
}

/// The same as numbers; `positive` requires every value > 0.
/// @throws InputError naming the value that is not a (positive) number.
inline std::vector<double> study_number_list(const YamlTree& y, const nlohmann::json& node,
                                             const std::string& ptr, const std::string& file,
                                             bool positive = true) {
  std::vector<double> out;
  const auto texts = study_text_list(y, node, ptr, file);
  for (std::size_t i = 0; i < texts.size(); ++i) {
    double v = 0;
    if (!parse_double(texts[i], v) || (positive && !(v > 0)))
      throw InputError(
          file + ": " + y.locate(node.is_array() ? ptr + "/" + std::to_string(i) : ptr) + ": " +
          ptr + ": '" + texts[i] + "' is not a " + (positive ? "positive " : "") + "number");
    out.push_back(v);
  }
  return out;
}

}  // namespace ase
