#pragma once
/// @file
/// asekit YAML model files (docs/model-format.md), read through io/document.hpp (file, line,
/// column and key in every error).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>

#include "asekit/io/model_file.hpp"

namespace ase {

AnyModel read_yaml_model(const std::filesystem::path& path);
void write_yaml_model(const AnyModel& model, const std::filesystem::path& path);

/// Writes a tree as block YAML with shortest round-trip numbers (matrix rows in flow style).
void emit_yaml_tree(const nlohmann::json& tree, std::ostream& out);

}  // namespace ase
