#include "asekit/analysis/relinearizable.hpp"

#include <algorithm>
#include <charconv>

#include "asekit/core/error.hpp"

namespace ase {
namespace {

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

}  // namespace

std::string RelinearizableModel::parameter_name(const std::string& name) const {
  const auto names = parameters();
  return std::find(names.begin(), names.end(), name) != names.end() ? name : std::string();
}

std::function<Matrix(double)> operating_point_state_matrix(
    std::shared_ptr<const RelinearizableModel> model, const std::string& parameter) {
  const OperatingPoint base = model->nominal();
  return operating_point_state_matrix(std::move(model), parameter, base);
}

OperatingPoint sweep_point(const RelinearizableModel& model, const std::string& parameter,
                           const OperatingPoint& base, double value) {
  const auto names = model.parameters();
  const std::string swept = model.parameter_name(parameter);
  if (swept.empty()) {
    throw InputError("cannot sweep '" + parameter + "': the model exposes the parameters " +
                     join(names));
  }
  // By canonical names, each once; a value of the swept parameter in `base` (a nominal value)
  // is replaced.
  OperatingPoint out;
  out.info = base.info;
  for (const auto& p : base.parameters) {
    const std::string name = model.parameter_name(p.name);
    if (name.empty()) {
      throw InputError("unknown operating-point parameter '" + p.name + "': the model exposes " +
                       join(names));
    }
    if (name == swept) continue;
    if (out.get(name)) {
      throw InputError("operating-point parameter '" + name + "' is given twice (also as '" +
                       p.name + "'); give it once");
    }
    out.set(name, p.value, p.unit);
  }
  out.set(swept, value);
  return out;
}

OperatingPoint model_point(const RelinearizableModel& model, const OperatingPoint& given) {
  OperatingPoint out = model.nominal();
  std::vector<std::string> seen;
  for (const auto& p : given.parameters) {
    const std::string name = model.parameter_name(p.name);
    if (name.empty()) {
      throw InputError("unknown operating-point parameter '" + p.name + "': the model exposes " +
                       join(model.parameters()));
    }
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
      throw InputError("operating-point parameter '" + name + "' is given twice (also as '" +
                       p.name + "'); give it once");
    }
    seen.push_back(name);
    out.set(name, p.value, p.unit);
  }
  return out;
}

std::function<Matrix(double)> operating_point_state_matrix(
    std::shared_ptr<const RelinearizableModel> model, const std::string& parameter,
    const OperatingPoint& base) {
  const OperatingPoint fixed = sweep_point(*model, parameter, base, 0.0);  // validates the names
  const std::string swept = model->parameter_name(parameter);
  return [model, swept, fixed](double p) {
    OperatingPoint op = fixed;
    op.set(swept, p);
    try {
      return model->linearize(op).A();
    } catch (const NumericalError& e) {
      // Name the point (a trim that does not converge there, ...): shortest round-trip value.
      char buf[32];
      const auto end = std::to_chars(buf, buf + sizeof buf, p).ptr;
      throw NumericalError("at " + swept + " = " + std::string(buf, end) + ": " + e.what());
    }
  };
}

}  // namespace ase
