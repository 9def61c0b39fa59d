#pragma once
/// @file
/// Elastic rotor blades: each blade's flap (out-of-plane) and lag (in-plane) deflection is a sum
/// of rotating-beam modes of a lib/structure beam model computed at the rotor speed
/// (docs/rotor.md, "Elastic blades").
///
/// Frames and signs. The beam frame (beam_model.hpp) is the rotor's rotating frame: beam x along
/// e_r (radial), beam y along e_t (the direction of rotation, toward the leading edge), beam z
/// up along the shaft. The beam root sits at the rotor's hinge offset e. A point at s (m from the
/// root) moves to
///   pos(s) = (e + s) e_r + d(s),   d(s) = sum_i q_i phi_i(s),   phi_i = (u_i, v_i, w_i),
/// q_i the modal coordinate (m: each shape has its largest nodal translation of magnitude 1).
/// Flap modes keep the structure's sign (tip up positive); lag modes are scaled by -1 so that a
/// positive lag coordinate moves the tip backward, against the rotation, like the rigid lag
/// angle zeta.
///
/// Equations of blade b (per mode i), rotating frame:
///   M_r q'' + C_r q' + K_r(Omega) q + S^T a_h + Q_cor(q, q') = Q_aero,
/// M_r = Phi^T M Phi, K_r = Phi^T K Phi, with M, K (and G) lib/structure's linearization about
/// the blade's steady equilibrium at the rotor's Omega (BeamMatrices::steady: elastic,
/// centrifugal stiffening, spin softening, offset couplings), C_r = diag(2 zeta_i w_i m_i) +
/// Phi^T G Phi (modal damping of the beam file, linear Coriolis), S_i = int m phi_i ds,
/// a_h the hub acceleration, and the Coriolis forces of the axial foreshortening
/// u_f(s) = -1/2 int_0^s (v'^2 + w'^2), which couple flap and lag at second order as the rigid
/// blade's 2 Omega beta beta' terms do:
///   Q_cor,i = 2 Omega sum_jk (C_kij - C_ijk) q_j q_k',  C_ijk = int m v_i(s) A_jk(s) ds,
///   A_jk(s) = int_0^s (v_j' v_k' + w_j' w_k') dx.
/// The centrifugal effect of the foreshortening is K's tension stiffness and is not repeated.

#include <memory>
#include <string>
#include <vector>

#include "asekit/core/state_space.hpp"
#include "asekit/structure/beam_model.hpp"

namespace ase {

/// Elastic-blade option of RotorParameters: the beam and how many modes of each kind.
struct ElasticBladeSpec {
  std::shared_ptr<const BeamModel> beam;  ///< root at the hinge offset, length R - e
  int flap_modes = 1;                                ///< lowest modes of type "flap" (>= 0)
  int lag_modes = 0;   ///< lowest modes of type "lag" (>= 0); at least one mode in all
  std::string source;  ///< beam file (for messages)
};

/// Modal data of one blade at one rotor speed, with the shapes at the aerodynamic stations and
/// the mass integrals the hub loads need. All integrals are over the flexible length 0..L.
struct ElasticBlade {
  int num_flap = 0, num_lag = 0;
  std::vector<std::string> names;  ///< "flap1", ..., "lag1", ...
  Vector frequencies;              ///< rotating modal frequencies (rad/s) at rotor_speed
  double rotor_speed = 0;
  double length = 0;  ///< L, m
  Matrix M, C, K;     ///< modal mass, damping (incl. Coriolis), stiffness
  /// Mode shapes at each aerodynamic station (rows u, v, w, phi, w', v'; 6 x n), lag columns
  /// already scaled by -1.
  std::vector<Matrix> station_shapes;
  double mass = 0, first_moment = 0;  ///< int m ds (kg), int m s ds (kg m)
  Matrix S, T;                        ///< 3 x n: int m phi_i ds, int m s phi_i ds
  /// 3-vectors X^A_ij = int m phi_i x (A phi_j) ds for A = I, diag(1, 1, 0), [z]x; index i n + j.
  std::vector<Eigen::Vector3d> cross_I, cross_P, cross_Z;
  std::vector<double> coriolis;  ///< C_ijk, index (i n + j) n + k

  int num_modes() const { return num_flap + num_lag; }
};

/// Builds the blade's modal data at rotor speed omega for a root at hinge_offset and the
/// aerodynamic stations `stations` (m from the root). The beam's rotation block is replaced by
/// {omega, hinge_offset, precone 0}.
/// @throws InputError (naming the beam file) when the beam length differs from span_length,
/// the root is free, the beam has point masses, c.g. offsets or precone, fewer modes of a kind
/// exist than asked for, or no mode is asked for.
std::shared_ptr<const ElasticBlade> build_elastic_blade(const ElasticBladeSpec& spec, double omega,
                                                        double hinge_offset, double span_length,
                                                        const std::vector<double>& stations);

}  // namespace ase
