#include "asekit/aeroelastic/deck_flutter.hpp"

#include <numbers>

#include "asekit/core/error.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

ModalStructure modal_structure_from_modes(const ModeShapes& modes) {
  const int n = modes.num_modes();
  ModalStructure s;
  s.M = Matrix::Zero(n, n);
  s.C = Matrix::Zero(n, n);
  s.K = Matrix::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const auto& m = modes.modes[static_cast<std::size_t>(i)];
    if (!(m.generalized_mass > 0.0) || !(m.frequency_hz >= 0.0))
      throw InputError(modes.source + ": mode " + std::to_string(m.id) + " has generalized mass " +
                       format_double(m.generalized_mass) + " and frequency " +
                       format_double(m.frequency_hz) + " Hz, expected a mass > 0, frequency >= 0");
    const double w = 2.0 * std::numbers::pi * m.frequency_hz;
    s.M(i, i) = m.generalized_mass;
    s.K(i, i) = m.generalized_mass * w * w;
    s.names.push_back("mode" + std::to_string(m.id));
  }
  return s;
}

DeckFlutter deck_flutter(const std::filesystem::path& deck, const std::filesystem::path& modes,
                         const DeckFlutterOptions& options) {
  const NastranAeroModel aero = read_nastran_aero_model(deck);
  if (aero.flutter.empty())
    throw InputError(deck.string() + ": no FLUTTER card (with its FLFACT lists) to run");
  if (aero.mach_k.empty())
    throw InputError(deck.string() + ": no MKAERO1/MKAERO2 card: the flutter cases need GAFs");
  const ModeShapes shapes = read_mode_shapes(modes);
  const ModalStructure structure = modal_structure_from_modes(shapes);
  // The modal columns only: p-k uses Q_hh.
  const DlmModel model = nastran_dlm_model(aero, shapes, false);
  const GafSet set = dlm_gaf_set(model, aero.mach_k, options.dlm, options.progress);
  DeckFlutter r{deck.string(), modes.string(), model.layout.num_boxes(), {}, aero.warnings};
  r.warnings.insert(r.warnings.end(), shapes.warnings.begin(), shapes.warnings.end());
  for (const NastranFlutterCase& c : aero.flutter) {
    GafTable table;
    try {
      table = set.at_mach(c.mach);
    } catch (const InputError& e) {
      throw InputError(deck.string() + ": FLUTTER " + std::to_string(c.id) + ": Mach " +
                       format_double(c.mach) + " is not covered by the MKAERO pairs: " + e.what());
    }
    PkOptions pk = options.pk;
    pk.interpolation = c.interpolation;
    r.cases.push_back({c, pk_flutter(structure, table, c.density, c.velocities, pk)});
  }
  return r;
}

std::vector<ResultTable> deck_flutter_tables(const DeckFlutter& result) {
  std::vector<ResultTable> out;
  for (const DeckFlutterCase& c : result.cases) {
    std::vector<ResultTable> t = flutter_tables(c.sweep);
    if (out.empty()) {
      for (const ResultTable& x : t) {
        ResultTable h(x.name, {{"flutter_id", ""}, {"mach", ""}, {"density", "kg/m^3"}});
        h.columns.insert(h.columns.end(), x.columns.begin(), x.columns.end());
        out.push_back(std::move(h));
      }
    }
    for (std::size_t i = 0; i < t.size(); ++i)
      for (std::vector<TableCell>& row : t[i].rows) {
        row.insert(row.begin(), {static_cast<long long>(c.card.id), c.card.mach, c.card.density});
        out[i].add_row(std::move(row));
      }
  }
  return out;
}

}  // namespace ase
