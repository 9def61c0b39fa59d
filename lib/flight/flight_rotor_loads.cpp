#include "asekit/flight/flight_rotor_loads.hpp"

#include <cmath>
#include <memory>

#include "asekit/core/error.hpp"
#include "asekit/flight/detail/steady_rate_rotor.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/rotor/rotor_file.hpp"

namespace ase {

namespace {

struct Averages {
  Eigen::Vector3d force, moment;
  double thrust = 0, ct = 0, torque = 0;
};

// Period averages of the hub loads over the stations of a trimmed orbit, with the freestream as
// the gust input.
Averages orbit_averages(const NonlinearModel& model, const TrimResult& trim, const Vector& w) {
  const SignalList& out = model.outputs();
  const int ifx = find_signal(out, "hub_force_x"), ify = find_signal(out, "hub_force_y"),
            imx = find_signal(out, "hub_moment_x"), imy = find_signal(out, "hub_moment_y"),
            ilift = find_signal(out, "lift"), it = find_signal(out, "thrust"),
            ict = find_signal(out, "CT"), iq = find_signal(out, "torque");
  const Vector sum = orbit_output_averages(model, trim, w);
  Averages a;
  // With shaft_angle = 0 the `lift` output is the total hub force along the shaft (aerodynamic
  // plus the blades' inertial shears), the companion of hub_force_x/y.
  a.force = Eigen::Vector3d(sum(ifx), sum(ify), sum(ilift));
  a.torque = sum(iq);
  // The shaft drives the rotor against the aerodynamic torque: the rotor puts -Q on the hub.
  a.moment = Eigen::Vector3d(sum(imx), sum(imy), -a.torque);
  a.thrust = sum(it);
  a.ct = sum(ict);
  return a;
}

}  // namespace

FlightRotorLoads flight_rotor_loads(const FlightRotor& r, const Eigen::Vector3d& air_velocity,
                                    const Eigen::Vector3d& angular_velocity,
                                    const Eigen::Vector3d& controls, const FlightRotorLoads* start,
                                    const TrimOptions& options) {
  const Eigen::Matrix3d E = rotor_frame(r);
  const Eigen::Vector3d a = E.transpose() * air_velocity;  // rotor hub axes (mirrored for -1)
  // The airframe's angular velocity in the rotor's hub axes (an axial vector: det(E) E^T w):
  // about the shaft it adds to the blades' inertial rotor speed, in the disk plane it turns the
  // shaft under the blades (rigid blades; elastic blades do not feel it yet).
  const double det = E.determinant();
  const Eigen::Vector3d wr = det * (E.transpose() * angular_velocity);
  RotorParameters p = r.rotor;
  p.rotor_speed += wr(2);
  const bool turning = !p.elastic && (wr(0) != 0 || wr(1) != 0);
  p.advance_ratio = 0;
  p.shaft_angle = 0;
  const double vt = p.rotor_speed * p.radius;
  FlightRotorLoads out;
  out.advance_ratio = std::hypot(a(0), a(1)) / vt;
  out.climb_inflow = -a(2) / vt + 0.0;  // + 0.0: no -0 in reports
  const double mu = out.advance_ratio, lc = out.climb_inflow;
  Vector w = Vector::Zero(3);
  w << a(0), a(1), a(2);
  const Vector u = controls;
  Vector x_guess = start ? start->x0 : Vector();
  // Induced inflow: a start away from zero (momentum theory divides by the total inflow), then
  // the fixed point lambda_i = g(lambda_i) by relaxed and secant steps, as trim_rotor() does.
  double li = start ? start->induced_inflow : 0.05, li_prev = 0, h_prev = 0;
  for (int it = 0; it < 60; ++it) {
    p.inflow_ratio = li;
    std::unique_ptr<NonlinearModel> model_ptr;
    if (turning)
      model_ptr = std::make_unique<detail::SteadyRateRotor>(p, wr(0), wr(1));
    else
      model_ptr = std::make_unique<RotorModel>(p);
    const NonlinearModel& model = *model_ptr;
    const TrimResult trim = trim_periodic(model, u, w, {}, {}, options, x_guess);
    out.inflow_iterations = it + 1;
    if (!trim.converged) {
      out.message = "rotor '" + r.name + "': periodic trim did not converge: " + trim.message;
      return out;
    }
    const Averages av = orbit_averages(model, trim, w);
    const double lam = lc + li;
    const double target = av.ct / (2.0 * std::sqrt(mu * mu + lam * lam + 1e-300));
    const double h = target - li;
    out.x0 = trim.x0;
    x_guess = trim.x0;
    if (std::abs(h) < 1e-10 * std::max(1e-3, std::abs(li))) {
      out.converged = true;
      out.force = E * av.force;
      out.moment = det * (E * av.moment);
      out.thrust = av.thrust;
      out.thrust_coefficient = av.ct;
      out.torque = av.torque;
      out.induced_inflow = li;
      return out;
    }
    double next = li + 0.5 * h;
    if (it > 0 && std::abs(h - h_prev) > 1e-14 * std::max(1.0, std::abs(h))) {
      const double secant = li - h * (li - li_prev) / (h - h_prev);
      if (std::isfinite(secant)) next = secant;
    }
    li_prev = li;
    h_prev = h;
    li = next;
  }
  out.message = "rotor '" + r.name + "': momentum inflow did not converge in 60 iterations " +
                "(lambda_i = " + format_double(li) + ", mu = " + format_double(mu) +
                ", lambda_c = " + format_double(lc) + "; vortex-ring state?)";
  return out;
}

}  // namespace ase
