#pragma once
/// @file
/// Exact kinematics of the rotating blade frame of RotorModel (internal to lib/rotor): the
/// support (pivot) translates in the disk plane (hub_x, hub_y), the shaft pitches and rolls
/// about the pivot at a distance h below the hub, and the rotor azimuth may be a degree of
/// freedom (psi = Omega t + phi). Written on the scalar type so that AutoDiff differentiates it.
///
/// Frames: nominal hub axes I (inertial), body axes B = shaft-fixed, non-rotating,
/// R_B = Rx(roll) Ry(pitch) (B -> I), and the rotating frame of blade b, Rz(psi_b) (rot -> B).
/// Body angular velocity (body components) w_B = roll' g_roll + pitch' g_pitch with the partial
/// angular velocities g_roll = (cos pitch, 0, sin pitch), g_pitch = (0, 1, 0). A point at r
/// (rotating components, from the hub centre) moving with v_rel, a_rel in the rotating frame has
/// the inertial acceleration, in rotating components,
///   a = a_hub + alpha x r + w x (w x r) + 2 w x v_rel + a_rel,
/// with w = Rz^T w_B + psi' e_z and alpha = dw/dt = Rz^T alpha_B - psi' e_z x (Rz^T w_B) + psi''
/// e_z. The hub centre is at X + R_B (0, 0, h) (X the pivot translation).

#include <Eigen/Core>

namespace ase::detail {

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;

/// Motion of the support (non-rotating shaft body).
template <typename T>
struct BodyMotion {
  T r00, r01, r02, r10, r11, r12, r20, r21, r22;  ///< R_B (body -> nominal hub axes), row-major
  Vec3<T> w, alpha;         ///< body angular velocity, acceleration (body comps), rad/s, rad/s^2
  Vec3<T> g_roll, g_pitch;  ///< partial angular velocities of roll' and pitch'
  Vec3<T> v_hub, a_hub;     ///< hub centre velocity, acceleration (body comps)
  Vec3<T> p_hub;            ///< hub centre displacement from its nominal place (hub axes), m

  Vec3<T> to_nominal(const Vec3<T>& v) const {
    return Vec3<T>(r00 * v(0) + r01 * v(1) + r02 * v(2), r10 * v(0) + r11 * v(1) + r12 * v(2),
                   r20 * v(0) + r21 * v(1) + r22 * v(2));
  }
  Vec3<T> to_body(const Vec3<T>& v) const {
    return Vec3<T>(r00 * v(0) + r10 * v(1) + r20 * v(2), r01 * v(0) + r11 * v(1) + r21 * v(2),
                   r02 * v(0) + r12 * v(1) + r22 * v(2));
  }
};

/// Body motion from the roll and pitch angles (rad) and rates, the pivot translation X and its
/// rates (nominal hub axes) and the pivot distance h (m, pivot below the hub). `zero` carries
/// the full AutoDiff gradient size (every constant is built from it).
template <typename T>
BodyMotion<T> body_motion(const T& roll, const T& roll_d, const T& roll_dd, const T& pitch,
                          const T& pitch_d, const T& pitch_dd, const Vec3<T>& X, const Vec3<T>& X_d,
                          const Vec3<T>& X_dd, double h, const T& zero) {
  using std::cos, std::sin;
  const T cr = cos(roll), sr = sin(roll), ct = cos(pitch), st = sin(pitch);
  BodyMotion<T> b;
  // R_B = Rx(roll) Ry(pitch).
  b.r00 = ct, b.r01 = zero, b.r02 = st;
  b.r10 = sr * st, b.r11 = cr, b.r12 = -(sr * ct);
  b.r20 = -(cr * st), b.r21 = sr, b.r22 = cr * ct;
  b.g_roll = Vec3<T>(ct, zero, st);
  b.g_pitch = Vec3<T>(zero, zero + 1.0, zero);
  b.w = Vec3<T>(roll_d * ct, pitch_d, roll_d * st);
  b.alpha =
      Vec3<T>(roll_dd * ct - roll_d * pitch_d * st, pitch_dd, roll_dd * st + roll_d * pitch_d * ct);
  const Vec3<T> hB(zero, zero, zero + h);
  b.v_hub = b.to_body(X_d) + b.w.cross(hB);
  b.a_hub = b.to_body(X_dd) + b.alpha.cross(hB) + b.w.cross(b.w.cross(hB));
  b.p_hub = X + b.to_nominal(hB) - hB;
  return b;
}

/// The rotating frame of one blade at azimuth psi (from the body x axis) turning at psi'.
template <typename T>
struct BladeFrame {
  T cp, sp;                   ///< cos psi, sin psi
  Vec3<T> w, alpha;           ///< angular velocity and acceleration (rotating comps)
  Vec3<T> v_hub, a_hub;       ///< hub centre velocity and acceleration (rotating comps)
  const BodyMotion<T>* body;  ///< the support it turns on

  /// Rotating components -> body (shaft) axes.
  Vec3<T> to_body(const Vec3<T>& v) const {
    return Vec3<T>(v(0) * cp - v(1) * sp, v(0) * sp + v(1) * cp, v(2));
  }
  /// Body axes -> rotating components.
  Vec3<T> from_body(const Vec3<T>& v) const {
    return Vec3<T>(v(0) * cp + v(1) * sp, -(v(0) * sp) + v(1) * cp, v(2));
  }
  Vec3<T> to_nominal(const Vec3<T>& v) const { return body->to_nominal(to_body(v)); }
  Vec3<T> to_rotating(const Vec3<T>& v_nominal) const {
    return from_body(body->to_body(v_nominal));
  }
  /// Transport acceleration alpha x r + w x (w x r) of a point fixed at r in the rotating frame
  /// (without the hub acceleration).
  Vec3<T> transport(const Vec3<T>& r) const { return alpha.cross(r) + w.cross(w.cross(r)); }
};

template <typename T>
BladeFrame<T> blade_frame(const BodyMotion<T>& b, const T& psi, const T& psi_d, const T& psi_dd) {
  using std::cos, std::sin;
  BladeFrame<T> f;
  f.cp = cos(psi);
  f.sp = sin(psi);
  f.body = &b;
  const Vec3<T> wr = f.from_body(b.w);
  f.w = Vec3<T>(wr(0), wr(1), wr(2) + psi_d);
  f.alpha = f.from_body(b.alpha) + Vec3<T>(psi_d * wr(1), -(psi_d * wr(0)), psi_dd);
  f.v_hub = f.from_body(b.v_hub);
  f.a_hub = f.from_body(b.a_hub);
  return f;
}

/// Kane's equations of the support: the inertia terms of the shaft roll, shaft pitch and
/// azimuth equations from the blades' summed inertia-minus-aerodynamic force and moment about the
/// hub centre (body axes), the body's inertia diag(I_roll, I_pitch, 0) about the pivot
/// (I alpha_B + w_B x I w_B) and the rotating hub's H = J_hub (w_Bz + psi') e_z
/// (dH/dt = J_hub (alpha_Bz + psi'') e_z + w_B x H); springs, dampers and torques come on top.
template <typename T>
struct SupportInertia {
  T roll, pitch, azimuth;  ///< N m
};

template <typename T>
SupportInertia<T> support_inertia(const BodyMotion<T>& b, const Vec3<T>& force,
                                  const Vec3<T>& moment, double h, double I_roll, double I_pitch,
                                  double J_hub, const T& psi_d, const T& psi_dd, const T& zero) {
  const Vec3<T> H(zero, zero, J_hub * (b.w(2) + psi_d));
  const Vec3<T> dH = Vec3<T>(zero, zero, J_hub * (b.alpha(2) + psi_dd)) + b.w.cross(H);
  const Vec3<T> Iw(I_roll * b.w(0), I_pitch * b.w(1), zero),
      Ia(I_roll * b.alpha(0), I_pitch * b.alpha(1), zero);
  const Vec3<T> hB(zero, zero, zero + h);
  const Vec3<T> M_pivot = moment + hB.cross(force) + dH + Ia + b.w.cross(Iw);
  return {M_pivot.dot(b.g_roll), M_pivot.dot(b.g_pitch), moment(2) + dH(2)};
}

}  // namespace ase::detail
