#include "asekit/flight/flight_trim.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "asekit/core/error.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

namespace {

const std::vector<std::string> kVariables = {
    "collective", "longitudinal_cyclic", "lateral_cyclic", "pedal", "pitch", "roll"};
const std::vector<std::string> kTargets = {"X", "Y", "Z", "L", "M", "N"};

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::vector<int> indices(const std::vector<std::string>& names,
                         const std::vector<std::string>& known, const char* what) {
  std::vector<int> out;
  for (const std::string& n : names) {
    const auto it = std::find(known.begin(), known.end(), n);
    if (it == known.end())
      throw InputError(std::string("free-flight trim: unknown ") + what + " '" + n +
                       "', expected one of " + joined(known));
    const int i = static_cast<int>(it - known.begin());
    if (std::find(out.begin(), out.end(), i) != out.end())
      throw InputError(std::string("free-flight trim: ") + what + " '" + n + "' given twice");
    out.push_back(i);
  }
  return out;
}

// The unknown vector z (all six: the four pilot controls, pitch, roll) to the state and controls.
struct Point {
  FlightState x;
  PilotControls pilot;
};

Point point_at(const FreeFlightCondition& c, const Eigen::Matrix<double, 6, 1>& z) {
  Point p;
  p.pilot = z.head<4>();
  p.x.setZero();
  p.x.segment<3>(0) = flight_velocity(c, z(5), z(4));
  p.x(6) = z(5);
  p.x(7) = z(4);
  p.x(8) = c.heading;
  const double st = std::sin(z(4)), ct = std::cos(z(4)), sp = std::sin(z(5)), cp = std::cos(z(5));
  p.x.segment<3>(3) = c.turn_rate * Eigen::Vector3d(-st, sp * ct, cp * ct);
  return p;
}

}  // namespace

Eigen::Vector3d flight_velocity(const FreeFlightCondition& c, double phi, double theta) {
  const double V = c.speed, b = c.sideslip, g = c.flight_path_angle;
  if (V == 0) return Eigen::Vector3d::Zero();
  // Climb rate: V cos(beta) (cos(alpha) sin(theta) - sin(alpha) cos(phi) cos(theta))
  //   - V sin(beta) sin(phi) cos(theta) = V sin(gamma); with A = sin(theta),
  // B = cos(phi) cos(theta): A cos(alpha) - B sin(alpha) = rho sin(delta - alpha).
  const double A = std::sin(theta), B = std::cos(phi) * std::cos(theta);
  const double rho = std::hypot(A, B), delta = std::atan2(A, B);
  const double s =
      (std::sin(g) + std::sin(b) * std::sin(phi) * std::cos(theta)) / (rho * std::cos(b));
  if (!(std::abs(s) <= 1))
    throw InputError("free-flight trim: flight-path angle " + format_double(g) +
                     " rad cannot be flown at pitch " + format_double(theta) + ", roll " +
                     format_double(phi) + " and sideslip " + format_double(b) + " rad");
  const double alpha = delta - std::asin(s);
  return V *
         Eigen::Vector3d(std::cos(alpha) * std::cos(b), std::sin(b), std::sin(alpha) * std::cos(b));
}

FlightTrim trim_free_flight(const FreeFlightModel& model, const FlightTrimSpec& spec) {
  const FreeFlightCondition& c = spec.condition;
  if (!(c.speed >= 0) || !std::isfinite(c.speed))
    throw InputError("free-flight trim: speed = " + format_double(c.speed) +
                     ", expected >= 0 (m/s)");
  if (!(std::abs(c.flight_path_angle) < std::numbers::pi / 2))
    throw InputError("free-flight trim: flight_path_angle = " + format_double(c.flight_path_angle) +
                     ", expected |gamma| < pi/2 (rad)");
  if (!std::isfinite(c.turn_rate) || (c.turn_rate != 0 && c.speed == 0))
    throw InputError("free-flight trim: turn_rate = " + format_double(c.turn_rate) +
                     " rad/s with speed = " + format_double(c.speed) +
                     " m/s, expected a turn at a positive speed (a turn on the spot is a yaw "
                     "rotation, not a steady turn)");
  const std::vector<int> var = indices(spec.variables, kVariables, "variable");
  const std::vector<int> tgt = indices(spec.targets, kTargets, "target");
  if (tgt.size() > var.size())
    throw InputError("free-flight trim: " + std::to_string(tgt.size()) + " targets (" +
                     joined(spec.targets) + ") but " + std::to_string(var.size()) + " variables (" +
                     joined(spec.variables) + "), expected at most as many targets as variables");
  const FlightVehicle& v = model.vehicle();
  const double weight = v.airframe.mass * v.gravity;
  const double scale_f = std::max(weight, 1.0), scale_m = scale_f * v.rotors.front().rotor.radius;
  auto scale = [&](int t) { return t < 3 ? scale_f : scale_m; };

  FlightTrim out;
  out.condition = c;
  out.variables = spec.variables;
  out.targets = spec.targets;
  Eigen::Matrix<double, 6, 1> z;
  z << spec.pilot_start, spec.pitch_start, spec.roll_start;
  const auto m = static_cast<Eigen::Index>(var.size()), n = static_cast<Eigen::Index>(tgt.size());

  // Residual of the targets (scaled) at z, with the rotor solutions for warm starts.
  struct Eval {
    FlightLoads loads;
    BodyLoads all;
    Vector r;
  };
  auto evaluate = [&](const Eigen::Matrix<double, 6, 1>& zz, const FlightLoads* start) {
    const Point p = point_at(c, zz);
    Eval e;
    e.loads = model.loads(p.x, p.pilot, start);
    // Steady motion: m V' and I omega' (the loads with the weight when omega = 0).
    const FlightState d = rigid_body_rates(v.airframe, v.gravity, p.x, e.loads.total);
    e.all.head<3>() = v.airframe.mass * d.segment<3>(0);
    e.all.tail<3>() = v.airframe.inertia * d.segment<3>(3);
    e.r.resize(n);
    for (Eigen::Index k = 0; k < n; ++k) e.r(k) = e.all(tgt[k]) / scale(tgt[k]);
    return e;
  };
  auto finish = [&](const Eval& e, bool ok, std::string msg) {
    const Point p = point_at(c, z);
    out.state = p.x;
    out.pilot = p.pilot;
    out.loads = e.loads;
    out.residual = e.all;
    out.converged = ok;
    out.message = std::move(msg);
    return out;
  };
  auto worst = [&](const Eval& e) {
    Eigen::Index k = 0;
    if (n > 0) e.r.cwiseAbs().maxCoeff(&k);
    if (n == 0) return std::string("no targets");
    const int t = tgt[k];
    return "residual " + kTargets[t] + " = " + format_double(e.all(t)) + (t < 3 ? " N" : " N m") +
           " remains (" + format_double(std::abs(e.r(k))) + " of the " +
           (t < 3 ? "weight" : "weight times the rotor radius") + ")";
  };

  Eval cur = evaluate(z, nullptr);
  for (int it = 0;; ++it) {
    if (!cur.loads.converged) return finish(cur, false, cur.loads.message);
    const double res = n > 0 ? cur.r.cwiseAbs().maxCoeff() : 0.0;
    out.history.push_back({it, res});
    if (res < spec.tolerance) return finish(cur, true, "");
    if (it >= spec.max_iterations)
      return finish(cur, false,
                    "free-flight trim did not converge in " + std::to_string(it) +
                        " iterations: " + worst(cur));
    Matrix J(n, m);
    for (Eigen::Index j = 0; j < m; ++j) {
      Eigen::Matrix<double, 6, 1> zp = z, zm = z;
      zp(var[j]) += spec.step;
      zm(var[j]) -= spec.step;
      const Eval ep = evaluate(zp, &cur.loads), em = evaluate(zm, &cur.loads);
      if (!ep.loads.converged || !em.loads.converged)
        return finish(cur, false, !ep.loads.converged ? ep.loads.message : em.loads.message);
      J.col(j) = (ep.r - em.r) / (2 * spec.step);
    }
    const Vector dz = -J.completeOrthogonalDecomposition().solve(cur.r);
    double lambda = 1;
    for (int half = 0; half < 6; ++half, lambda *= 0.5) {
      Eigen::Matrix<double, 6, 1> zt = z;
      for (Eigen::Index j = 0; j < m; ++j) zt(var[j]) += lambda * dz(j);
      Eval trial = evaluate(zt, &cur.loads);
      const bool better =
          trial.loads.converged && (n == 0 || trial.r.norm() < cur.r.norm() || half == 5);
      if (better) {
        z = zt;
        cur = std::move(trial);
        break;
      }
    }
  }
}

}  // namespace ase
