#include "asekit/aeroelastic/flutter_run.hpp"

#include "asekit/aeroelastic/aeroelastic_file.hpp"
#include "asekit/aeroelastic/flight_parameters.hpp"
#include "asekit/aeroelastic/pk_flutter.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/operating_point.hpp"
#include "asekit/core/sweep_range.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

FlutterRunResult run_flutter(const FlutterRun& run) {
  const SweepRange range = parse_sweep_range(run.sweep, false, "--sweep", "velocity");
  const auto swept = flight_parameter_name(range.name);
  if (!swept || (*swept != op::velocity && *swept != op::density && *swept != op::altitude))
    throw InputError("--sweep: parameter '" + range.name +
                     "', expected velocity (V), density (rho) or altitude");
  const std::string param = *swept == op::velocity  ? "velocity"
                            : *swept == op::density ? "density"
                                                    : "altitude";
  OperatingPoint fixed = parse_operating_point(run.at, "--at");
  if (run.density > 0.0) {
    if (fixed.get(op::density) || fixed.get("density"))
      throw InputError("--density and --at rho both give the density; give one of them");
    fixed.set(op::density, run.density);
  }
  if (run.method != "pk" && run.method != "ss")
    throw InputError("--method: found '" + run.method + "', expected pk or ss");
  const AeroelasticSetup s = read_aeroelastic_file(run.model);
  auto path = flight_condition_path(*swept, fixed, flight_defaults(s), run.model);
  ConditionSweep cs{param, range.values(), path};
  // Bad combinations fail here, before the sweep; the density of a velocity sweep is reported
  // when it is the same at every speed.
  const FlightCondition first = cs.at(cs.values.front()), last = cs.at(cs.values.back());
  const double rho = param == "velocity" && first.density == last.density ? first.density : -1.0;
  if (run.checkpoint)
    cs.at = [path, hook = run.checkpoint](double v) {
      hook();
      return path(v);
    };
  PkOptions pk;
  pk.checkpoint = run.checkpoint;
  if (!run.interpolation.empty()) {
    if (run.method != "pk") throw InputError("--interpolation applies to --method pk");
    pk.interpolation = gaf_interpolation_from_string(run.interpolation);
  }
  FlutterRunResult r;
  r.sweep = run.method == "pk" ? pk_flutter(s.structure, s.gaf, cs, pk)
                               : ss_flutter(s.structure, s.fit, cs);
  r.document = {
      "ase-flutter", {{"method", run.method}, {"parameter", param}}, flutter_tables(r.sweep)};
  if (rho > 0.0) r.document.metadata.emplace_back("density", format_double(rho));
  return r;
}

}  // namespace ase
