#pragma once
/// @file
/// Exact two-dimensional incompressible unsteady aerodynamics of a thin airfoil with a
/// trailing-edge flap (Theodorsen, NACA Report 496, 1935) and of a sinusoidal gust (Sears 1941).
///
/// Section conventions (docs/aero.md): semichord b, elastic axis at x = a b aft of the midchord,
/// flap hinge at x = c b aft of the midchord (c >= 1: no flap). Motion amplitudes of harmonic
/// motion e^{i omega t}, k = omega b / V: plunge w (m, positive UP), pitch theta (rad, nose up),
/// flap beta (rad, trailing edge down). Forces per unit span: lift L (N/m, up), pitching moment
/// M about the elastic axis (N m/m, nose up), hinge moment H about the hinge (N m/m, trailing
/// edge down). w, theta, beta and L, M, H are work-conjugate pairs, so generalized forces are
/// Phi^T [L M H].

#include <Eigen/Dense>
#include <complex>

namespace ase {

using Complex = std::complex<double>;

/// Theodorsen's function C(k) = H1(k) / (H1(k) + i H0(k)), H_n = J_n - i Y_n (Hankel functions of
/// the second kind), from std::cyl_bessel_j / std::cyl_neumann. C(0) = 1, C(inf) = 1/2.
/// @throws InputError for k < 0 or non-finite k.
Complex theodorsen_function(double k);

/// Sears' function S(k) = (J0(k) - i J1(k)) C(k) + i J1(k): lift 2 pi rho V b w S(k) of a
/// sinusoidal gust w e^{i omega (t - x/V)} whose phase is referenced at the MIDCHORD (x = 0).
Complex sears_function(double k);

/// Theodorsen's flap geometry functions T1..T14 (NACA 496) for hinge c and axis a.
struct FlapFunctions {
  double T1, T2, T3, T4, T5, T7, T8, T9, T10, T11, T12, T13, T14;
};
FlapFunctions theodorsen_flap_functions(double c, double a);

/// Section geometry for Theodorsen's theory.
struct SectionGeometry {
  double semichord = 1.0;  ///< b (m)
  double axis = 0.0;       ///< a: elastic axis aft of the midchord, in semichords
  double hinge = 1.0;      ///< c: flap hinge aft of the midchord, in semichords; >= 1: no flap
};

/// Section forces per unit span divided by the dynamic pressure q = rho V^2 / 2, for unit motion
/// amplitudes, at the section's own reduced frequency k_local = omega b / V:
/// [L; M; H] / q = T(k_local) [w; theta; beta]   (3 x 3; units: L/w 1, L/theta m, ...).
/// Row and column 3 are zero without a flap (hinge >= 1).
Eigen::Matrix3cd theodorsen_section_matrix(double k_local, const SectionGeometry& g);

/// Section forces per unit span divided by q for a unit gust ANGLE w_g / V at the midchord
/// (Sears): L = 4 pi b S(k), M = (1/2 + a) b L (lift at the quarter chord); the hinge moment
/// of the gust is not modelled (0; docs/aero.md).
Eigen::Vector3cd sears_section_vector(double k_local, const SectionGeometry& g);

}  // namespace ase
