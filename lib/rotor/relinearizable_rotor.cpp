// The rotor model kind behind analysis/relinearizable.hpp (operating-point sweeps of ase-rlocus):
// trim -> periodic linearization -> MBC -> average at every operating point.
#include "rotor/relinearizable_rotor.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "periodic/fourier.hpp"
#include "periodic/mbc.hpp"
#include "rotor/rotor_file.hpp"
#include "rotor/rotor_linearization.hpp"

namespace ase {
namespace {

class RotorRelinearizable final : public RelinearizableModel {
 public:
  explicit RotorRelinearizable(RotorSpec spec) : spec_(std::move(spec)) {}

  std::vector<std::string> parameters() const override {
    std::vector<std::string> names = {
        std::string(op::rotor_speed), "advance_ratio", "inflow_ratio", "shaft_angle",
        std::string(op::density),     "theta0",        "theta1c",      "theta1s"};
    if (spec_.rotor.wind_turbine)
      for (const char* n : {"wind_speed", "wind_shear", "yaw", "axial_induction"})
        names.emplace_back(n);
    if (spec_.rotor.rotor_speed_dof) names.emplace_back(spec_.rotor.torque_input_name());
    return names;
  }

  OperatingPoint nominal() const override {
    const RotorParameters& p = spec_.rotor;
    OperatingPoint op;
    op.set(op::rotor_speed, p.rotor_speed, "rad/s");
    op.set("advance_ratio", p.advance_ratio, "");
    op.set("inflow_ratio", p.inflow_ratio, "");
    op.set("shaft_angle", p.shaft_angle, "rad");
    op.set(op::density, p.air_density, "kg/m^3");
    op.set("theta0", spec_.controls(0), "rad");
    op.set("theta1c", spec_.controls(1), "rad");
    op.set("theta1s", spec_.controls(2), "rad");
    if (p.rotor_speed_dof) op.set(p.torque_input_name(), spec_.controls(3), "N*m");
    if (p.wind_turbine) {
      op.set(op::wind_speed, p.wind_speed, "m/s");
      op.set("wind_shear", p.wind_shear, "");
      op.set("yaw", p.yaw, "rad");
      op.set("axial_induction", p.axial_induction, "");
    }
    return op;
  }

  StateSpace linearize(const OperatingPoint& point) const override {
    RotorSpec spec = spec_;
    for (const OperatingParameter& p : point.parameters) {
      if (p.name == "azimuths")
        throw InputError(where() + ": azimuths is not an operating-point parameter");
      apply_override(spec, p.name, p.value);
    }
    sample_trim_at_linearization_azimuths(spec);  // as ase-linearize does
    const RotorTrim rt = trim_rotor(spec);
    if (!rt.trim.converged) throw NumericalError(where() + ": " + rt.trim.message);
    const PeriodicStateSpace periodic = linearize_trimmed_rotor(spec, rt);
    const PeriodicStateSpace transformed = mbc(periodic);
    StateSpace averaged = average(transformed);
    // Exact when the MBC model is time invariant (an isotropic rotor of N >= 3 blades in axial
    // flow): every sample's A equals the average to round-off.
    const Matrix& A = averaged.A();
    bool invariant = true;
    for (int k = 0; k < transformed.num_samples() && invariant; ++k)
      invariant = (transformed.sample(k).A() - A).norm() <= 1e-9 * std::max(1.0, A.norm());
    averaged.operating_point().set_info(
        "analysis",
        invariant ? "MBC model, time invariant: exact (its eigenvalues are the Floquet exponents)"
                  : "constant-coefficient approximation (azimuth average of a periodic MBC model)");
    return averaged;
  }

 private:
  std::string where() const { return spec_.source.string(); }
  RotorSpec spec_;
};

}  // namespace

std::unique_ptr<RelinearizableModel> open_rotor_relinearizable(const std::filesystem::path& path) {
  return std::make_unique<RotorRelinearizable>(read_rotor_spec(path));
}

void register_rotor_relinearizer() {
  register_relinearizer({"rotor",
                         "rotor model file (kind: rotor): rotor_speed, advance_ratio, theta0, ... "
                         "(trimmed, MBC, azimuth-averaged)",
                         [](const std::filesystem::path& p) { return is_rotor_file(p); },
                         open_rotor_relinearizable});
}

}  // namespace ase
