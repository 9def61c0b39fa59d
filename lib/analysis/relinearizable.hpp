#pragma once
/// @file
/// Models that can be re-linearized at another operating point (velocity, density, altitude,
/// Mach, rotor speed, ...), so that sweeps can vary an operating-point parameter, not only a loop
/// gain. Domains that build models from physics (aeroelastic, rotor) implement the interface;
/// kinds/model_kinds.hpp opens a file as the kind it is (open_relinearizable), and a plain
/// state-space file cannot be re-linearized and gets a clear error there.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "asekit/core/state_space.hpp"

namespace ase {

/// A model that yields a state-space model at any value of its operating-point parameters.
/// linearize() may be called concurrently from several threads.
class RelinearizableModel {
 public:
  virtual ~RelinearizableModel() = default;
  /// Names of the parameters that may be swept (OperatingPoint names: "V", "rho", "Mach", ...).
  virtual std::vector<std::string> parameters() const = 0;
  /// The parameter `name` stands for: `name` itself when parameters() lists it, or the
  /// parameter of which it is an alias (an aeroelastic model takes `velocity` for `V`); empty
  /// when the model has no such parameter. The default knows no aliases.
  virtual std::string parameter_name(const std::string& name) const;
  /// The values the model takes when the user gives none: the start of a sweep's fixed point.
  /// A model whose parameters combine (an aeroelastic flight condition: V, or Mach with
  /// altitude, ...) returns only what it can fix independently of the user's choice (nothing,
  /// for the aeroelastic kind: its defaults are applied by linearize()).
  virtual OperatingPoint nominal() const = 0;
  /// State space at `op` (parameters by their canonical names; same states for every op).
  /// @throws InputError for values out of range or combinations the model refuses;
  /// NumericalError when the model cannot be linearized there (its trim does not converge).
  virtual StateSpace linearize(const OperatingPoint& op) const = 0;
};

/// A(p) for sweep_eigenvalues(): the model linearized at its nominal point with `parameter` = p
/// (names may be aliases, parameter_name()). The function rethrows a NumericalError of
/// linearize() (a trim that does not converge) as a NumericalError that names the point
/// ("at rotor_speed = 42: ..."); with SweepOptions::skip_failed_points a sweep records it.
/// @throws InputError when the model does not expose `parameter` (lists the ones it has).
std::function<Matrix(double)> operating_point_state_matrix(
    std::shared_ptr<const RelinearizableModel> model, const std::string& parameter);

/// `base` with `parameter` = value, every name replaced by the model's canonical one
/// (parameter_name()); a value of `parameter` in `base` (its nominal value) is replaced.
/// @throws InputError when the model does not expose `parameter` or a name set in `base`, or
/// when `base` sets one parameter twice (by its name and an alias).
OperatingPoint sweep_point(const RelinearizableModel& model, const std::string& parameter,
                           const OperatingPoint& base, double value);

/// The model's nominal point with the values `given` set (names or aliases, parameter_name()),
/// every name canonical: the operating point of one linearization (`ase-gust MODEL --at ...`).
/// @throws InputError for a name the model does not expose (lists the ones it has) or one
/// parameter given twice (by its name and an alias).
OperatingPoint model_point(const RelinearizableModel& model, const OperatingPoint& given);

/// Same with the values not swept taken from `base` (the nominal point with the user's fixed
/// values, e.g. `ase-rlocus --at V=150 --sweep altitude=0:500:10000`).
/// @throws InputError as sweep_point().
std::function<Matrix(double)> operating_point_state_matrix(
    std::shared_ptr<const RelinearizableModel> model, const std::string& parameter,
    const OperatingPoint& base);

}  // namespace ase
