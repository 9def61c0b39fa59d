#include "asekit/periodic/campbell_spec.hpp"

#include <variant>

#include "asekit/core/error.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/io/yaml_model.hpp"

namespace ase {

CampbellSpec read_campbell_spec(const std::filesystem::path& file,
                                const std::function<void(std::size_t, std::size_t)>& on_point) {
  namespace fs = std::filesystem;
  const YamlTree spec = load_yaml_tree(file);
  const fs::path dir = file.parent_path();
  const auto& tree = spec.tree;
  auto fail = [&](const std::string& ptr, const std::string& msg) {
    throw InputError(file.string() + ": " + spec.locate(ptr) + ": " + msg);
  };
  auto number = [&](const std::string& ptr, const nlohmann::json& node) {
    double v = 0.0;
    const std::string text = node.is_string() ? node.get<std::string>() : node.dump();
    if (!parse_double(text, v)) fail(ptr, "'" + text + "' is not a number");
    return v;
  };
  if (!tree.is_object() || !tree.contains("points") || !tree["points"].is_array())
    fail("", "expected a mapping with a sequence 'points' (docs/periodic.md, Campbell spec)");
  CampbellSpec out;
  if (tree.contains("parameter")) out.parameter = tree["parameter"].get<std::string>();
  if (tree.contains("mac_threshold"))
    out.mac_threshold = number("/mac_threshold", tree["mac_threshold"]);
  const std::size_t n = tree["points"].size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::string ptr = "/points/" + std::to_string(i);
    const auto& pt = tree["points"][i];
    if (!pt.is_object() || !pt.contains("value") || !pt.contains("files") ||
        !pt["files"].is_array())
      fail(ptr, "expected 'value' (number) and 'files' (sequence of model files)");
    CampbellPoint cp;
    cp.value = number(ptr + "/value", pt["value"]);
    std::vector<fs::path> files;
    for (const auto& f : pt["files"]) {
      fs::path path = f.get<std::string>();
      files.push_back(path.is_absolute() ? path : dir / path);
    }
    AnyModel any = read_models(files);
    if (auto* per = std::get_if<PeriodicStateSpace>(&any))
      cp.model = *per;
    else
      cp.model = as_state_space(any, files.front().string());
    cp.source = files.front().string();
    out.points.push_back(std::move(cp));
    if (on_point) on_point(i, n);
  }
  return out;
}

}  // namespace ase
