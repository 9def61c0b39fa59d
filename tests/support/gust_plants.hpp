#pragma once
/// @file
/// A small plant with the gust's rate and acceleration columns, shared by the gust-plant tests
/// (analysis) and the turbulence-shaping tests (control).

#include <string>

#include "asekit/core/state_space.hpp"

namespace ase::test {

/// A damped mode q'' = -9 q - 0.6 q' + 2 w + 0.7 w' + 0.05 w'' with the gust velocity and its
/// rate and acceleration as disturbances `<gust>`, `<gust>_rate`, `<gust>_accel` (the columns of
/// an aeroelastic plant); one output, q (`q_out`) or q' (`qdot_out`); operating point V = 60 m/s.
inline StateSpace mode_with_gust_derivatives(bool velocity_output, const std::string& gust = "wg") {
  Matrix A(2, 2), B = Matrix::Zero(2, 0), G(2, 3), C(1, 2), D = Matrix::Zero(1, 0),
                  H = Matrix::Zero(1, 3);
  A << 0, 1, -9.0, -0.6;
  G << 0, 0, 0, 2.0, 0.7, 0.05;
  C << (velocity_output ? 0 : 1), (velocity_output ? 1 : 0);
  SignalList x(2), w(3), y(1);
  x[0].name = "q";
  x[1].name = "qdot";
  w[0].name = gust;
  w[1].name = gust + "_rate";
  w[2].name = gust + "_accel";
  y[0].name = velocity_output ? "qdot_out" : "q_out";
  OperatingPoint op;
  op.set("V", 60.0, "m/s");
  return StateSpace(A, B, G, C, D, H, x, {}, w, y, op);
}

}  // namespace ase::test
