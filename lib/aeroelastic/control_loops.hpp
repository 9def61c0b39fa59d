#pragma once
/// @file
/// Control loops of an aeroservoelastic plant (ISAC's sensor -> filter -> actuator chain): each
/// loop reads named plant outputs, passes them through a chain of controller elements and adds
/// the result to named plant inputs (docs/aeroelastic.md, "Control loops").
///
/// The elements are asekit's one controller vocabulary, control/controller_element.hpp (kinds
/// gain, lead_lag, washout, first_order, notch, second_order, state_space, with the parameter
/// names and units given there: k, T1 and T2 in s, tau in s, omega in rad/s, zeta_z, zeta_p,
/// zeta), so a controller tuned by ase-tune is pasted into a model file as it is. The model
/// file also takes `tf` (numerator and denominator, highest power first, proper), read as a
/// state_space element in controllable canonical form.
///
/// Sign convention (core/interconnect.hpp): POSITIVE feedback, u = v + K(s) y; a stabilizing
/// negative feedback has a negative gain.

#include <string>
#include <vector>

#include "asekit/control/controller_element.hpp"
#include "asekit/core/state_space.hpp"

namespace ase {

/// A loop from plant outputs to plant inputs through elements in series. Fixed-form elements
/// are SISO; a state_space element may have several inputs and outputs, which makes a MIMO
/// loop (`from` and `to` lists). The first element reads `from.size()` signals, each further
/// element as many as its predecessor gives, and the last gives `to.size()`.
struct ControlLoop {
  std::string name;               ///< the controller output is reported as `<name>` (SISO)
  std::vector<std::string> from;  ///< plant outputs read (e.g. `tip_te_acc`)
  std::vector<std::string> to;    ///< plant inputs driven (e.g. `flap_cmd`)
  std::vector<ControllerElement> elements;  ///< inputs/outputs: 0..m-1, 0..l-1
};

/// A SISO fixed-form element with the given parameters (in the order of
/// element_parameter_names), for chains and tests.
/// @throws InputError naming `where` for a wrong parameter count or a non-positive time
/// constant, frequency or pole damping.
ControllerElement loop_element(ElementKind kind, std::vector<double> theta,
                                        const std::string& where);
/// A state_space element realizing numerator / denominator (coefficients highest power first,
/// degree of the numerator <= that of the denominator) in controllable canonical form.
/// @throws InputError naming `where` for an improper or non-finite transfer function.
ControllerElement transfer_function_element(std::vector<double> numerator,
                                                     std::vector<double> denominator,
                                                     const std::string& where);
/// A state_space element (A n x n, B n x m, C l x n, D l x m).
/// @throws InputError naming `where` for inconsistent sizes or non-finite entries.
ControllerElement state_space_element(const Matrix& A, const Matrix& B, const Matrix& C,
                                               const Matrix& D, const std::string& where);

/// The element as a state-space model with inputs `in1..` (or `in`) and outputs `out1..`.
StateSpace control_element_model(const ControllerElement& e);

/// The loop's series chain with inputs named as `from` and outputs named as `to`.
/// @throws InputError when the widths of consecutive elements do not match.
StateSpace control_loop_model(const ControlLoop& loop);

/// Closes the loops one after the other (core dynamic_feedback): the plant's inputs stay as
/// external inputs (u = v + K y), the controller states (`<loop>_x1`, ...) follow the plant's,
/// and each controller output is appended to the outputs, as `<loop>` for a loop driving one
/// input and `<loop>.<input>` for each input of a MIMO loop (its contribution to that input).
/// @throws SignalError for unknown signal names, NumericalError for algebraic loops.
StateSpace close_control_loops(const StateSpace& plant, const std::vector<ControlLoop>& loops);

}  // namespace ase
