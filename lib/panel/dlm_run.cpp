#include "asekit/panel/dlm_run.hpp"

#include "asekit/core/error.hpp"
#include "asekit/io/mode_shapes.hpp"
#include "asekit/panel/nastran_aero_model.hpp"

namespace ase {

DlmSetup dlm_setup(const DlmRun& run) {
  const NastranAeroModel aero = read_nastran_aero_model(run.deck);
  const ModeShapes modes = read_mode_shapes(run.modes);
  DlmSetup s{nastran_dlm_model(aero, modes, run.gust), aero.mach_k, {}};
  if (run.machs.empty() != run.ks.empty())
    throw InputError("--mach and --k go together (found only " +
                     std::string(run.machs.empty() ? "--k" : "--mach") + ")");
  if (!run.machs.empty()) s.pairs = mkaero_pairs(run.machs, run.ks);
  if (s.pairs.empty())
    throw InputError(run.deck.string() +
                     ": no MKAERO1/MKAERO2 card; give the pairs with --mach and --k");
  s.options.kernel = dlm_kernel_from_string(run.kernel);
  s.options.integrals = kernel_integrals_from_string(run.integrals);
  s.options.threads = run.threads;
  return s;
}

}  // namespace ase
