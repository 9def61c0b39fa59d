#pragma once
/// @file
/// Generalized aerodynamic force (GAF) tables Q(ik) at one Mach number, and sets of them over
/// Mach, with interpolation in reduced frequency and Mach (docs/aero.md).
///
/// Convention (Nastran QHH, so Nastran data need no conversion): for harmonic motion
/// xi(t) = xi_bar e^{i omega t}, control deflection delta_bar e^{i omega t} and gust velocity
/// w_g(x, t) = w_bar e^{i omega (t - (x - x0)/V)} (x aft, x0 = gust reference station), the
/// generalized aerodynamic force on the modes is
/// @f[ f_h = q_\infty \left[ Q_{hh}(ik)\,\bar\xi + Q_{hc}(ik)\,\bar\delta
///        + Q_{hg}(ik)\,\bar w / V \right], \qquad q_\infty = \tfrac12 \rho V^2 @f]
/// on the right-hand side of M xi'' + C xi' + K xi = f_h (Nastran's flutter equation
/// [M p^2 + B p + K - q Q] u = 0). Q is dimensional: units of generalized force per unit
/// dynamic pressure per unit generalized coordinate (m^2 for mass-normalized modes in SI).
/// The reduced frequency is k = omega b / V with b the reference SEMICHORD (Nastran: REFC/2;
/// ISAC: REFCHD/2); the table keeps the length it was defined with and says which one it is.

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

namespace ase {

using ComplexMatrix = Eigen::MatrixXcd;

/// How Q(ik) is interpolated between tabulated reduced frequencies (and Mach numbers).
enum class GafInterpolation {
  linear,  ///< piecewise linear in real and imaginary parts
  spline,  ///< natural cubic spline in real and imaginary parts (C2, exact at the table points)
};
GafInterpolation gaf_interpolation_from_string(const std::string& s);  ///< throws InputError
std::string to_string(GafInterpolation m);

/// Which length the reduced frequency is based on.
enum class ReferenceLength {
  semichord,  ///< k = omega * length / V (length is b)
  chord,      ///< k = omega * length / (2 V) (length is c = 2b; Nastran REFC)
};

/// GAF table at one Mach number. Rows are the structural modes; columns are modes, then control
/// surfaces, then gusts.
struct GafTable {
  double mach = 0.0;
  /// Reference length as given by the source, and whether it is a semichord or a chord.
  double reference_length = 1.0;
  ReferenceLength reference_kind = ReferenceLength::semichord;
  /// Gust reference station x0 (m, streamwise, x aft) of the gust columns.
  double gust_reference_x = 0.0;
  /// Strictly increasing reduced frequencies k = omega b / V (>= 0).
  std::vector<double> k;
  std::vector<ComplexMatrix> qhh;  ///< per k: modes x modes
  std::vector<ComplexMatrix> qhc;  ///< per k: modes x controls (may have 0 columns)
  std::vector<ComplexMatrix> qhg;  ///< per k: modes x gusts (may have 0 columns)
  std::vector<std::string> mode_names;
  std::vector<std::string> control_names;
  std::vector<std::string> gust_names;
  std::string source;  ///< free text: where the data came from

  /// Semichord b (m) on which k is based.
  double semichord() const {
    return reference_kind == ReferenceLength::semichord ? reference_length : 0.5 * reference_length;
  }
  int num_modes() const { return static_cast<int>(mode_names.size()); }
  int num_controls() const { return static_cast<int>(control_names.size()); }
  int num_gusts() const { return static_cast<int>(gust_names.size()); }
  int num_columns() const { return num_modes() + num_controls() + num_gusts(); }
  int num_k() const { return static_cast<int>(k.size()); }

  /// [Q_hh Q_hc Q_hg] at table point i (modes x num_columns()).
  ComplexMatrix all_columns(int i) const;

  /// Checks sizes, names (filled with defaults "mode1", "control1", "gust1" when empty),
  /// k strictly increasing and >= 0, finite entries. Throws InputError naming `where`.
  void validate(const std::string& where = "GAF table");

  /// [Q_hh Q_hc Q_hg] at any k in [k.front(), k.back()] (throws InputError outside: no
  /// extrapolation).
  ComplexMatrix interpolate(double kk, GafInterpolation method) const;
};

/// GAF tables at several Mach numbers with the same modes, columns and k list.
struct GafSet {
  std::vector<GafTable> tables;  ///< sorted by increasing Mach

  /// Sorts by Mach, validates each table and checks that they agree (names, k list, b).
  void validate(const std::string& where = "GAF set");
  double min_mach() const { return tables.front().mach; }
  double max_mach() const { return tables.back().mach; }

  /// The table at `mach`: the stored one if it matches to 1e-12, otherwise interpolated
  /// point by point in Mach (linear between neighbours, or a natural spline over all Mach
  /// numbers when `method` is spline and there are at least three).
  /// @throws InputError when mach is outside [min_mach(), max_mach()].
  GafTable at_mach(double mach, GafInterpolation method = GafInterpolation::linear) const;
};

}  // namespace ase
