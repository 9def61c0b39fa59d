#include "asekit/io/document.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "asekit/core/error.hpp"
#include "asekit/io/detail/document_tree.hpp"
#include "asekit/io/detail/utf8.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

namespace fs = std::filesystem;
using detail::TreeNode;

// ---------------------------------------------------------------------------------------------
// Tree helpers
// ---------------------------------------------------------------------------------------------
namespace detail {

std::int64_t TreeNode::count() const {
  std::int64_t n = 1;
  for (const auto& c : children) n += c.count();
  return n;
}

int TreeNode::depth() const {
  int d = 0;
  for (const auto& c : children) d = std::max(d, 1 + c.depth());
  return d;
}

std::string position_text(std::string_view file, int line, int column) {
  std::string s(file);
  if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
  return s;
}

}  // namespace detail

std::int64_t alias_node_budget(std::int64_t file_bytes) { return 10 * file_bytes + 10000; }

// ---------------------------------------------------------------------------------------------
// SourceRef
// ---------------------------------------------------------------------------------------------
std::string SourceRef::where() const {
  std::string s = detail::position_text(file, line, column);
  if (!pointer.empty()) s += ": key '" + pointer + "'";
  return s;
}

void SourceRef::fail(std::string_view found, std::string_view expected) const {
  throw InputError(where() + ": found " + std::string(found) + ", expected " +
                   std::string(expected));
}

void SourceRef::fail(std::string_view message) const {
  throw InputError(where() + ": " + std::string(message));
}

// ---------------------------------------------------------------------------------------------
// Node
// ---------------------------------------------------------------------------------------------
namespace {
// A number that parse_double refuses only because it is out of range (1e400).
bool out_of_double_range(const std::string& t) {
  std::string buf = t;
  for (char& c : buf)
    if (c == 'D' || c == 'd') c = 'e';
  char* end = nullptr;
  const double v = std::strtod(buf.c_str(), &end);
  return end && *end == '\0' && !buf.empty() && std::isinf(v) &&
         buf.find_first_of("iInN") == std::string::npos;
}
}  // namespace

Node::Node(std::shared_ptr<const detail::DocumentData> doc, const TreeNode* node,
           const TreeNode* parent, std::string pointer)
    : doc_(std::move(doc)), node_(node), parent_(parent), pointer_(std::move(pointer)) {}

SourceRef Node::ref() const {
  SourceRef r;
  if (!doc_) return r;
  r.file = doc_->file;
  r.pointer = pointer_;
  const TreeNode* at = node_ ? node_ : parent_;
  if (at && !doc_->empty) {
    r.line = at->line;
    r.column = at->column;
  }
  return r;
}

const fs::path& Node::file() const {
  static const fs::path none;
  return doc_ ? doc_->path : none;
}

bool Node::exists() const { return node_ && node_->type != TreeNode::Type::null; }
bool Node::is_scalar() const { return node_ && node_->type == TreeNode::Type::scalar; }
bool Node::is_list() const { return node_ && node_->type == TreeNode::Type::list; }
bool Node::is_mapping() const { return node_ && node_->type == TreeNode::Type::mapping; }

std::string Node::found() const {
  if (!node_ && doc_ && doc_->empty && pointer_.empty()) return "an empty file";
  if (!exists()) return "nothing";
  switch (node_->type) {
    case TreeNode::Type::scalar: {
      const std::string& t = node_->text;
      std::string shown = t.size() > 40 ? t.substr(0, 40) + "..." : t;
      double v = 0;
      // Numbers as written; text (and nan, inf) in quotes.
      if (!node_->quoted && ((parse_double(t, v) && std::isfinite(v)) || out_of_double_range(t)))
        return shown;
      return "'" + shown + "'";
    }
    case TreeNode::Type::list:
      return node_->children.empty() ? "an empty list"
                                     : "a list of " + std::to_string(node_->children.size()) +
                                           (node_->children.size() == 1 ? " entry" : " entries");
    case TreeNode::Type::mapping:
      return node_->children.empty() ? "an empty mapping" : "a mapping";
    case TreeNode::Type::null:
      break;
  }
  return "nothing";
}

void Node::fail(std::string_view found, std::string_view expected) const {
  ref().fail(found, expected);
}
void Node::fail_expected(std::string_view expected) const { ref().fail(found(), expected); }
void Node::fail(std::string_view message) const { ref().fail(message); }

std::string Node::one_of(const std::vector<std::string_view>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += i + 1 == names.size() ? " or " : ", ";
    s += names[i];
  }
  return s;
}

std::string Node::one_of(const std::vector<std::string>& names) {
  return one_of(std::vector<std::string_view>(names.begin(), names.end()));
}

namespace {
template <typename List>
const Node& check_keys(const Node& n, const TreeNode* t, const List& allowed,
                       const std::shared_ptr<const detail::DocumentData>& doc) {
  if (!n.exists()) return n;
  std::vector<std::string_view> names(allowed.begin(), allowed.end());
  if (!n.is_mapping()) n.fail_expected("a mapping with the keys " + Node::one_of(names));
  for (std::size_t i = 0; i < t->keys.size(); ++i) {
    if (std::find(names.begin(), names.end(), t->keys[i]) != names.end()) continue;
    SourceRef r;
    r.file = doc->file;
    r.line = t->key_positions[i].first;
    r.column = t->key_positions[i].second;
    r.pointer = n.pointer() + "/" + t->keys[i];
    r.fail("an unknown key", "one of " + Node::one_of(names));
  }
  return n;
}
}  // namespace

const Node& Node::keys(std::initializer_list<std::string_view> allowed) const {
  return check_keys(*this, node_, allowed, doc_);
}
const Node& Node::keys(const std::vector<std::string>& allowed) const {
  return check_keys(*this, node_, allowed, doc_);
}

bool Node::has(std::string_view key) const { return is_mapping() && (*this)[key].exists(); }

Node Node::operator[](std::string_view key) const {
  const std::string child = pointer_ + "/" + std::string(key);
  if (!exists()) return Node(doc_, nullptr, node_ ? node_ : parent_, child);
  if (!is_mapping()) fail_expected("a mapping with the key '" + std::string(key) + "'");
  for (std::size_t i = 0; i < node_->keys.size(); ++i)
    if (node_->keys[i] == key) return Node(doc_, &node_->children[i], node_, child);
  return Node(doc_, nullptr, node_, child);
}

std::vector<std::string> Node::key_names() const {
  if (!exists()) return {};
  if (!is_mapping()) fail_expected("a mapping");
  return node_->keys;
}

std::vector<std::pair<std::string, Node>> Node::entries() const {
  std::vector<std::pair<std::string, Node>> out;
  if (!exists()) return out;
  if (!is_mapping()) fail_expected("a mapping");
  for (std::size_t i = 0; i < node_->keys.size(); ++i)
    out.emplace_back(node_->keys[i],
                     Node(doc_, &node_->children[i], node_, pointer_ + "/" + node_->keys[i]));
  return out;
}

const TreeNode& Node::require_list(std::string_view expected) const {
  if (!is_list()) fail_expected(expected);
  return *node_;
}

std::size_t Node::size() const {
  if (!exists()) return 0;
  return require_list("a list").children.size();
}

Node Node::operator[](std::size_t i) const {
  const TreeNode& t = require_list("a list");
  const std::string child = pointer_ + "/" + std::to_string(i);
  if (i >= t.children.size())
    Node(doc_, nullptr, node_, child)
        .fail("nothing",
              "entry " + std::to_string(i) + " of a list of " + std::to_string(t.children.size()));
  return Node(doc_, &t.children[i], node_, child);
}

std::vector<Node> Node::items() const {
  std::vector<Node> out;
  if (!exists()) return out;
  const TreeNode& t = require_list("a list");
  out.reserve(t.children.size());
  for (std::size_t i = 0; i < t.children.size(); ++i)
    out.push_back(Node(doc_, &t.children[i], node_, pointer_ + "/" + std::to_string(i)));
  return out;
}

std::string Node::text() const {
  if (!is_scalar()) fail_expected("text");
  // YAML and JSON are UTF-8 by definition, but hand-edited files may be Latin-1.
  return detail::utf8_text(node_->text);
}

fs::path Node::path() const {
  const fs::path p = text();
  if (p.is_absolute() || !doc_) return p;
  return doc_->path.parent_path() / p;
}

double Node::number() const {
  if (!is_scalar()) fail_expected("a number");
  double v = 0;
  if (!parse_double(node_->text, v)) {
    if (out_of_double_range(node_->text))
      fail_expected("a finite number (magnitude below 1.8e308)");
    fail_expected("a number");
  }
  if (!std::isfinite(v)) fail_expected("a finite number");
  return v;
}

long long Node::integer_in(long long lo, long long hi, long long type_min,
                           long long type_max) const {
  // The message names the bounds the caller set, and both bounds when the value is a whole
  // number outside them (1e12 for an int: "from -2147483648 to 2147483647").
  auto range = [&](bool whole) {
    const bool low = lo != type_min, high = hi != type_max;
    if (whole || (low && high))
      return "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
    if (low) return "an integer >= " + std::to_string(lo);
    if (high) return "an integer <= " + std::to_string(hi);
    return std::string("an integer");
  };
  if (!is_scalar()) fail_expected(range(false));
  const std::string& t = node_->text;
  // Plain integer text first: exact over the whole range of long long.
  long long v = 0;
  const char* first = t.data() + (t.starts_with('+') ? 1 : 0);
  const auto res = std::from_chars(first, t.data() + t.size(), v);
  if (res.ec == std::errc() && res.ptr == t.data() + t.size()) {
    if (v < lo || v > hi) fail_expected(range(true));
    return v;
  }
  double d = 0;
  if (!parse_double(t, d) || !std::isfinite(d) || d != std::floor(d)) {
    fail_expected(range(out_of_double_range(t) || (std::isfinite(d) && d == std::floor(d))));
  }
  if (d < static_cast<double>(lo) || d > static_cast<double>(hi)) fail_expected(range(true));
  return static_cast<long long>(d);
}

int Node::count(SizeLimit which, int lo) const {
  // The limit first: 1e12 steps is "exceeds the limit azimuths = ...", not "expected an
  // integer from -2147483648 to 2147483647"; below the minimum, the minimum alone.
  double d = 0;
  if (is_scalar() && parse_double(node_->text, d) && std::isfinite(d) && d == std::floor(d)) {
    if (d > static_cast<double>(size_limit(which)))
      check_size(which, d < 9e18 ? static_cast<std::int64_t>(d) : INT64_MAX, ref().where());
    if (d < lo) fail_expected("an integer >= " + std::to_string(lo));
  }
  return integer<int>(lo, std::numeric_limits<int>::max());
}

bool Node::boolean() const {
  if (is_scalar()) {
    const std::string& t = node_->text;
    if (t == "true" || t == "True" || t == "TRUE" || t == "yes" || t == "Yes" || t == "YES")
      return true;
    if (t == "false" || t == "False" || t == "FALSE" || t == "no" || t == "No" || t == "NO")
      return false;
  }
  fail_expected("true or false");
}

std::vector<double> Node::numbers() const {
  const TreeNode& t = require_list("a list of numbers");
  std::vector<double> out;
  out.reserve(t.children.size());
  for (std::size_t i = 0; i < t.children.size(); ++i) out.push_back((*this)[i].number());
  return out;
}

std::vector<double> Node::increasing_numbers(double lo) const {
  const std::vector<double> v = numbers();
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] < lo) (*this)[i].fail_expected("a value >= " + format_double(lo));
    if (i > 0 && !(v[i] > v[i - 1]))
      (*this)[i].fail_expected("a value > " + format_double(v[i - 1]) +
                               " (the list must be strictly increasing)");
  }
  return v;
}

std::vector<std::string> Node::texts() const {
  const TreeNode& t = require_list("a list of names");
  std::vector<std::string> out;
  out.reserve(t.children.size());
  for (std::size_t i = 0; i < t.children.size(); ++i) out.push_back((*this)[i].text());
  return out;
}

Eigen::MatrixXd Node::matrix() const {
  const TreeNode& t = require_list("a list of rows (each a list of numbers)");
  if (t.children.empty()) return Eigen::MatrixXd(0, 0);
  const Node first = (*this)[std::size_t{0}];
  const std::size_t nc = first.require_list("a list of numbers (one row)").children.size();
  Eigen::MatrixXd m(static_cast<Eigen::Index>(t.children.size()), static_cast<Eigen::Index>(nc));
  for (std::size_t i = 0; i < t.children.size(); ++i) {
    const TreeNode& row = t.children[i];
    if (row.type != TreeNode::Type::list || row.children.size() != nc) {
      const Node r = (*this)[i];
      if (!r.is_list()) r.fail_expected("a list of numbers (one row)");
      r.fail(std::to_string(row.children.size()) + " values",
             std::to_string(nc) + " as in the first row");
    }
    for (std::size_t j = 0; j < nc; ++j) {
      const TreeNode& e = row.children[j];
      double v = 0;
      // The fast path reads the text directly; any problem is reported through a Node.
      if (e.type == TreeNode::Type::scalar && parse_double(e.text, v) && std::isfinite(v))
        m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = v;
      else
        m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = (*this)[i][j].number();
    }
  }
  return m;
}

Eigen::MatrixXd Node::matrix(Eigen::Index rows, Eigen::Index cols) const {
  const std::string want = std::to_string(rows) + " x " + std::to_string(cols);
  if (!is_list()) fail_expected("a " + want + " matrix (a list of rows)");
  if (static_cast<Eigen::Index>(size()) != rows)
    fail(std::to_string(size()) + " rows", std::to_string(rows) + " (a " + want + " matrix)");
  if (rows == 0) return Eigen::MatrixXd(0, cols);
  const Eigen::MatrixXd m = matrix();
  if (m.cols() != cols)
    (*this)[std::size_t{0}].fail(std::to_string(m.cols()) + " values",
                                 std::to_string(cols) + " (a " + want + " matrix)");
  return m;
}

// ---------------------------------------------------------------------------------------------
// Document
// ---------------------------------------------------------------------------------------------
Document Document::parse(std::string_view text, const fs::path& name, Syntax syntax) {
  auto data = std::make_shared<detail::DocumentData>();
  data->path = name;
  data->file = name.string();
  if (syntax == Syntax::json)
    detail::parse_json_text(text, *data);
  else
    detail::parse_yaml_text(text, *data);
  return Document(std::move(data));
}

Document Document::load(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    if (fs::exists(path, ec)) throw InputError(path.string() + ": not a regular file");
    throw InputError(path.string() + ": no such file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return parse(text.str(), path, ext == ".json" ? Syntax::json : Syntax::yaml);
}

Node Document::root() const {
  return Node(data_, data_->empty ? nullptr : &data_->root, nullptr, "");
}

const fs::path& Document::path() const { return data_->path; }
bool Document::empty() const { return data_->empty; }

const std::vector<std::string>& file_kinds() {
  static const std::vector<std::string> kinds{
      "state_space",  "second_order", "periodic",   "structure", "gaf",
      "rational_fit", "aeroelastic",  "rotor",      "tuning",    "gust_study",
      "rlocus_study", "campbell",     "free_flight"};
  return kinds;
}

std::string Document::kind(std::string_view fallback) const {
  const Node r = root();
  if (!r.is_mapping()) return std::string(fallback);
  if (const Node k = r["kind"]; k.exists()) {
    const std::string t = k.text();
    const auto& known = file_kinds();
    if (std::find(known.begin(), known.end(), t) == known.end())
      k.fail_expected("a file kind: " + Node::one_of(known));
    return t;
  }
  // Files written before `kind:` named every kind (docs/file-formats.md, "File kinds").
  static const std::pair<const char*, const char*> markers[] = {
      {"structure", "structure"}, {"asekit_gaf", "gaf"}, {"asekit_fit", "rational_fit"}};
  for (const auto& [key, kind] : markers)
    if (r.has(key)) return kind;
  return std::string(fallback);
}

void Document::require_kind(std::string_view expected, std::string_view what) const {
  const std::string k = kind(expected);
  if (k == expected) return;
  const Node r = root();
  const Node at = r.has("kind") ? r["kind"] : r;
  at.fail("'" + k + "'" + (r.has("kind") ? "" : " (by its keys)"),
          std::string(expected) + " (" + std::string(what) + ")");
}

std::string file_kind(const fs::path& path, std::string_view fallback) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".yaml" && ext != ".yml" && ext != ".json") return std::string(fallback);
  return Document::load(path).kind(fallback);
}

}  // namespace ase
