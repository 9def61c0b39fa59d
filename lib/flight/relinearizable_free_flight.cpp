// The free-flight kind behind analysis/relinearizable.hpp: trim -> derivatives -> 6-DOF model at
// every operating point.
#include "asekit/flight/relinearizable_free_flight.hpp"

#include "asekit/core/error.hpp"
#include "asekit/flight/free_flight_file.hpp"

namespace ase {
namespace {

class FreeFlightRelinearizable final : public RelinearizableModel {
 public:
  explicit FreeFlightRelinearizable(FreeFlightSpec spec)
      : spec_(std::move(spec)), model_(spec_.vehicle) {}

  std::vector<std::string> parameters() const override {
    return {"speed", "flight_path_angle", "sideslip", "turn_rate"};
  }

  OperatingPoint nominal() const override {
    OperatingPoint op;
    op.set("speed", spec_.trim.condition.speed, "m/s");
    op.set("flight_path_angle", spec_.trim.condition.flight_path_angle, "rad");
    op.set("sideslip", spec_.trim.condition.sideslip, "rad");
    op.set("turn_rate", spec_.trim.condition.turn_rate, "rad/s");
    return op;
  }

  StateSpace linearize(const OperatingPoint& point) const override {
    FreeFlightSpec spec = spec_;
    for (const OperatingParameter& p : point.parameters)
      apply_free_flight_override(spec, p.name, p.value);
    const FlightTrim trim = trim_free_flight(model_, spec.trim);
    if (!trim.converged) throw NumericalError(spec_.source.string() + ": " + trim.message);
    StateSpace ss = flight_dynamics_model(model_, trim, stability_derivatives(model_, trim));
    ss.operating_point().set_info("source", spec_.source.string());
    return ss;
  }

 private:
  FreeFlightSpec spec_;
  FreeFlightModel model_;
};

}  // namespace

std::unique_ptr<RelinearizableModel> open_free_flight_relinearizable(
    const std::filesystem::path& path) {
  return std::make_unique<FreeFlightRelinearizable>(read_free_flight_spec(path));
}

}  // namespace ase
