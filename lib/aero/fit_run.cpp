#include "asekit/aero/fit_run.hpp"

#include "asekit/aero/gaf_file.hpp"
#include "asekit/core/error.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

FitRunResult run_fit(const FitRun& run) {
  const GafSet set = read_gaf_source(run.source);
  FitRunResult r;
  if (run.mach >= 0.0) {
    r.table = set.at_mach(run.mach, GafInterpolation::linear);
  } else if (set.tables.size() == 1) {
    r.table = set.tables.front();
  } else {
    throw InputError(run.source.string() + ": " + std::to_string(set.tables.size()) +
                     " Mach numbers (" + format_double(set.min_mach()) + " to " +
                     format_double(set.max_mach()) + "); choose one with --mach");
  }
  r.options = run.options;
  if (run.optimize_lags) {
    r.optimization = optimize_lags(r.table, run.options, run.bounds);
    r.fit = r.optimization->fit;
    r.options = r.optimization->options;
  } else {
    r.fit = fit_rational(r.table, r.options);
  }
  r.report = make_fit_report(r.table, r.fit, r.options);
  return r;
}

}  // namespace ase
