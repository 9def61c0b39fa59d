#include "asekit/rotor/trim_report.hpp"

#include "asekit/core/error.hpp"
#include "asekit/rotor/trim.hpp"

namespace ase {

ResultDocument trim_report(const RotorSpec& spec, const RotorTrim& rt, int harmonics_count) {
  if (harmonics_count < 0 || harmonics_count > 20)
    throw InputError("harmonics: found " + std::to_string(harmonics_count) + ", expected 0 to 20");
  const TrimResult& r = rt.trim;
  const RotorModel model(rt.rotor);
  ResultDocument d;
  d.tool = "ase-trim";
  d.metadata = {{"model", spec.name}, {"converged", r.converged ? "true" : "false"}};
  if (!r.converged) d.metadata.emplace_back("message", r.message);

  ResultTable summary("summary", {{"quantity", ""}, {"value", ""}, {"unit", ""}});
  if (rt.rotor.wind_turbine) {
    summary.add_row({std::string("axial_induction"), rt.rotor.axial_induction, std::string()});
  } else {
    // The model's inflow_ratio output is the total mean inflow (with Pitt-Peters the
    // non-induced part lambda_f plus lambda_0).
    const int inflow_output = find_signal(model.outputs(), "inflow_ratio");
    const double mean_inflow =
        inflow_output >= 0 ? orbit_output_averages(model, r)(inflow_output) : rt.rotor.inflow_ratio;
    summary.add_row({std::string("inflow_ratio"), mean_inflow, std::string()});
    summary.add_row({std::string("shaft_angle"), rt.rotor.shaft_angle, std::string("rad")});
  }
  summary.add_row({std::string("newton_iterations"), static_cast<long long>(rt.newton_iterations),
                   std::string()});
  summary.add_row({std::string("inflow_iterations"), static_cast<long long>(rt.inflow_iterations),
                   std::string()});

  ResultTable controls("controls", {{"input", ""}, {"value", ""}, {"unit", ""}});
  for (std::size_t i = 0; i < model.inputs().size(); ++i)
    controls.add_row(
        {model.inputs()[i].name, r.u(static_cast<Eigen::Index>(i)), model.inputs()[i].unit});

  ResultTable variables("trim_variables", {{"variable", ""}, {"value", ""}});
  for (std::size_t i = 0; i < r.variables.size(); ++i)
    variables.add_row({r.variables[i], r.variable_values[i]});

  ResultTable targets("targets", {{"output", ""}, {"value", ""}, {"target", ""}, {"residual", ""}});
  for (std::size_t i = 0; i < r.targets.size(); ++i)
    targets.add_row({r.targets[i].output, r.achieved[i], r.targets[i].value,
                     r.achieved[i] - r.targets[i].value});

  std::vector<TableColumn> hcols{{"state", ""}, {"mean", ""}};
  for (int k = 1; k <= harmonics_count; ++k) {
    hcols.push_back({"cos" + std::to_string(k), ""});
    hcols.push_back({"sin" + std::to_string(k), ""});
  }
  ResultTable harm("harmonics", std::move(hcols));
  // Displacement DOFs, then the Pitt-Peters inflow states when present.
  std::vector<int> reported;
  for (int s = 0; s < model.num_dofs(); ++s) reported.push_back(s);
  if (rt.rotor.dynamic_inflow)
    for (int i = 0; i < 3; ++i) reported.push_back(2 * model.num_dofs() + i);
  for (const int s : reported) {
    std::vector<double> v;
    for (const auto& x : r.orbit) v.push_back(x(s));
    const Vector h = harmonics(v, harmonics_count);
    std::vector<TableCell> row{model.states()[static_cast<std::size_t>(s)].name};
    for (Eigen::Index k = 0; k < h.size(); ++k) row.emplace_back(h(k));
    harm.add_row(std::move(row));
  }

  ResultTable history("history", {{"iteration", ""}, {"periodicity", ""}, {"targets", ""}});
  for (const auto& it : r.history)
    history.add_row(
        {static_cast<long long>(it.iteration), it.periodicity_residual, it.target_residual});
  d.tables = {summary, controls, variables, targets, harm, history};
  return d;
}

}  // namespace ase
