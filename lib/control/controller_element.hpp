#pragma once
/// @file
/// Fixed-structure dynamic controller elements with tunable parameters (ISAC's sensor -> filter
/// -> actuator chains) and the augmented-plant form that turns a dynamic controller into a
/// static gain, so the H2 cost, its adjoint gradient and the damping constraints of a static
/// loop apply unchanged.
///
/// Element e (state x_e, n_e states) from measured outputs y_in to inputs u_out:
///   x_e' = A_e(theta) x_e + B_e(theta) y_in,   u_out += C_e(theta) x_e + D_e(theta) y_in.
/// This is asekit's one controller vocabulary: the control loops of an aeroelastic model file
/// (aeroelastic/control_loops.hpp) take the same kinds and parameter names, so a controller
/// written by ase-tune can be pasted into a model file (docs/control.md, "Controller elements").
/// Transfer functions (s in rad/s, times in s, frequencies in rad/s):
///   gain          theta = [k]                 k
///   lead_lag      theta = [k, T1, T2]         k (T1 s + 1) / (T2 s + 1)
///   washout       theta = [k, tau]            k tau s / (tau s + 1)
///   first_order   theta = [k, tau]            k / (tau s + 1)       (first-order lag)
///   notch         theta = [omega, zeta_z, zeta_p]
///                                             (s^2 + 2 zeta_z omega s + omega^2) /
///                                             (s^2 + 2 zeta_p omega s + omega^2)
///   second_order  theta = [k, omega, zeta]    k omega^2 / (s^2 + 2 zeta omega s + omega^2)
///   state_space   theta = [vec A, vec B, vec C, vec D] (column-major), any sizes
/// Second-order elements use the controllable canonical form A = [0 1; -omega^2 -2 zeta omega],
/// B = [0; 1].
///
/// Augmented plant (controller states x_c stacked after the plant states):
///   A_a = [A 0; 0 0], B_a = [B 0; 0 I], C_a = [C 0; 0 I], G_a = [G; 0], Cz_a = [Cz 0],
///   Dz_a = [Dz 0], and K_a = [D_c C_c; B_c A_c]
/// give A_a + B_a K_a C_a = [A + B D_c C, B C_c; B_c C, A_c], the closed loop of the plant with
/// the controller u = K y + sum_e (C_e x_e + D_e y_in). dJ/dtheta = <dJ/dK_a, dK_a/dtheta>.

#include "asekit/control/h2_cost.hpp"
#include "asekit/core/state_space.hpp"

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace ase {

enum class ElementKind { gain, lead_lag, washout, first_order, notch, second_order, state_space };

/// "gain", "lead_lag", "washout", "first_order", "notch", "second_order", "state_space";
/// InputError otherwise.
ElementKind element_kind_from_string(const std::string& text);
const char* to_string(ElementKind k);
/// Names of theta for the fixed-form kinds (empty for state_space).
std::vector<std::string> element_parameter_names(ElementKind k);

/// One realization (A_e, B_e, C_e, D_e) or its derivative with respect to one parameter.
struct Realization {
  Eigen::MatrixXd A, B, C, D;
};

struct ControllerElement {
  std::string name;
  ElementKind kind = ElementKind::gain;
  std::vector<int> inputs;   ///< indices into the measured outputs y
  std::vector<int> outputs;  ///< indices into the tuned inputs u
  int states = 0;            ///< n_e (state_space: given; others fixed by the kind)
  Eigen::VectorXd theta;     ///< all parameters (fixed ones keep these values)
  std::vector<bool> free;    ///< tunable entries of theta
  Eigen::VectorXd lower, upper;

  /// A fixed-form SISO element from y[input] to u[output], all parameters free and unbounded
  /// except the time constants and frequencies (lower bound 0).
  static ControllerElement siso(const std::string& name, ElementKind kind, int input, int output,
                                const Eigen::VectorXd& theta);
  /// A state-space element with every entry of (A, B, C, D) free.
  static ControllerElement state_space(const std::string& name, const std::vector<int>& inputs,
                                       const std::vector<int>& outputs, const Eigen::MatrixXd& A,
                                       const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                                       const Eigen::MatrixXd& D);

  Realization realize(const Eigen::VectorXd& th) const;
  /// d realization / d theta_j for every j (exact, analytic).
  std::vector<Realization> derivatives(const Eigen::VectorXd& th) const;
  /// @throws InputError naming the element for wrong parameter counts, indices or bounds.
  void check(int ny, int nu) const;
};

/// The whole tunable controller: a structured static gain plus dynamic elements. The parameter
/// vector p is [free entries of the static gain (column-major); free theta of each element].
struct ControllerStructure {
  StructuredGain gain;  ///< nu x ny
  std::vector<ControllerElement> elements;

  int controller_states() const;
  int parameter_count() const;
  Eigen::VectorXd parameters() const;
  Eigen::VectorXd lower_bounds() const;
  Eigen::VectorXd upper_bounds() const;
  /// K_a (nu + nc) x (ny + nc) at p.
  Eigen::MatrixXd augmented_gain(const Eigen::VectorXd& p) const;
  /// Chain rule: dJ/dp from dJ/dK_a.
  Eigen::VectorXd chain(const Eigen::VectorXd& p, const Eigen::MatrixXd& dJ_dKa) const;
  /// Writes p back into gain.value and every element's theta (the new start point).
  void assign(const Eigen::VectorXd& p);
  /// The plant augmented with nc integrator states (see file comment).
  H2Plant augment(const H2Plant& plant) const;
  void check(int ny, int nu) const;
};

/// The controller K_a as a named StateSpace for core/interconnect.hpp dynamic_feedback: inputs
/// named as the measured outputs, outputs named as the tuned plant inputs, states
/// "ELEMENT.x1", ...; x_c' = A_c x_c + B_c y, u = C_c x_c + D_c y.
/// @throws DimensionError when the name counts differ from the sizes of K_a.
StateSpace controller_state_space(const ControllerStructure& structure, const Eigen::VectorXd& p,
                                  const std::vector<std::string>& measured,
                                  const std::vector<std::string>& inputs);

}  // namespace ase
