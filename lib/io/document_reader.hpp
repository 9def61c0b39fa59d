#pragma once
/// @file
/// Access by JSON pointer ("/aero/strip_theory/semichord") to a file read with io/document.hpp,
/// for readers that address many keys by path (the GAF, fit and aeroelastic model files). Every
/// error is io's one message format "file:line:col: key '/a/b': found X, expected Y" (at the
/// enclosing mapping when the key is absent), and keys() makes a misspelled key an error. A
/// reader that walks the tree node by node uses Node (document.hpp) directly.
/// Cost: each access walks the pointer from the top (O(depth x keys per level)).

#include <Eigen/Dense>
#include <algorithm>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "asekit/core/error.hpp"
#include "asekit/io/document.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

struct DocumentReader {
  using Matrix = Eigen::MatrixXd;
  Document doc;

  /// The node at a JSON pointer ("" or "/" = the top level); absent when a step is missing.
  /// With `strict`, a step into a value that is not a list or mapping throws (the message
  /// names the value found).
  Node node(const std::string& ptr, bool strict = true) const {
    Node n = doc.root();
    std::size_t pos = 1;
    while (pos <= ptr.size() && ptr.size() > 1) {
      const std::size_t end = std::min(ptr.find('/', pos), ptr.size());
      const std::string step = ptr.substr(pos, end - pos);
      pos = end + 1;
      if (n.is_list()) {
        const bool digits =
            !step.empty() && step.find_first_not_of("0123456789") == std::string::npos;
        if (digits && std::stoul(step) < n.size()) {
          n = n[static_cast<std::size_t>(std::stoul(step))];
          continue;
        }
        if (strict) n.fail_expected("a mapping with the key '" + step + "'");
        return Node();
      }
      if (n.exists() && !n.is_mapping() && !strict) return Node();
      n = n[std::string_view(step)];
    }
    return n;
  }
  /// @throws InputError "file:line:col: key 'ptr': MSG" (at the enclosing mapping if absent).
  [[noreturn]] void fail(const std::string& ptr, const std::string& msg) const {
    Node n = node(ptr, false);
    if (n.file().empty()) n = doc.root();
    n.fail(msg);
  }
  /// The value at `ptr` (an absent node when missing: its getters say "found nothing").
  Node at(const std::string& ptr) const { return node(ptr); }
  bool has(const std::string& ptr) const { return node(ptr, false).exists(); }
  /// Every key of the mapping at `ptr` is one of `allowed` (an absent mapping passes).
  void keys(const std::string& ptr, std::initializer_list<std::string_view> allowed) const {
    node(ptr).keys(allowed);
  }
  double number(const std::string& ptr) const { return node(ptr).number(); }
  double number_or(const std::string& ptr, double fallback) const {
    return has(ptr) ? number(ptr) : fallback;
  }
  /// A whole number in [lo, hi], checked (never truncated).
  int integer_or(const std::string& ptr, int fallback, int lo, int hi) const {
    return has(ptr) ? node(ptr).integer(lo, hi) : fallback;
  }
  bool flag(const std::string& ptr) const { return node(ptr).boolean(); }
  std::string text(const std::string& ptr) const { return node(ptr).text(); }
  std::vector<double> numbers(const std::string& ptr) const {
    const Node n = node(ptr);
    if (!n.exists()) n.fail_expected("a list of numbers");
    return n.numbers();
  }
  /// A reduced-frequency list: k >= 0, strictly increasing, checked at the key.
  std::vector<double> k_list(const std::string& ptr) const {
    const Node n = node(ptr);
    if (!n.exists()) n.fail_expected("a list of reduced frequencies k");
    return n.increasing_numbers(0.0);
  }
  std::vector<std::string> names(const std::string& ptr) const {
    const Node n = node(ptr);
    return n.exists() ? n.texts() : std::vector<std::string>{};
  }
  Matrix matrix(const std::string& ptr, Eigen::Index rows, Eigen::Index cols) const {
    return node(ptr).matrix(rows, cols);
  }
  std::vector<Matrix> matrices(const std::string& ptr, std::size_t n, Eigen::Index rows,
                               Eigen::Index cols) const {
    const Node list = node(ptr);
    if (!list.is_list() || list.size() != n)
      list.fail_expected("a list of " + std::to_string(n) + " matrices");
    std::vector<Matrix> v;
    for (std::size_t i = 0; i < n; ++i) v.push_back(list[i].matrix(rows, cols));
    return v;
  }
};

}  // namespace ase
