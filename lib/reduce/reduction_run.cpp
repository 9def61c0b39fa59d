#include "asekit/reduce/reduction_run.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "asekit/core/error.hpp"
#include "asekit/core/interconnect.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/reduce/balanced.hpp"
#include "asekit/reduce/common_basis.hpp"
#include "asekit/reduce/modal.hpp"
#include "asekit/reduce/reduction_error.hpp"
#include "asekit/reduce/residualize.hpp"

namespace ase {
namespace {

using Request = ReductionRequest;

TableCell finite(double x) { return std::isfinite(x) ? TableCell(x) : TableCell(); }

void say(const Request& q, const std::string& text) {
  if (q.progress) q.progress(text);
}

Balancing balancing(const Request& q) {
  return q.variant == "square-root" ? Balancing::square_root
                                    : Balancing::balancing_free;
}

ReductionResult reduce(const StateSpace& sys, const Request& q) {
  if (q.method == "balanced" || q.method == "spa") {
    BalancedOptions o;
    o.method =
        q.method == "spa" ? BalancedMethod::singular_perturbation : BalancedMethod::truncation;
    o.balancing = balancing(q);
    o.order = q.order;
    o.tolerance = q.tolerance;
    o.alpha = q.alpha;
    o.equilibrate = q.equilibrate;
    if (q.band_hz.size() == 2)  // frequency-limited Gramians of the band
      o.band_rad_s = std::array<double, 2>{2.0 * std::numbers::pi * q.band_hz[0],
                                           2.0 * std::numbers::pi * q.band_hz[1]};
    return balanced_reduce(sys, o);
  }
  if (q.method != "modal" && q.method != "residualize")
    throw InputError("--method '" + q.method + "': expected modal, residualize, balanced or spa");
  if (q.tolerance)
    throw InputError(
        "--tol applies to --method balanced and spa; modal methods select "
        "modes with --order, --band, --max-damping, --modes");
  if (q.method == "residualize" && !q.states.empty()) return residualize_states(sys, q.states);
  ModalReduceOptions o;
  if (q.order) o.structural.count = *q.order;
  if (q.band_hz.size() == 2) o.structural.min_hz = q.band_hz[0], o.structural.max_hz = q.band_hz[1];
  o.structural.max_damping = q.max_damping;
  o.structural.dominant = q.modes;
  o.aerodynamic = q.aero == "discard" ? AeroModes::discard : AeroModes::keep;
  o.residualize = q.method == "residualize";
  return modal_reduce(sys, o);
}

StateSpace read_plant(const Request& q, const AnyModel& model, const std::string& path) {
  StateSpace sys = as_state_space(model, path);
  if (!q.inputs.empty() || !q.outputs_kept.empty() || !q.disturbances.empty())
    sys = select(sys, q.inputs, q.outputs_kept, q.disturbances);
  return sys;
}

ResultTable summary_table() {
  return ResultTable("summary", {{"plant", ""},
                                 {"model", ""},
                                 {"output", ""},
                                 {"method", ""},
                                 {"original_order", ""},
                                 {"order", ""},
                                 {"num_unstable", ""},
                                 {"alpha", "1/s"},
                                 {"band_low_hz", "Hz"},
                                 {"band_high_hz", "Hz"},
                                 {"bound", ""},
                                 {"bound_guaranteed", ""},
                                 {"error_hinf", ""},
                                 {"error_peak_rad_s", "rad/s"},
                                 {"error_message", ""},
                                 {"reduced_max_real_part", "1/s"},
                                 {"reduced_stable", ""}});
}

void add_error(std::vector<TableCell>& row, const std::optional<ReductionError>& e) {
  row.push_back(e && e->ok ? finite(e->hinf) : TableCell());
  row.push_back(e && e->ok ? finite(e->peak_rad_s) : TableCell());
  row.push_back(e && !e->ok ? TableCell(e->message) : TableCell());
}

ResultTable hsv_table(const Vector& hsv, Eigen::Index kept) {
  ResultTable t("hsv", {{"index", ""}, {"hsv", ""}, {"kept", ""}});
  for (Eigen::Index k = 0; k < hsv.size(); ++k)
    t.add_row({static_cast<long long>(k + 1), hsv(k), k < kept});
  return t;
}

ResultTable frequency_table(const Request& q, const std::vector<StateSpace>& full,
                            const std::vector<const StateSpace*>& reduced) {
  if (q.frequency_range_hz.size() != 2)
    throw InputError("--freq-range: expected F0,F1 in Hz, found " +
                     std::to_string(q.frequency_range_hz.size()) + " values");
  const auto grid =
      log_frequencies(q.frequency_range_hz[0], q.frequency_range_hz[1], q.frequency_points);
  std::vector<TableColumn> cols{{"freq_hz", "Hz"},
                                {"sigma_max_full", ""},
                                {"sigma_max_reduced", ""},
                                {"sigma_max_error", ""}};
  if (q.common_basis) cols.insert(cols.begin(), {"plant", ""});
  ResultTable t("frequency_response", std::move(cols));
  for (std::size_t i = 0; i < full.size(); ++i)
    for (const auto& r : compare_frequency_response(full[i], *reduced[i], grid)) {
      std::vector<TableCell> row{r.freq_hz, r.full, r.reduced, r.error};
      if (q.common_basis) row.insert(row.begin(), static_cast<long long>(i + 1));
      t.add_row(std::move(row));
    }
  return t;
}

ReductionRun common(const Request& q) {
  if (q.method != "balanced")
    throw InputError(
        "--common-basis: balanced truncation only (--method balanced), found --method " + q.method);
  if (q.equilibrate)
    throw InputError(
        "--common-basis: --equilibrate would scale each plant differently; the "
        "plants must keep their common state coordinates");
  if (q.outputs.size() != q.plants.size())
    throw InputError("--common-basis: give one -o per PLANT (found " +
                     std::to_string(q.plants.size()) + " plants and " +
                     std::to_string(q.outputs.size()) + " outputs)");
  std::vector<StateSpace> plants;
  for (const auto& p : q.plants) plants.push_back(read_plant(q, read_model(p), p.string()));
  say(q, "common basis of " + std::to_string(plants.size()) + " plants, " +
             std::to_string(plants.front().num_states()) + " states ...");
  CommonBasisOptions o;
  o.balancing = balancing(q);
  o.order = q.order;
  o.tolerance = q.tolerance;
  o.alpha = q.alpha;
  const CommonBasisResult r = common_basis_reduce(plants, o);
  for (std::size_t i = 0; i < plants.size(); ++i)
    write_model(AnyModel(r.models[i].model), q.outputs[i]);
  ReductionRun out;
  ResultTable s = summary_table();
  for (std::size_t i = 0; i < plants.size(); ++i) {
    std::optional<ReductionError> e;
    if (q.compute_error) {
      say(q, "H-infinity error of plant " + std::to_string(i + 1) + " ...");
      e = reduction_error(plants[i], r.models[i]);
    }
    const bool stable = r.max_real_part[i] < 0.0;
    if (!stable)
      out.warnings.push_back("plant " + std::to_string(i + 1) + " " + q.plants[i].string() +
                             ": the reduced plant is not stable");
    std::vector<TableCell> row{static_cast<long long>(i + 1),
                               q.plants[i].string(),
                               q.outputs[i].string(),
                               r.models[i].method,
                               static_cast<long long>(plants[i].num_states()),
                               static_cast<long long>(r.V.cols()),
                               {},
                               {},
                               {},
                               {},
                               finite(r.bound),
                               r.bound_guaranteed};
    add_error(row, e);
    row.push_back(finite(r.max_real_part[i]));
    row.push_back(stable);
    s.add_row(std::move(row));
  }
  if (q.frequency_response) {
    std::vector<const StateSpace*> red;
    for (const auto& m : r.models) red.push_back(&m.model);
    out.frequency_table = frequency_table(q, plants, red);
  }
  out.document.tool = "ase-reduce";
  out.document.metadata = {{"method", "balanced-common"},
                           {"plants", std::to_string(plants.size())},
                           {"hsv", "common Hankel singular values (summed Gramians)"}};
  out.document.tables.push_back(std::move(s));
  out.document.tables.push_back(hsv_table(r.hsv, r.V.cols()));
  return out;
}

ReductionRun single(const Request& q) {
  if (q.plants.size() != 1)
    throw InputError("found " + std::to_string(q.plants.size()) +
                     " PLANT files: several plants are reduced together with --common-basis");
  if (q.outputs.size() != 1)
    throw InputError("found " + std::to_string(q.outputs.size()) + " outputs (-o) for one PLANT");
  const std::string plant = q.plants.front().string();
  const AnyModel model = read_model(q.plants.front());
  ReductionRun out;
  out.document.tool = "ase-reduce";
  ResultTable s = summary_table();
  if (!q.dofs.empty()) {  // CAMRAD's quasi-static reduction, written in second-order form
    const auto* so = std::get_if<SecondOrderModel>(&model);
    if (!so)
      throw InputError(plant + ": --dofs (quasi-static reduction) needs a second-order model");
    if (q.method != "residualize")
      throw InputError("--dofs: quasi-static reduction is --method residualize (found " + q.method +
                       ")");
    const SecondOrderModel r = quasi_static_reduce(*so, q.dofs);
    write_model(AnyModel(r), q.outputs.front());
    std::vector<TableCell> row{1LL,
                               plant,
                               q.outputs.front().string(),
                               std::string("quasi-static"),
                               static_cast<long long>(so->num_dofs()),
                               static_cast<long long>(r.num_dofs())};
    row.resize(s.columns.size());
    s.add_row(std::move(row));
    out.document.metadata = {{"order", "DOFs of the second-order model (static response exact)"}};
    out.document.tables.push_back(std::move(s));
    return out;
  }
  const StateSpace sys = read_plant(q, model, plant);
  say(q, "reducing " + std::to_string(sys.num_states()) + " states ...");
  const ReductionResult r = reduce(sys, q);
  write_model(AnyModel(r.model), q.outputs.front());
  std::optional<ReductionError> err;
  if (q.compute_error) {
    say(q, "H-infinity norm of the error system ...");
    err = reduction_error(sys, r);
  }
  if (q.frequency_response) out.frequency_table = frequency_table(q, {sys}, {&r.model});
  const bool band = r.method == "balanced-band";
  std::vector<TableCell> row{1LL,
                             plant,
                             q.outputs.front().string(),
                             r.method,
                             static_cast<long long>(sys.num_states()),
                             static_cast<long long>(r.model.num_states()),
                             static_cast<long long>(r.num_unstable),
                             r.hsv.size() > 0 ? TableCell(r.alpha) : TableCell(),
                             band ? finite(q.band_hz[0]) : TableCell(),
                             band ? finite(q.band_hz[1]) : TableCell(),
                             finite(r.bound),
                             std::isfinite(r.bound) ? TableCell(true) : TableCell()};
  add_error(row, err);
  row.resize(s.columns.size());
  s.add_row(std::move(row));
  if (band)
    out.document.metadata.emplace_back("hsv",
                                       "frequency-limited Hankel singular values of the "
                                       "stable part (Gawronski-Juang)");
  else if (r.hsv.size() > 0)
    out.document.metadata.emplace_back("hsv", "Hankel singular values of the stable part");
  out.document.tables.push_back(std::move(s));
  if (r.hsv.size() > 0)
    out.document.tables.push_back(hsv_table(r.hsv, r.model.num_states() - r.num_unstable));
  if (!r.modes.empty()) {
    ResultTable t("modes", {{"mode", ""},
                            {"kept", ""},
                            {"class", ""},
                            {"real", "1/s"},
                            {"imag", "1/s"},
                            {"freq_hz", "Hz"},
                            {"damping", ""},
                            {"dominant_states", ""}});
    for (std::size_t i = 0; i < r.modes.size(); ++i) {
      const auto& m = r.modes[i];
      t.add_row({static_cast<long long>(i + 1), m.kept,
                 std::string(m.structural ? "structural" : "aerodynamic"), m.eigenvalue.real(),
                 m.eigenvalue.imag(), m.frequency_hz, m.damping, m.dominant});
    }
    out.document.tables.push_back(std::move(t));
  }
  return out;
}

}  // namespace

ReductionRun run_reduction(const ReductionRequest& request) {
  return request.common_basis ? common(request) : single(request);
}

}  // namespace ase
