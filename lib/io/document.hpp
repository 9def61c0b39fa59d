#pragma once
/// @file
/// The one reader of asekit's structured files, YAML and JSON alike (docs/file-formats.md,
/// "Structured files"): model files, structure (beam) files, GAF sources, rational fits,
/// aeroelastic and rotor model files, tuning files, study files and Campbell specs.
///
/// A Document is the parsed tree of one file: mappings (keys in file order), lists and scalars,
/// every node with its line and column (1-based, YAML and JSON). Scalars stay text until a
/// getter asks for a number, an integer, a boolean or a name, so numbers are parsed exactly
/// (io/number_format.hpp) and `yes` is a boolean only where a boolean is expected. A Node is a
/// view of one place in the tree (or of a key that is absent) with typed getters that throw
/// InputError in the one message format of every structured file:
///
///     file:line:col: key '/a/b': found X, expected Y
///
/// (the JSON pointer of the key; the top level has no key part). A reader checks the keys of
/// every mapping it reads with Node::keys(), so a misspelled key is an error that lists the
/// allowed keys.
///
/// Parsing is bounded: nesting deeper than kMaxNesting levels, duplicate keys, a YAML alias
/// inside the node it refers to and aliases that would copy more than alias_node_budget() nodes
/// are errors naming the place; an empty file is reported as such.
///
/// Cost: parsing is linear in the file size (aliases are copied, within the budget); a getter
/// is linear in the size of what it returns; looking up a key is linear in the mapping's size.

#include <Eigen/Dense>
#include <concepts>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "asekit/core/limits.hpp"

namespace ase {

namespace detail {
struct TreeNode;
struct DocumentData;
}  // namespace detail

/// Nesting deeper than this (lists and mappings inside each other) is an error.
inline constexpr int kMaxNesting = 100;

/// How many nodes the YAML aliases of a file of `file_bytes` bytes may copy in total:
/// 10 x the file size + 10000 (a legitimate alias repeats a block that is in the file; a
/// 400-byte "billion laughs" file would otherwise expand to gigabytes).
std::int64_t alias_node_budget(std::int64_t file_bytes);

/// Where a value is in a structured file, kept in specifications for messages of later steps
/// (a builder that finds a fit singular names the `fit` block of the file).
struct SourceRef {
  std::string file;
  int line = 0;         ///< 1-based; 0 when unknown (an empty file)
  int column = 0;       ///< 1-based
  std::string pointer;  ///< JSON pointer of the key ("" = the top level)

  /// "file:line:col: key '/a/b'" (no key part at the top level, no position when unknown).
  std::string where() const;
  /// @throws InputError "file:line:col: key '/a/b': found FOUND, expected EXPECTED".
  [[noreturn]] void fail(std::string_view found, std::string_view expected) const;
  /// @throws InputError "file:line:col: key '/a/b': MESSAGE" (for a later step's error that is
  ///   already phrased, e.g. a singular fit).
  [[noreturn]] void fail(std::string_view message) const;
};

/// A view of one node of a Document, or of a key that the file does not have (then exists() is
/// false and the location is the enclosing mapping's). Cheap to copy; keeps the document alive.
/// An explicit null (`key:` with no value, `~`, JSON null) counts as absent everywhere.
class Node {
 public:
  Node() = default;

  // --- where -----------------------------------------------------------------------------
  /// JSON pointer of this node ("/structure/modes", "/matrices/A/0/1"; "" = the top level).
  const std::string& pointer() const { return pointer_; }
  /// File, line, column and pointer (of the enclosing mapping for an absent key).
  SourceRef ref() const;
  /// The file as given to Document::load.
  const std::filesystem::path& file() const;
  /// How the value appears in messages: 12.5, 'text', a mapping, a list of 3 entries, nothing.
  std::string found() const;
  /// @throws InputError "where: found FOUND, expected EXPECTED".
  [[noreturn]] void fail(std::string_view found, std::string_view expected) const;
  /// @throws InputError "where: found <this value>, expected EXPECTED".
  [[noreturn]] void fail_expected(std::string_view expected) const;
  /// @throws InputError "where: MESSAGE".
  [[noreturn]] void fail(std::string_view message) const;

  // --- what ------------------------------------------------------------------------------
  /// Present and not null.
  bool exists() const;
  bool is_scalar() const;
  bool is_list() const;
  bool is_mapping() const;

  // --- mappings --------------------------------------------------------------------------
  /// Checks that every key of this mapping is one of `allowed`. An absent node passes.
  /// @throws InputError at the first other key ("found an unknown key, expected one of ..."),
  ///   or when the node is not a mapping.
  const Node& keys(std::initializer_list<std::string_view> allowed) const;
  const Node& keys(const std::vector<std::string>& allowed) const;
  /// The key is present with a value (not null). False for a node that is not a mapping.
  bool has(std::string_view key) const;
  /// The value of `key`, or an absent node (a getter then says "found nothing"). A node that
  /// exists but is not a mapping throws ("expected a mapping").
  Node operator[](std::string_view key) const;
  /// Keys of this mapping in file order (empty when absent). @throws InputError if not a mapping.
  std::vector<std::string> key_names() const;
  /// (key, value) pairs in file order (empty when absent). @throws InputError if not a mapping.
  std::vector<std::pair<std::string, Node>> entries() const;

  // --- lists -----------------------------------------------------------------------------
  /// Entries of a list (0 when absent). @throws InputError for another value.
  std::size_t size() const;
  /// Entry i of a list. @throws InputError when not a list or i is out of range.
  Node operator[](std::size_t i) const;
  /// The entries of a list (empty when absent). @throws InputError for another value.
  std::vector<Node> items() const;

  // --- scalars ---------------------------------------------------------------------------
  /// A finite number (`1e-3`, Fortran `1D-3`). @throws InputError for text, NaN, Inf, 1e400.
  double number() const;
  double number_or(double fallback) const { return exists() ? number() : fallback; }
  /// A whole number in [lo, hi] (`12`, `1.2e1`): never truncated or wrapped.
  /// @throws InputError "found 2.5, expected an integer" / "found 1e12, expected an integer
  ///   from 1 to 100000".
  template <std::signed_integral T = int>
  T integer(T lo = std::numeric_limits<T>::min(), T hi = std::numeric_limits<T>::max()) const {
    return static_cast<T>(integer_in(static_cast<long long>(lo), static_cast<long long>(hi),
                                     static_cast<long long>(std::numeric_limits<T>::min()),
                                     static_cast<long long>(std::numeric_limits<T>::max())));
  }
  template <std::signed_integral T = int>
  T integer_or(T fallback, T lo = std::numeric_limits<T>::min(),
               T hi = std::numeric_limits<T>::max()) const {
    return exists() ? integer<T>(lo, hi) : fallback;
  }
  /// A declared size (finite elements, blades, steps per revolution, azimuths): an integer
  /// >= lo and at most the size limit `which` of core/limits.hpp, so that a file cannot make a
  /// tool allocate or loop without bound. @throws InputError "found 0, expected an integer
  /// >= 1"; LimitError "where: 1000000000000 exceeds the limit azimuths = 100000 (raise it
  /// with --limit azimuths=N or ASE_LIMITS=azimuths=N)".
  int count(SizeLimit which, int lo = 1) const;
  int count_or(int fallback, SizeLimit which, int lo = 1) const {
    return exists() ? count(which, lo) : fallback;
  }
  /// true / false (also True, TRUE, yes, no, ...). @throws InputError for anything else.
  bool boolean() const;
  bool boolean_or(bool fallback) const { return exists() ? boolean() : fallback; }
  /// A scalar as text (a number as written). @throws InputError for a list or mapping.
  std::string text() const;
  std::string text_or(const std::string& fallback) const { return exists() ? text() : fallback; }
  /// A file name: text, relative to the folder of this file unless absolute.
  std::filesystem::path path() const;
  /// One of the allowed names. @throws InputError "found 'x', expected one of a, b or c".
  template <typename E>
  E choice(std::initializer_list<std::pair<std::string_view, E>> names) const {
    const std::string t = text();
    for (const auto& [name, value] : names)
      if (t == name) return value;
    std::vector<std::string_view> list;
    for (const auto& n : names) list.push_back(n.first);
    fail_expected(one_of(list));
  }
  /// A list of numbers. @throws InputError for another value or a non-number entry.
  std::vector<double> numbers() const;
  /// A strictly increasing list of numbers >= lo (reduced frequencies, azimuths, stations),
  /// checked where the file gives it. @throws InputError "file:line:col: key '/aero/k/2':
  /// found 0.02, expected a value > 0.05 (the list must be strictly increasing)".
  std::vector<double> increasing_numbers(double lo = -std::numeric_limits<double>::max()) const;
  /// A list of texts (names).
  std::vector<std::string> texts() const;
  /// A list of rows of numbers, every row the same length (an empty list is 0 x 0).
  Eigen::MatrixXd matrix() const;
  /// The same with the size required: @throws InputError naming the size found.
  Eigen::MatrixXd matrix(Eigen::Index rows, Eigen::Index cols) const;

  /// "a, b or c" (for messages).
  static std::string one_of(const std::vector<std::string_view>& names);
  static std::string one_of(const std::vector<std::string>& names);

 private:
  friend class Document;
  Node(std::shared_ptr<const detail::DocumentData> doc, const detail::TreeNode* node,
       const detail::TreeNode* parent, std::string pointer);
  long long integer_in(long long lo, long long hi, long long type_min, long long type_max) const;
  const detail::TreeNode& require_list(std::string_view expected) const;

  std::shared_ptr<const detail::DocumentData> doc_;
  const detail::TreeNode* node_ = nullptr;    // nullptr: absent
  const detail::TreeNode* parent_ = nullptr;  // for the location of an absent key
  std::string pointer_;
};

/// A parsed YAML or JSON file.
class Document {
 public:
  enum class Syntax { yaml, json };

  /// Reads `path`: JSON for a `.json` extension, YAML otherwise.
  /// @throws InputError for a missing file, a syntax error (line and column), duplicate keys,
  ///   nesting deeper than kMaxNesting, recursive or excessive YAML aliases, several YAML
  ///   documents in one file.
  static Document load(const std::filesystem::path& path);
  /// Parses text; `name` stands for the file in messages and resolves relative file names.
  static Document parse(std::string_view text, const std::filesystem::path& name, Syntax syntax);

  /// The top level (an absent node for an empty file: its getters say "found an empty file").
  Node root() const;
  const std::filesystem::path& path() const;
  /// The file had no content (only white space or comments).
  bool empty() const;

  /// The kind of the file by the one rule of docs/file-formats.md ("File kinds"): the
  /// top-level `kind:` when present (it must name a known kind); else the kind of a legacy
  /// marker key at the top level (`structure` -> structure, `asekit_gaf` -> gaf, `asekit_fit` ->
  /// rational_fit); else `fallback`, the kind the caller reads (a model file: state_space).
  /// @throws InputError for a `kind:` that is not a known kind (the list is given).
  std::string kind(std::string_view fallback) const;
  /// Requires kind(expected) == expected. @throws InputError "key '/kind': found 'rotor',
  ///   expected tuning (what)" where `what` says what the caller reads.
  void require_kind(std::string_view expected, std::string_view what) const;

 private:
  explicit Document(std::shared_ptr<detail::DocumentData> data) : data_(std::move(data)) {}
  std::shared_ptr<const detail::DocumentData> data_;
};

/// The file kinds asekit reads, in the order docs/file-formats.md lists them: state_space,
/// second_order, periodic, structure, gaf, rational_fit, aeroelastic, rotor, tuning,
/// gust_study, rlocus_study, campbell, free_flight.
const std::vector<std::string>& file_kinds();

/// Document::load(path).kind(fallback) for files with a YAML or JSON extension; `fallback` for
/// any other extension (.mat, .csv, ...) without opening the file.
std::string file_kind(const std::filesystem::path& path, std::string_view fallback = "state_space");

}  // namespace ase
