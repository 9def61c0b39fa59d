#include "asekit/flight/free_flight_model.hpp"

namespace ase {

TrimOptions FreeFlightModel::default_rotor_trim() {
  TrimOptions o;
  o.steps_per_rev = 72;
  o.azimuth_stations = 36;
  o.tolerance = 1e-10;
  return o;
}

FreeFlightModel::FreeFlightModel(FlightVehicle v, TrimOptions rotor_trim)
    : v_(std::move(v)), rotor_trim_(std::move(rotor_trim)) {
  v_.validate();
  if (v_.mixing.offsets.size() == 0) v_.mixing.offsets = Vector::Zero(v_.mixing.gains.rows());
}

Vector FreeFlightModel::rotor_controls(const PilotControls& pilot) const {
  return v_.mixing.offsets + v_.mixing.gains * pilot;
}

FlightLoads FreeFlightModel::loads(const FlightState& x, const PilotControls& pilot,
                                   const FlightLoads* start) const {
  const Eigen::Vector3d V = x.segment<3>(0), w = x.segment<3>(3);
  const Vector rc = rotor_controls(pilot);
  FlightLoads out;
  out.converged = true;
  for (size_t i = 0; i < v_.rotors.size(); ++i) {
    const FlightRotor& r = v_.rotors[i];
    const Eigen::Vector3d arm = r.hub - v_.airframe.cg;
    // Still air: the air moves at -(V + w x arm) relative to the hub.
    const Eigen::Vector3d air = -(V + w.cross(arm));
    const FlightRotorLoads* s =
        start && start->rotors.size() == v_.rotors.size() ? &start->rotors[i] : nullptr;
    FlightRotorLoads l = flight_rotor_loads(
        r, air, w, rc.segment<3>(3 * static_cast<Eigen::Index>(i)), s, rotor_trim_);
    BodyLoads b;
    b.head<3>() = l.force;
    b.tail<3>() = l.moment + arm.cross(l.force);
    if (!l.converged && out.converged) {
      out.converged = false;
      out.message = l.message;
    }
    out.total += b;
    out.per_rotor.push_back(b);
    out.rotors.push_back(std::move(l));
  }
  return out;
}

FlightState FreeFlightModel::rates(const FlightState& x, const FlightLoads& l) const {
  return rigid_body_rates(v_.airframe, v_.gravity, x, l.total);
}

}  // namespace ase
