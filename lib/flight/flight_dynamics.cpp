#include "asekit/flight/flight_dynamics.hpp"

#include "asekit/core/error.hpp"

namespace ase {

namespace {

const char* const kColumns[10] = {
    "u", "v", "w", "p", "q", "r", "collective", "longitudinal_cyclic", "lateral_cyclic", "pedal"};
const char* const kColumnUnits[10] = {"m/s",   "m/s", "m/s", "rad/s", "rad/s",
                                      "rad/s", "rad", "rad", "rad",   "rad"};
const char* const kRows[6] = {"X", "Y", "Z", "L", "M", "N"};

}  // namespace

StabilityDerivatives stability_derivatives(const FreeFlightModel& model, const FlightTrim& trim,
                                           const DerivativeSteps& steps) {
  if (!trim.converged)
    throw InputError("flight derivatives: the trim did not converge (" + trim.message + ")");
  const size_t nr = model.vehicle().rotors.size();
  StabilityDerivatives d;
  d.rotor_state.assign(nr, Eigen::Matrix<double, 6, 6>::Zero());
  d.rotor_control.assign(nr, Eigen::Matrix<double, 6, 4>::Zero());
  d.rotor_torque = Matrix::Zero(static_cast<Eigen::Index>(nr), 10);
  for (int j = 0; j < 10; ++j) {
    const double h = j < 3 ? steps.velocity : j < 6 ? steps.rate : steps.control;
    FlightState xp = trim.state, xm = trim.state;
    PilotControls cp = trim.pilot, cm = trim.pilot;
    if (j < 6) {
      xp(j) += h;
      xm(j) -= h;
    } else {
      cp(j - 6) += h;
      cm(j - 6) -= h;
    }
    const FlightLoads lp = model.loads(xp, cp, &trim.loads), lm = model.loads(xm, cm, &trim.loads);
    if (!lp.converged || !lm.converged)
      throw NumericalError(std::string("flight derivatives: column ") + kColumns[j] +
                           ": perturbed rotor solution did not converge (" +
                           (lp.converged ? lm.message : lp.message) + ")");
    const BodyLoads col = (lp.total - lm.total) / (2 * h);
    if (j < 6)
      d.state.col(j) = col;
    else
      d.control.col(j - 6) = col;
    for (size_t i = 0; i < nr; ++i) {
      const BodyLoads ci = (lp.per_rotor[i] - lm.per_rotor[i]) / (2 * h);
      d.rotor_torque(static_cast<Eigen::Index>(i), j) =
          (lp.rotors[i].torque - lm.rotors[i].torque) / (2 * h);
      if (j < 6)
        d.rotor_state[i].col(j) = ci;
      else
        d.rotor_control[i].col(j - 6) = ci;
    }
  }
  return d;
}

StateSpace flight_dynamics_model(const FreeFlightModel& model, const FlightTrim& trim,
                                 const StabilityDerivatives& d) {
  const FlightVehicle& v = model.vehicle();
  const RigidBodyJacobian J = rigid_body_jacobian(v.airframe, v.gravity, trim.state);
  Eigen::Matrix<double, 9, 9> A = J.A;
  A.leftCols<6>() += J.B * d.state;
  const Eigen::Matrix<double, 9, 4> B = J.B * d.control;
  SignalList states;
  const char* names[9] = {"u", "v", "w", "p", "q", "r", "phi", "theta", "psi"};
  const char* units[9] = {"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s", "rad", "rad", "rad"};
  const char* desc[9] = {"body velocity x (forward)",
                         "body velocity y (right)",
                         "body velocity z (down)",
                         "roll rate",
                         "pitch rate",
                         "yaw rate",
                         "roll angle (3-2-1 Euler)",
                         "pitch angle (3-2-1 Euler)",
                         "heading (3-2-1 Euler)"};
  for (int i = 0; i < 9; ++i) {
    Signal s;
    s.name = names[i];
    s.unit = units[i];
    s.description = std::string(desc[i]) + ", perturbation from the trim, body axes";
    s.derivative_order = 1;
    states.push_back(s);
  }
  OperatingPoint op;
  const FreeFlightCondition& c = trim.condition;
  op.set("speed", c.speed, "m/s");
  op.set("flight_path_angle", c.flight_path_angle, "rad");
  op.set("sideslip", c.sideslip, "rad");
  op.set("turn_rate", c.turn_rate, "rad/s");
  op.set("p", trim.state(3), "rad/s");
  op.set("q", trim.state(4), "rad/s");
  op.set("r", trim.state(5), "rad/s");
  op.set("pitch", trim.state(7), "rad");
  op.set("roll", trim.state(6), "rad");
  op.set("u", trim.state(0), "m/s");
  op.set("v", trim.state(1), "m/s");
  op.set("w", trim.state(2), "m/s");
  for (int i = 0; i < 4; ++i)
    op.set(pilot_control_signals()[static_cast<size_t>(i)].name, trim.pilot(i), "rad");
  op.set("mass", v.airframe.mass, "kg");
  op.set("gravity", v.gravity, "m/s^2");
  for (size_t i = 0; i < v.rotors.size(); ++i) {
    // NAME_quantity: operating-point names stay identifiers (MATLAB struct fields).
    const std::string p = v.rotors[i].name + "_";
    const FlightRotorLoads& l = trim.loads.rotors[i];
    op.set(p + "rotor_speed", v.rotors[i].rotor.rotor_speed, "rad/s");
    op.set(p + "rho", v.rotors[i].rotor.air_density, "kg/m^3");
    op.set(p + "thrust", l.thrust, "N");
    op.set(p + "torque", l.torque, "N*m");
    op.set(p + "advance_ratio", l.advance_ratio, "");
    op.set(p + "induced_inflow", l.induced_inflow, "");
  }
  op.set_info("model", "asekit free flight, quasistatic rotors (lib/flight/flight_dynamics.hpp)");
  op.set_info("axes", "body: x forward, y right, z down; Euler 3-2-1");
  Matrix C = Matrix::Identity(9, 9), D = Matrix::Zero(9, 4);
  SignalList outputs = states;
  return StateSpace::without_disturbances(A, B, C, D, states, pilot_control_signals(), outputs, op);
}

ResultTable derivative_table(const FreeFlightModel& model, const StabilityDerivatives& d) {
  ResultTable t("derivatives",
                {{"component", ""}, {"force", ""}, {"variable", ""}, {"value", ""}, {"unit", ""}});
  auto add = [&t](const std::string& comp, const Eigen::Matrix<double, 6, 6>& s,
                  const Eigen::Matrix<double, 6, 4>& c) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 10; ++j) {
        const std::string unit = std::string(i < 3 ? "N" : "N*m") + "/(" + kColumnUnits[j] + ")";
        t.add_row({comp, std::string(kRows[i]), std::string(kColumns[j]),
                   j < 6 ? s(i, j) : c(i, j - 6), unit});
      }
  };
  add("total", d.state, d.control);
  for (size_t i = 0; i < d.rotor_state.size(); ++i) {
    const std::string& name = model.vehicle().rotors[i].name;
    add(name, d.rotor_state[i], d.rotor_control[i]);
    if (d.rotor_torque.rows() > static_cast<Eigen::Index>(i))
      for (int j = 0; j < 10; ++j)
        t.add_row({name, std::string("Q"), std::string(kColumns[j]),
                   d.rotor_torque(static_cast<Eigen::Index>(i), j),
                   std::string("N*m/(") + kColumnUnits[j] + ")"});
  }
  return t;
}

}  // namespace ase
