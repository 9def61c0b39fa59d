#include "asekit/structure/structural_report.hpp"

#include <cmath>

#include "asekit/core/error.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/structure/beam_file.hpp"
#include "asekit/structure/fan_plot.hpp"
#include "asekit/core/frequency_damping.hpp"
#include "asekit/core/sweep_range.hpp"

namespace ase {
namespace {

// A fan plot sweeps the rotor speed only (rad/s), at most 100000 values.
std::vector<double> parse_sweep(const std::string& spec) {
  const SweepRange r = parse_sweep_range(spec, false, "--sweep", "", 100000);
  if (r.name != "rotor_speed")
    throw InputError("--sweep '" + spec + "': parameter '" + r.name +
                     "', expected rotor_speed=START:STEP:STOP (rad/s)");
  return r.values();
}

}  // namespace

StructuralModes structural_modes(const StructuralRun& run) {
  ModeOptions o;
  if (run.method == "dense") o.method = EigenMethod::dense;
  else if (run.method == "sparse") o.method = EigenMethod::sparse;
  else if (run.method != "auto")
    throw InputError("--method '" + run.method + "': expected auto, dense or sparse");
  std::vector<double> speeds;
  if (!run.sweep.empty()) speeds = parse_sweep(run.sweep);  // before the heavy work
  const BeamFile file = read_beam_file(run.model);
  const BeamMatrices bm = assemble(file.beam);
  o.count = run.count.value_or(file.selection.count);
  if (o.count < 1) throw InputError("--count " + std::to_string(o.count) + ": expected >= 1");
  if (speeds.empty()) speeds = {run.rotor_speed.value_or(file.beam.rotation.speed)};

  // Participation needs the modes themselves; the sweep keeps it for single speeds only.
  std::vector<std::string> warnings;
  FanPlot fp;
  std::vector<BeamModalResult> single;
  std::string method;
  if (speeds.size() == 1) {
    single.push_back(compute_modes(bm, speeds[0], o));
    method = single[0].method;
    warnings = single[0].warnings;
    for (std::size_t i = 0; i < single[0].modes.size(); ++i) {
      const BeamMode& m = single[0].modes[i];
      fp.points.push_back({speeds[0], static_cast<int>(i) + 1, m.frequency, m.damping, m.type, 1.0});
    }
  } else {
    fp = fan_plot(bm, speeds, o, run.threads);
    warnings = fp.warnings;
    method = compute_modes(bm, speeds[0], o).method;
  }
  std::vector<TableColumn> cols{{"rotor_speed", "rad/s"}, {"mode", ""},  {"freq_hz", "Hz"},
                                {"freq_rad_s", "rad/s"},  {"damping", ""}, {"type", ""},
                                {"mac", ""}};
  static const char* fields[] = {"axial", "lag", "flap", "torsion"};
  if (!single.empty())
    for (const char* f : fields) cols.push_back({std::string("part_") + f, ""});
  ResultTable t("modes", std::move(cols));
  for (std::size_t i = 0; i < fp.points.size(); ++i) {
    const auto& p = fp.points[i];
    std::vector<TableCell> row{p.rotor_speed, static_cast<long long>(p.mode),
                               hz_of_rad_per_s(p.frequency), p.frequency, p.damping, p.type, p.mac};
    if (!single.empty())
      for (double v : single[0].modes[i].participation) row.emplace_back(v);
    t.add_row(std::move(row));
  }
  StructuralModes out;
  out.warnings = std::move(warnings);
  out.document.tool = "ase-beam";
  out.document.metadata = {{"model", bm.name},
                           {"source", run.model.string()},
                           {"method", method},
                           {"dofs", std::to_string(bm.size())}};
  out.document.tables.push_back(std::move(t));
  if (!run.export_path.empty()) {
    BeamModeSelection sel = file.selection;
    sel.count = o.count;
    const ModalModel mm = make_modal_model(bm, speeds[0], sel, o);
    write_model(AnyModel(mm.model), run.export_path);
  }
  return out;
}

}  // namespace ase
