#include "asekit/io/yaml_model.hpp"

#include <yaml-cpp/yaml.h>

#include <map>

#include "asekit/core/error.hpp"
#include "asekit/io/atomic_file.hpp"
#include "asekit/io/document.hpp"
#include "asekit/io/model_tree.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

bool is_number_row(const json& j) {
  if (!j.is_array() || j.empty()) return false;
  for (const auto& e : j)
    if (!e.is_number()) return false;
  return true;
}

std::string scalar_text(const json& j) {
  if (j.is_number_float()) return format_double(j.get<double>());
  if (j.is_number()) return j.dump();
  if (j.is_boolean()) return j.get<bool>() ? "true" : "false";
  if (j.is_null()) return "~";
  return j.get<std::string>();
}

void emit(const json& j, YAML::Emitter& e) {
  if (j.is_object()) {
    e << YAML::BeginMap;
    for (const auto& [k, v] : j.items()) {
      e << YAML::Key << k << YAML::Value;
      emit(v, e);
    }
    e << YAML::EndMap;
  } else if (j.is_array()) {
    const bool flow = is_number_row(j);
    if (flow) e << YAML::Flow;
    e << YAML::BeginSeq;
    for (const auto& v : j) emit(v, e);
    e << YAML::EndSeq;
  } else if (j.is_string()) {
    // Text that YAML would read as a number, bool or null is quoted so it stays text.
    const std::string s = j.get<std::string>();
    double d;
    const bool ambiguous = parse_double(s, d) || s == "true" || s == "false" || s == "~" ||
                           s == "null" || s == "yes" || s == "no" || s.empty();
    if (ambiguous) e << YAML::DoubleQuoted;
    e << s;
  } else {
    e << scalar_text(j);
  }
}

}  // namespace

void emit_yaml_tree(const json& tree, std::ostream& out) {
  YAML::Emitter e;
  e.SetIndent(2);
  emit(tree, e);
  out << e.c_str() << "\n";
}

AnyModel read_yaml_model(const fs::path& path) {
  return read_model_document(Document::load(path).root());
}

void write_yaml_model(const AnyModel& model, const fs::path& path) {
  const json tree = model_to_tree(model);
  write_text_atomically(path, [&](std::ostream& out) {
    out << "# asekit model file (docs/model-format.md)\n";
    emit_yaml_tree(tree, out);
  });
}

}  // namespace ase
