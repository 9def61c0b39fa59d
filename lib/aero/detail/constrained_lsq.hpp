#pragma once
/// @file
/// Equality-constrained linear least squares (internal to lib/aero's rational fits).

#include <Eigen/Dense>
#include <optional>

namespace ase::detail {

/// min ||A x - y||_2 subject to C x = d, for every column of Y (with the matching column of
/// Dc). Null-space method: x = x_p + N z with C x_p = d and C N = 0. Returns nothing when the
/// constraints are inconsistent or the reduced problem A N is rank deficient (a singular fit).
std::optional<Eigen::MatrixXd> constrained_least_squares(const Eigen::MatrixXd& A,
                                                         const Eigen::MatrixXd& Y,
                                                         const Eigen::MatrixXd& C,
                                                         const Eigen::MatrixXd& Dc);

}  // namespace ase::detail
