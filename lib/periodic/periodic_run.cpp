#include "asekit/periodic/periodic_run.hpp"

#include "asekit/core/error.hpp"
#include "asekit/periodic/campbell_spec.hpp"
#include "asekit/periodic/fourier.hpp"
#include "asekit/periodic/mbc.hpp"
#include "asekit/periodic/mode_table.hpp"

namespace ase {

namespace {

// A time-invariant model (one file, parked rotor, or no rotor at all).
PeriodicRunResult time_invariant(const StateSpace& ss, const PeriodicRun& o) {
  const double psi = ss.operating_point().get(op::azimuth).value_or(0.0);
  const double omega = ss.operating_point().get(op::rotor_speed).value_or(0.0);
  StateSpace model = o.mbc ? mbc(ss, psi, omega, o.blades) : ss;
  PeriodicRunResult r{model, std::nullopt, {}};
  if (o.average || o.floquet)
    r.modes = mode_table(eigen_modes(model, o.mbc ? "mbc-eigen" : "eigen"));
  return r;
}

PeriodicRunResult periodic(const PeriodicStateSpace& p, const PeriodicRun& o) {
  const PeriodicStateSpace model = o.mbc ? mbc(p, o.blades) : p;
  std::vector<ModeRow> rows;
  std::optional<StateSpace> averaged;
  std::vector<std::string> warnings;
  if (o.average) {
    AverageRule rule = AverageRule::fourier;
    try {
      require_even_azimuths(model.azimuths(), "rotating-frame average");
    } catch (const InputError&) {
      if (!o.mbc) throw;
      rule = AverageRule::arithmetic;
      warnings.push_back(
          "azimuths not evenly spaced; the MBC model is averaged arithmetically (exact only for "
          "an isotropic rotor)");
    }
    averaged = average(model, rule);
    for (auto& r : eigen_modes(*averaged, o.mbc ? "mbc-average" : "rotating-average"))
      rows.push_back(r);
  }
  if (o.floquet) {
    FloquetOptions fo;
    fo.transition.steps = o.steps;
    const FloquetResult f = floquet(model, fo);
    for (auto& r : floquet_modes(f, model.reference().states(), o.mbc ? "floquet-mbc" : "floquet"))
      rows.push_back(r);
  }
  PeriodicRunResult r{averaged ? AnyModel(*averaged) : AnyModel(model), std::nullopt,
                      std::move(warnings)};
  if (o.average || o.floquet) r.modes = mode_table(rows);
  return r;
}

}  // namespace

PeriodicRunResult run_periodic(const PeriodicRun& run) {
  if (run.files.empty()) throw InputError("no model file given (or use --campbell SPEC)");
  if (!run.mbc && !run.floquet && !run.average)
    throw InputError("nothing to do: give --mbc, --average and/or --floquet");
  const AnyModel any = read_models(run.files);
  if (const auto* p = std::get_if<PeriodicStateSpace>(&any); p && p->num_samples() > 1)
    return periodic(*p, run);
  return time_invariant(as_state_space(any, run.files.front().string()), run);
}

ResultTable run_campbell(const CampbellRun& run) {
  const CampbellSpec spec = read_campbell_spec(run.spec, run.progress);
  CampbellOptions co;
  co.num_blades = run.blades;
  co.mac_threshold = spec.mac_threshold;
  co.floquet = run.floquet;
  co.floquet_options.transition.steps = run.steps;
  return campbell_table(campbell(spec.points, co), spec.parameter);
}

}  // namespace ase
