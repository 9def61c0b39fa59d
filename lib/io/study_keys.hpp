#pragma once
/// @file
/// Reading the keys of a study file (YAML or JSON, io/document.hpp) shared by the study readers
/// of the library, kinds/gust_run.hpp and kinds/root_locus_study.hpp: a key holds one scalar or
/// a list of scalars, and each list is a dimension of the grid of cases. Errors are io's one
/// message format "file:line:col: key '/a/b': found X, expected Y". Header-only: two small
/// functions.

#include <string>
#include <vector>

#include "asekit/io/document.hpp"

namespace ase {

/// The scalar or list of scalars at `node` as text.
/// @throws InputError for a mapping, a nested list or mapping, or an empty list.
inline std::vector<std::string> study_text_list(const Node& node) {
  std::vector<std::string> out;
  if (node.is_list()) {
    for (const Node& e : node.items()) {
      if (!e.is_scalar()) e.fail_expected("a value (a scalar)");
      out.push_back(e.text());
    }
  } else {
    if (!node.is_scalar()) node.fail_expected("a value or a list of values");
    out.push_back(node.text());
  }
  if (out.empty()) node.fail_expected("a value or a non-empty list of values");
  return out;
}

/// The same as numbers; `positive` requires every value > 0.
/// @throws InputError naming the value that is not a (positive) number.
inline std::vector<double> study_number_list(const Node& node, bool positive = true) {
  std::vector<double> out;
  study_text_list(node);  // the shape errors
  const std::vector<Node> items = node.is_list() ? node.items() : std::vector<Node>{node};
  for (const Node& e : items) {
    const double v = e.number();
    if (positive && !(v > 0)) e.fail_expected("a positive number");
    out.push_back(v);
  }
  return out;
}

}  // namespace ase
