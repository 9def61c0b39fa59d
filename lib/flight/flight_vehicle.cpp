#include "asekit/flight/flight_vehicle.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "asekit/core/error.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

namespace {

std::string vec_text(const Eigen::Vector3d& v) {
  return "(" + format_double(v(0)) + ", " + format_double(v(1)) + ", " + format_double(v(2)) + ")";
}

}  // namespace

const SignalList& pilot_control_signals() {
  static const SignalList s = [] {
    SignalList l;
    auto add = [&l](const char* n, const char* d) {
      Signal x;
      x.name = n;
      x.unit = "rad";
      x.description = d;
      l.push_back(x);
    };
    add("collective", "pilot collective (blade pitch through the mixing)");
    add("longitudinal_cyclic", "pilot longitudinal cyclic");
    add("lateral_cyclic", "pilot lateral cyclic");
    add("pedal", "pilot pedal");
    return l;
  }();
  return s;
}

Eigen::Matrix3d rotor_frame(const FlightRotor& r) {
  const double ns = r.shaft.norm();
  if (!(ns > 0) || !std::isfinite(ns))
    throw InputError("free flight: rotor '" + r.name + "' shaft = " + vec_text(r.shaft) +
                     ", expected a nonzero direction");
  const Eigen::Vector3d z = r.shaft / ns;
  const Eigen::Vector3d x0 = r.azimuth_origin - r.azimuth_origin.dot(z) * z;
  if (!(x0.norm() > 1e-9 * std::max(1.0, r.azimuth_origin.norm())))
    throw InputError("free flight: rotor '" + r.name +
                     "' azimuth_origin = " + vec_text(r.azimuth_origin) +
                     ", expected a direction not parallel to the shaft " + vec_text(r.shaft));
  const Eigen::Vector3d x = x0.normalized();
  Eigen::Matrix3d E;
  E.col(0) = x;
  E.col(1) = static_cast<double>(r.direction) * z.cross(x);
  E.col(2) = z;
  return E;
}

void FlightVehicle::validate() const {
  const RigidBody& b = airframe;
  if (!(b.mass > 0) || !std::isfinite(b.mass))
    throw InputError("free flight: airframe mass = " + format_double(b.mass) +
                     ", expected a positive mass (kg)");
  const Eigen::Matrix3d& I = b.inertia;
  if (!I.allFinite() || (I - I.transpose()).norm() > 1e-12 * I.norm())
    throw InputError("free flight: airframe inertia is not symmetric (I_xy = " +
                     format_double(I(0, 1)) + ", I_yx = " + format_double(I(1, 0)) +
                     "), expected a symmetric positive definite tensor (kg m^2)");
  const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues()(0);
  if (!(lmin > 0))
    throw InputError("free flight: airframe inertia has the principal moment " +
                     format_double(lmin) +
                     " kg m^2, expected a positive definite tensor (all principal moments > 0)");
  if (!(gravity >= 0) || !std::isfinite(gravity))
    throw InputError("free flight: gravity = " + format_double(gravity) + ", expected >= 0");
  if (rotors.empty()) throw InputError("free flight: no rotor, expected at least one");
  for (const FlightRotor& r : rotors) {
    const std::string who = "free flight: rotor '" + r.name + "' ";
    if (r.direction != 1 && r.direction != -1)
      throw InputError(who + "direction = " + std::to_string(r.direction) +
                       ", expected +1 (counter-clockwise about the shaft) or -1 (clockwise)");
    rotor_frame(r);
    const RotorParameters& p = r.rotor;
    if (p.wind_turbine || p.dynamic_inflow || p.hub || p.shaft_tilt || p.rotor_speed_dof ||
        p.drivetrain || p.individual_pitch)
      throw InputError(who +
                       "sets wind_turbine, dynamic inflow, hub, shaft tilt, rotor speed, "
                       "drivetrain or individual pitch; the quasistatic free-flight rotor takes "
                       "none of them (momentum inflow, hub fixed to the airframe)");
    p.validate();
  }
  const Eigen::Index n = 3 * static_cast<Eigen::Index>(rotors.size());
  if (mixing.gains.rows() != n || mixing.gains.cols() != 4)
    throw InputError("free flight: mixing matrix is " + std::to_string(mixing.gains.rows()) +
                     " x " + std::to_string(mixing.gains.cols()) + ", expected " +
                     std::to_string(n) +
                     " x 4 (theta0, theta1c, theta1s of each rotor per collective, "
                     "longitudinal_cyclic, lateral_cyclic, pedal)");
  if (mixing.offsets.size() != 0 && mixing.offsets.size() != n)
    throw InputError("free flight: mixing offsets have " + std::to_string(mixing.offsets.size()) +
                     " entries, expected " + std::to_string(n) + " (3 per rotor)");
  if (!mixing.gains.allFinite() || !mixing.offsets.allFinite())
    throw InputError("free flight: the mixing matrix or offsets hold NaN or Inf");
}

}  // namespace ase
