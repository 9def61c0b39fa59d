#include "asekit/periodic/campbell_spec.hpp"

#include <variant>

#include "asekit/core/error.hpp"
#include "asekit/io/document.hpp"
#include "asekit/io/model_file.hpp"

namespace ase {

CampbellSpec read_campbell_spec(const std::filesystem::path& file,
                                const std::function<void(std::size_t, std::size_t)>& on_point) {
  const Document doc = Document::load(file);
  const Node top = doc.root();
  if (!top.is_mapping())
    top.fail_expected("a mapping with a list 'points' (docs/periodic.md, Campbell spec)");
  top.keys({"asekit", "kind", "parameter", "mac_threshold", "points"});
  if (top.has("kind") && top["kind"].text() != "campbell")
    top["kind"].fail("'" + top["kind"].text() + "'", "'campbell' (a Campbell spec)");
  CampbellSpec out;
  out.parameter = top["parameter"].text_or(out.parameter);
  out.mac_threshold = top["mac_threshold"].number_or(out.mac_threshold);
  const Node points = top["points"];
  if (!points.is_list() || points.size() == 0)
    points.fail_expected("a non-empty list of {value, files}");
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Node pt = points[i];
    if (!pt.is_mapping()) pt.fail_expected("a mapping {value, files}");
    pt.keys({"value", "files"});
    CampbellPoint cp;
    cp.value = pt["value"].number();
    const Node list = pt["files"];
    if (!list.is_list() || list.size() == 0) list.fail_expected("a non-empty list of model files");
    std::vector<std::filesystem::path> files;
    for (const Node& f : list.items()) files.push_back(f.path());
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
