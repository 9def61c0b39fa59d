#include "asekit/flight/rigid_body_motion.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace ase {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0, -a(2), a(1), a(2), 0, -a(0), -a(1), a(0), 0;
  return s;
}

}  // namespace

BodyLoads gravity_loads(const RigidBody& body, double g, double phi, double theta) {
  BodyLoads l = BodyLoads::Zero();
  l.head<3>() = body.mass * g *
                Eigen::Vector3d(-std::sin(theta), std::sin(phi) * std::cos(theta),
                                std::cos(phi) * std::cos(theta));
  return l;
}

FlightState rigid_body_rates(const RigidBody& body, double g, const FlightState& x,
                             const BodyLoads& loads) {
  const Eigen::Vector3d V = x.segment<3>(0), w = x.segment<3>(3);
  const double phi = x(6), th = x(7);
  const BodyLoads all = loads + gravity_loads(body, g, phi, th);
  FlightState d;
  d.segment<3>(0) = all.head<3>() / body.mass - w.cross(V);
  d.segment<3>(3) =
      body.inertia.ldlt().solve(Eigen::Vector3d(all.tail<3>() - w.cross(body.inertia * w)));
  const double sp = std::sin(phi), cp = std::cos(phi), ct = std::cos(th), tt = std::tan(th);
  d(6) = w(0) + (w(1) * sp + w(2) * cp) * tt;
  d(7) = w(1) * cp - w(2) * sp;
  d(8) = (w(1) * sp + w(2) * cp) / ct;
  return d;
}

RigidBodyJacobian rigid_body_jacobian(const RigidBody& body, double g, const FlightState& x) {
  const Eigen::Vector3d V = x.segment<3>(0), w = x.segment<3>(3);
  const double phi = x(6), th = x(7), m = body.mass;
  const double sp = std::sin(phi), cp = std::cos(phi), st = std::sin(th), ct = std::cos(th),
               tt = std::tan(th);
  const Eigen::Matrix3d& I = body.inertia;
  const Eigen::Matrix3d Iinv = I.inverse();
  RigidBodyJacobian J;
  J.A.setZero();
  J.B.setZero();
  // V' = F/m + g_b - w x V
  J.A.block<3, 3>(0, 0) = -skew(w);
  J.A.block<3, 3>(0, 3) = skew(V);
  J.A.block<3, 1>(0, 6) = g * Eigen::Vector3d(0, cp * ct, -sp * ct);
  J.A.block<3, 1>(0, 7) = g * Eigen::Vector3d(-ct, -sp * st, -cp * st);
  J.B.block<3, 3>(0, 0) = Eigen::Matrix3d::Identity() / m;
  // w' = I^-1 (M - w x I w): d(w x I w)/dw = [w x] I - [(I w) x]
  J.A.block<3, 3>(3, 3) = -Iinv * (skew(w) * I - skew(I * w));
  J.B.block<3, 3>(3, 3) = Iinv;
  // Euler-angle kinematics
  const double qs = w(1) * sp + w(2) * cp, qc = w(1) * cp - w(2) * sp;
  J.A(6, 3) = 1;
  J.A(6, 4) = sp * tt;
  J.A(6, 5) = cp * tt;
  J.A(6, 6) = qc * tt;
  J.A(6, 7) = qs / (ct * ct);
  J.A(7, 4) = cp;
  J.A(7, 5) = -sp;
  J.A(7, 6) = -qs;
  J.A(8, 4) = sp / ct;
  J.A(8, 5) = cp / ct;
  J.A(8, 6) = qc / ct;
  J.A(8, 7) = qs * st / (ct * ct);
  return J;
}

}  // namespace ase
