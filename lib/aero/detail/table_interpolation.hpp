#pragma once
/// @file
/// Interpolation of a sequence of complex matrices sampled at increasing abscissae (internal to
/// lib/aero: GAF tables in k and in Mach, and the data curves of fit reports).

#include <Eigen/Dense>
#include <vector>

#include "asekit/aero/gaf_table.hpp"

namespace ase::detail {

/// Value at `x` of the interpolant through (xs[i], ys[i]); xs strictly increasing, x inside
/// [xs.front(), xs.back()] (the caller checks). Linear, or natural cubic spline (zero second
/// derivative at both ends); a spline through two points is the straight line.
ComplexMatrix interpolate_matrices(const std::vector<double>& xs,
                                   const std::vector<ComplexMatrix>& ys, double x,
                                   GafInterpolation method);

}  // namespace ase::detail
