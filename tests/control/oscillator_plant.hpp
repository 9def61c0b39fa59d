#pragma once
// The tuning tests' plant: a 4-state two-mode oscillator (modes near 2 and 3 rad/s, lightly
// damped, coupled), 2 inputs, 3 measurements, 1 disturbance, stable open loop, with a weighted
// performance output z = [x1 + x3; u1; u2]; and a one-mode oscillator of given stiffness.
#include <string>

#include "asekit/control/h2_cost.hpp"

namespace ase::test {

inline H2Plant two_mode_oscillator() {
  H2Plant p;
  p.name = "osc";
  p.A.resize(4, 4);
  p.A << 0, 1, 0, 0, -4, -0.1, 1, 0, 0, 0, 0, 1, 0.5, 0, -9, -0.2;
  p.B.resize(4, 2);
  p.B << 0, 0, 1, 0.2, 0, 0, -0.3, 1;
  p.C.resize(3, 4);
  p.C << 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1;
  p.G.resize(4, 1);
  p.G << 0, 1, 0, 0.5;
  p.W = Eigen::MatrixXd::Constant(1, 1, 2.0);
  p.Cz.resize(3, 4);
  p.Cz << 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0;
  p.Dz.resize(3, 2);
  p.Dz << 0, 0, 1, 0, 0, 1;
  p.Wz = Eigen::Vector3d(1.0, 0.1, 0.2).asDiagonal();
  return p;
}

/// x'' + 0.05 x' + stiffness x = u + w, measured x and x', z = [x; u] weighted [1, 0.3].
inline H2Plant one_mode_oscillator(double stiffness, const std::string& name) {
  H2Plant p;
  p.name = name;
  p.A.resize(2, 2);
  p.A << 0, 1, -stiffness, -0.05;
  p.B = Eigen::Vector2d(0, 1);
  p.C = Eigen::Matrix2d::Identity();
  p.G = Eigen::Vector2d(0, 1);
  p.W = Eigen::MatrixXd::Identity(1, 1);
  p.Cz.resize(2, 2);
  p.Cz << 1, 0, 0, 0;
  p.Dz = Eigen::Vector2d(0, 1);
  p.Wz = Eigen::Vector2d(1, 0.3).asDiagonal();
  return p;
}

}  // namespace ase::test
