#pragma once
/// @file
/// Multi-blade coordinate (MBC, Coleman) transformation for a rotor of any number of blades N.
///
/// Conventions (docs/periodic.md):
/// - Blade b = 1..N sits at azimuth psi_b = psi + 2 pi (b - 1) / N, psi the rotor azimuth
///   (blade 1), psi = Omega t with Omega constant.
/// - A set of N rotating signals q_1..q_N (one per blade, same DOF) is written as
///     q_b = q_0 + sum_{k=1}^{K} (q_kc cos k psi_b + q_ks sin k psi_b) [+ q_d (-1)^b]
///   with K = (N - 1) / 2 for odd N and K = (N - 2) / 2 for even N; the differential
///   (reactionless) coordinate q_d exists for even N only. In matrix form q_rot = T(psi) q_mbc,
///   and T^-1 = diag(1/N, 2/N, ..., 2/N, [1/N]) T^T:
///     q_0 = (1/N) sum q_b,  q_kc = (2/N) sum q_b cos k psi_b,  q_ks = (2/N) sum q_b sin k psi_b,
///     q_d = (1/N) sum q_b (-1)^b.
/// - MBC signals take the positions of the blade signals they replace, in the order
///   collective, cyclic cos 1, cyclic sin 1, ..., cyclic cos K, cyclic sin K, differential;
///   fixed-frame signals are untouched. Names: "<base>.collective", "<base>.cos1",
///   "<base>.sin1" (harmonic 1), "<base>.cos2", ..., "<base>.diff", where <base> is the
///   blade-1 name with the blade-specific characters (and the separator before them) removed:
///   "flap_moment_1" -> "flap_moment.cos1". No ',' or '*', so select() addresses each one.
/// - States: a rotating state of derivative order 1 transforms with T. For a second-order DOF
///   (derivative order 2) the displacement q transforms with T and the rate with
///     q_rot' = T q_mbc' + Omega dT/dpsi q_mbc,
///   so x_rot = T1(psi) x_mbc and  A_mbc = T1^-1 (A T1 - Omega dT1/dpsi),  B_mbc = T1^-1 B Tu,
///   C_mbc = Ty^-1 C T1,  D_mbc = Ty^-1 D Tu  (likewise G, H with Tw).
///   Displacement and rate states are paired by order: the j-th rotating displacement group
///   with the j-th rotating rate group. Order-2 states without a kind tag follow OpenFAST: the
///   first half of the order-2 states are displacements, the second half their rates.
/// - Blade sets: for every category (states of each kind, inputs, disturbances, outputs) the
///   j-th rotating signal of blade 1, of blade 2, ... form set j; every blade must have the
///   same number of rotating signals in a category.

#include <optional>
#include <string>
#include <vector>

#include "asekit/core/periodic_state_space.hpp"
#include "asekit/core/state_space.hpp"

namespace ase {

/// Coordinate kinds of the MBC, in their order within a set.
enum class MbcCoordinate { collective, cyclic_cos, cyclic_sin, differential };

/// One set of N blade signals and the MBC signals that replace them (same positions).
struct MbcSet {
  std::string base_name;
  std::vector<int> blade_indices;  ///< positions of the blade signals, blade 1..N order
  std::vector<int> indices;        ///< the same positions sorted: where the MBC signals go,
                                   ///< in MBC order (collective first)
  int rate_of = -1;          ///< for a rate set of a second-order DOF: index of its
                             ///< displacement set in MbcLayout::state_sets, otherwise -1
};

/// Which signals of a model form blade sets, for one number of blades.
struct MbcLayout {
  int num_blades = 0;
  std::vector<MbcSet> state_sets, input_sets, disturbance_sets, output_sets;
};

/// Number of blades implied by the rotating signals of a model (largest blade index), checked
/// for consistency between states, inputs, disturbances and outputs. 0 when nothing rotates.
/// Throws InputError for a rotating signal without a blade index (naming it) or when
/// categories imply different N (naming a signal of each).
int blade_count(const StateSpace& model);

/// Finds the blade sets of a model. num_blades = 0 takes blade_count(). Throws InputError for
/// rotating signals without a blade index, blade indices above N, blades with different
/// numbers of rotating signals in one category, or rate states without matching displacements.
MbcLayout mbc_layout(const StateSpace& model, int num_blades = 0);

/// Coordinate of row/column i (0-based) of an N-blade set, and its harmonic (0 for
/// collective, k for cyclic, N/2 for differential).
MbcCoordinate mbc_coordinate(int num_blades, int i, int* harmonic = nullptr);
/// Suffix of MBC signal i of an N-blade set: ".collective", ".cos1", ".sin1", ".cos2", ...,
/// ".diff" (the differential coordinate of an even N). An MBC signal is named
/// base + suffix, the base being the blade-1 name without its blade number ("flap_moment_1"
/// -> "flap_moment.cos1"), so one coordinate can be selected by name or glob pattern
/// ("flap_moment.cos1", "flap_moment.*", "*.collective"); see docs/periodic.md.
std::string mbc_suffix(int num_blades, int i);

/// The N x N matrix T(psi) of one set (q_rot = T q_mbc), and its first and second azimuth
/// derivatives.
Matrix mbc_matrix(int num_blades, double psi, int derivative = 0);

/// The transformation of a whole model at one azimuth.
class MbcTransform {
 public:
  MbcTransform(const StateSpace& rotating_model, int num_blades = 0);
  const MbcLayout& layout() const { return layout_; }
  int num_blades() const { return layout_.num_blades; }

  /// x_rot = T1(psi) x_mbc; derivative = 1 gives dT1/dpsi. Omega (rad/s) enters the rate rows.
  Matrix state_matrix(double psi, double omega, int derivative = 0) const;
  Matrix input_matrix(double psi) const;        ///< u_rot = Tu u_mbc
  Matrix disturbance_matrix(double psi) const;  ///< w_rot = Tw w_mbc
  /// y_rot = Ty(psi) y_mbc: the inverse transformation of outputs, blade values from MBC ones.
  Matrix output_matrix(double psi) const;

  /// Transforms a rotating-frame model valid at azimuth psi with rotor speed omega.
  StateSpace apply(const StateSpace& rotating, double psi, double omega) const;

  /// Signal lists of the MBC model (names, frame fixed, blade 0; orders and kinds kept).
  SignalList states() const { return states_; }
  SignalList inputs() const { return inputs_; }
  SignalList disturbances() const { return disturbances_; }
  SignalList outputs() const { return outputs_; }

 private:
  MbcLayout layout_;
  int nx_, nu_, nw_, ny_;
  SignalList states_, inputs_, disturbances_, outputs_;
};

/// MBC of every sample of a periodic model (each at its own azimuth). For N >= 3 and an
/// isotropic rotor the result is time invariant; for N = 2 it stays periodic. Throws as
/// mbc_layout; a model without rotating signals is returned unchanged.
PeriodicStateSpace mbc(const PeriodicStateSpace& model, int num_blades = 0);

/// MBC of a time-invariant rotating-frame model (e.g. independent blades) at azimuth psi.
StateSpace mbc(const StateSpace& model, double psi, double omega, int num_blades = 0);

/// Blade outputs from MBC outputs: y_rot(psi) = Ty(psi) y_mbc for each column of y_mbc,
/// taken at azimuth psi[k] (rad). Used to turn MBC responses back into blade responses.
Matrix mbc_inverse_outputs(const MbcTransform& transform, const std::vector<double>& psi,
                           const Matrix& y_mbc);

}  // namespace ase
