#pragma once
/// @file
/// Structured static output-feedback gain u = K y (K: inputs x outputs) with a mask of free
/// entries, fixed values for the others and bounds on the free ones. The optimizer sees only the
/// free entries, packed column-major into a parameter vector p.

#include <Eigen/Dense>
#include <limits>

namespace ase {

struct StructuredGain {
  /// Values of every entry; the fixed entries keep these values (nu x ny).
  Eigen::MatrixXd value;
  /// true = tunable entry (same size as value).
  Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> free;
  /// Bounds of every entry (only those of free entries are used); default +-infinity.
  Eigen::MatrixXd lower, upper;

  /// All entries free, unbounded, starting from K0.
  static StructuredGain full(const Eigen::MatrixXd& K0);

  int parameter_count() const;
  /// Free entries of `value`, column-major.
  Eigen::VectorXd parameters() const;
  /// The gain with the free entries taken from p (fixed ones from `value`).
  /// @throws DimensionError when p.size() != parameter_count().
  Eigen::MatrixXd gain(const Eigen::VectorXd& p) const;
  /// Picks the free entries of a full nu x ny gradient dJ/dK (column-major).
  Eigen::VectorXd pack(const Eigen::MatrixXd& dK) const;
  Eigen::VectorXd lower_bounds() const;
  Eigen::VectorXd upper_bounds() const;
  /// @throws DimensionError when the matrices disagree in size; InputError when lower > upper.
  void check() const;
};

}  // namespace ase
