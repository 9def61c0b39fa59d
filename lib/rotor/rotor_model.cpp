#include "asekit/rotor/rotor_model.hpp"

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <type_traits>

#include "asekit/core/error.hpp"
#include "asekit/rotor/blade_section_aero.hpp"
#include "asekit/rotor/elastic_blade_loads.hpp"
#include "asekit/rotor/detail/hub_kinematics.hpp"
#include "asekit/linalg/gauss_legendre.hpp"

namespace ase {

namespace {

constexpr double pi = std::numbers::pi;

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;

// Solves M x = b by Gaussian elimination with partial pivoting, written with binary operators
// only so that it is valid for AutoDiff scalars (Eigen's LU uses compound assignments, which
// AutoDiffScalar does not make coherent when some entries are constants).
template <typename T>
VectorT<T> solve_small(Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> M, VectorT<T> b) {
  using std::abs;
  const Eigen::Index n = b.size();
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::Index piv = k;
    for (Eigen::Index i = k + 1; i < n; ++i)
      if (abs(M(i, k)) > abs(M(piv, k))) piv = i;
    if (piv != k) {
      M.row(k).swap(M.row(piv));
      std::swap(b(k), b(piv));
    }
    if (abs(M(k, k)) == T(0.0)) throw NumericalError("rotor: the mass matrix is singular");
    for (Eigen::Index i = k + 1; i < n; ++i) {
      const T f = M(i, k) / M(k, k);
      for (Eigen::Index j = k; j < n; ++j) M(i, j) = M(i, j) - f * M(k, j);
      b(i) = b(i) - f * b(k);
    }
  }
  VectorT<T> x(n);
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    T acc = b(i);
    for (Eigen::Index j = i + 1; j < n; ++j) acc = acc - M(i, j) * x(j);
    x(i) = acc / M(i, i);
  }
  return x;
}

Signal make_signal(std::string name, std::string unit, std::string description,
                   Frame frame = Frame::fixed, int blade = 0) {
  Signal s;
  s.name = std::move(name);
  s.unit = std::move(unit);
  s.description = std::move(description);
  s.frame = frame;
  s.blade = blade;
  return s;
}

}  // namespace

RotorModel::RotorModel(RotorParameters p) : p_(std::move(p)) {
  p_.validate();
  const int N = p_.num_blades;
  nq_ = N + (p_.lag ? N : 0) + (p_.hub ? 2 : 0) + (p_.shaft_tilt ? 2 : 0) +
        (p_.rotor_speed_dof ? 1 : 0) + (p_.drivetrain ? 1 : 0);
  const QuadratureRule rule = gauss_legendre(p_.quadrature_points);
  gauss_s_ = rule.nodes;
  gauss_w_ = rule.weights;
  const double span = p_.tip_loss * p_.radius - p_.hinge_offset;
  if (!(span > 0)) throw InputError("rotor: tip_loss * radius must lie outboard of the hinge");
  for (size_t k = 0; k < gauss_s_.size(); ++k) {
    gauss_s_[k] *= span;
    gauss_w_[k] *= span;
  }
  SignalList q;
  if (p_.elastic) {
    elastic_ = build_elastic_blade(*p_.elastic, p_.rotor_speed, p_.hinge_offset,
                                   p_.radius - p_.hinge_offset, gauss_s_);
    const int nm = elastic_->num_modes();
    nq_ = N * nm + (p_.hub ? 2 : 0);
    for (int i = 0; i < nm; ++i)
      for (int b = 1; b <= N; ++b)
        q.push_back(make_signal(
            elastic_->names[static_cast<size_t>(i)] + "_" + std::to_string(b), "m",
            "blade " + std::to_string(b) + " " + elastic_->names[static_cast<size_t>(i)] +
                " modal coordinate (" + std::to_string(elastic_->frequencies(i)) +
                " rad/s rotating; unit shape: largest translation 1 m)",
            Frame::rotating, b));
  }
  for (int b = 1; b <= N && !p_.elastic; ++b)
    q.push_back(make_signal("beta_" + std::to_string(b), "rad",
                            "blade " + std::to_string(b) + " flap angle", Frame::rotating, b));
  if (p_.lag && !p_.elastic)
    for (int b = 1; b <= N; ++b)
      q.push_back(make_signal("zeta_" + std::to_string(b), "rad",
                              "blade " + std::to_string(b) + " lag angle", Frame::rotating, b));
  if (p_.hub) {
    q.push_back(make_signal("hub_x", "m", "hub in-plane displacement, x aft"));
    q.push_back(make_signal("hub_y", "m", "hub in-plane displacement, y to the advancing side"));
  }
  if (p_.shaft_tilt) {
    q.push_back(make_signal("shaft_roll", "rad", "shaft roll about the pivot, about hub x"));
    q.push_back(make_signal("shaft_pitch", "rad", "shaft pitch about the pivot, about hub y"));
  }
  if (p_.rotor_speed_dof)
    q.push_back(make_signal("rotor_azimuth", "rad", "rotor azimuth perturbation psi - Omega t"));
  if (p_.drivetrain)
    q.push_back(make_signal("drive_azimuth", "rad",
                            "engine/generator azimuth perturbation (rotor shaft side)"));
  for (auto s : q) {
    s.derivative_order = 2;
    s.kind = StateKind::displacement;
    states_.push_back(s);
  }
  for (auto s : q) {
    s.name += "_dot";
    s.unit += "/s";
    s.description += " rate";
    s.derivative_order = 2;
    s.kind = StateKind::rate;
    states_.push_back(s);
  }
  if (p_.dynamic_inflow)
    for (const char* h : {"0", "1c", "1s"}) {
      Signal s = make_signal(std::string("lambda_") + h, "",
                             std::string("Pitt-Peters induced inflow ") +
                                 (h[0] == '0'   ? "mean"
                                  : h[1] == 'c' ? "x_h/R (fore-aft) gradient"
                                                : "y_h/R (lateral) gradient") +
                                 ", positive down");
      s.derivative_order = 1;
      s.kind = StateKind::none;
      states_.push_back(s);
    }
  inputs_ = {make_signal("theta0", "rad", "collective pitch"),
             make_signal("theta1c", "rad", "lateral cyclic pitch (cos psi)"),
             make_signal("theta1s", "rad", "longitudinal cyclic pitch (sin psi)")};
  if (p_.rotor_speed_dof)
    inputs_.push_back(make_signal(p_.torque_input_name(), "N*m",
                                  p_.wind_turbine ? "generator torque, braking the rotor"
                                                  : "engine torque, driving the rotor"));
  if (p_.individual_pitch)
    for (int b = 1; b <= N; ++b)
      inputs_.push_back(make_signal(
          "pitch_" + std::to_string(b), "rad",
          "blade " + std::to_string(b) + " individual pitch, added to the swashplate pitch",
          Frame::rotating, b));
  disturbances_ = {make_signal("u_gust", "m/s", "gust along hub x (aft)"),
                   make_signal("v_gust", "m/s", "gust along hub y"),
                   make_signal("w_gust", "m/s", "vertical gust, up")};
  if (p_.wind_turbine)
    disturbances_.push_back(make_signal(
        "wind_speed", "m/s",
        "hub-height wind speed perturbation: scales the sheared profile, induction held (frozen "
        "wake)"));
  outputs_ = {make_signal("thrust", "N", "rotor thrust along the shaft (aerodynamic)"),
              make_signal("CT", "", "thrust coefficient T / (rho pi R^2 (Omega R)^2)"),
              make_signal("torque", "N*m", "aerodynamic torque required"),
              make_signal("hub_force_x", "N", "force on the hub along x (hinge shears)"),
              make_signal("hub_force_y", "N", "force on the hub along y (hinge shears)"),
              make_signal("hub_moment_x", "N*m", "moment on the hub about x (roll)"),
              make_signal("hub_moment_y", "N*m", "moment on the hub about y (pitch)")};
  for (int b = 1; b <= N; ++b)
    outputs_.push_back(make_signal(
        "flap_moment_" + std::to_string(b), "N*m",
        "blade " + std::to_string(b) +
            (p_.elastic ? " root flap bending moment" : " flap hinge spring and damper moment"),
        Frame::rotating, b));
  if (p_.dynamic_inflow) {
    outputs_.push_back(make_signal("C_1c", "",
                                   "Pitt-Peters forcing: moment of the aerodynamic z force about "
                                   "the hub, arm x_h, / (rho pi R^3 (Omega R)^2)"));
    outputs_.push_back(make_signal("C_1s", "",
                                   "Pitt-Peters forcing: moment of the aerodynamic z force about "
                                   "the hub, arm y_h, / (rho pi R^3 (Omega R)^2)"));
  }
  if (p_.rotor_speed_dof)
    outputs_.push_back(make_signal("rotor_speed", "rad/s", "rotor speed Omega + phi'"));
  if (p_.drivetrain)
    outputs_.push_back(make_signal(
        "shaft_torque", "N*m", "torque the rotor puts into the drive shaft (spring and damper)"));
  if (p_.lag || p_.elastic)
    for (int b = 1; b <= N; ++b)
      outputs_.push_back(
          make_signal("lag_moment_" + std::to_string(b), "N*m",
                      "blade " + std::to_string(b) +
                          (p_.elastic ? " root lag bending moment, positive bending the blade back"
                                      : " lag hinge spring and damper moment"),
                      Frame::rotating, b));
  // Blade root forces in the rotating frame (the rotating-frame hub loads; their sums over the
  // blades, turned to the hub axes, are hub_force_x/y and the thrust's hinge-shear part).
  for (int b = 1; b <= N; ++b) {
    const std::string blade = "blade " + std::to_string(b) + " ";
    outputs_.push_back(make_signal("root_radial_force_" + std::to_string(b), "N",
                                   blade + "root force on the hub, radial outward", Frame::rotating,
                                   b));
    outputs_.push_back(make_signal("root_inplane_shear_" + std::to_string(b), "N",
                                   blade + "root in-plane shear on the hub, against the rotation",
                                   Frame::rotating, b));
    outputs_.push_back(make_signal("root_vertical_shear_" + std::to_string(b), "N",
                                   blade + "root vertical shear on the hub, up the shaft",
                                   Frame::rotating, b));
  }
  if (!p_.elastic) {
    // Fixed-frame flap coordinates: their period averages are the coning and the tip-path-plane
    // tilt (the first flap harmonics), the CAMRAD-style flapping trim targets.
    outputs_.push_back(make_signal("beta_0", "rad", "coning, (1/N) sum beta_b"));
    outputs_.push_back(make_signal(
        "beta_1c", "rad", "tip-path-plane tilt aft (downstream), (2/N) sum beta_b cos psi_b"));
    outputs_.push_back(make_signal(
        "beta_1s", "rad", "tip-path-plane tilt to the advancing side, (2/N) sum beta_b sin psi_b"));
  }
  if (!p_.wind_turbine) {
    outputs_.push_back(make_signal("inflow_ratio", "",
                                   "mean inflow ratio through the disk, positive down (given, or "
                                   "lambda_f + lambda_0 with Pitt-Peters)"));
    // Wind axes: x_w downstream along the freestream, z_w up; the shaft is tilted forward by
    // alpha_s, so z_hub = (-sin alpha_s, 0, cos alpha_s) and x_hub = (cos alpha_s, 0, sin
    // alpha_s) in wind axes.
    outputs_.push_back(make_signal(
        "lift", "N", "rotor force normal to the freestream, up (hub forces in wind axes)"));
    outputs_.push_back(
        make_signal("propulsive_force", "N",
                    "rotor force along the flight direction, forward (minus the wind-axis drag)"));
  }
}

double RotorModel::period() const { return 2.0 * pi / p_.rotor_speed; }

double RotorModel::thrust_normalization() const {
  const double vt = p_.rotor_speed * p_.radius;
  return p_.air_density * pi * p_.radius * p_.radius * vt * vt;
}

OperatingPoint RotorModel::operating_point() const {
  OperatingPoint op;
  op.set(op::rotor_speed, p_.rotor_speed, "rad/s");
  op.set("advance_ratio", p_.advance_ratio, "");
  op.set("inflow_ratio", p_.inflow_ratio, "");
  if (!p_.wind_turbine) op.set("shaft_angle", p_.shaft_angle, "rad");
  op.set(op::density, p_.air_density, "kg/m^3");
  if (p_.wind_turbine) {
    op.set(op::wind_speed, p_.wind_speed, "m/s");
    op.set("yaw", p_.yaw, "rad");
    op.set("wind_shear", p_.wind_shear, "");
    op.set("axial_induction", p_.axial_induction, "");
  }
  op.set("num_blades", p_.num_blades, "");
  op.set_info("inflow", p_.dynamic_inflow ? "pitt_peters" : "uniform");
  op.set_info("model",
              p_.elastic
                  ? "asekit elastic-blade rotor (lib/rotor/rotor_model.hpp, elastic_blade.hpp)"
                  : "asekit rigid-blade rotor (lib/rotor/rotor_model.hpp)");
  return op;
}

template <typename T>
void RotorModel::evaluate_all(double t, const VectorT<T>& q, const VectorT<T>& qd,
                              const VectorT<T>& qdd, const VectorT<T>& u, const VectorT<T>& w,
                              const VectorT<T>* inflow, VectorT<T>* res, VectorT<T>* out,
                              std::vector<AirfoilCoverageIssue>* coverage,
                              Eigen::Matrix<T, 3, 1>* inflow_forcing) const {
  using std::cos, std::sin;
  const int N = p_.num_blades;
  const double Om = p_.rotor_speed, R = p_.radius, e = p_.hinge_offset,
               m = p_.blade_mass_per_length;
  const double L = R - e, Mb = m * L, Sb = m * L * L / 2.0, Ib = m * L * L * L / 3.0;
  const int iz = N, ih = elastic_ ? N * elastic_->num_modes() : N + (p_.lag ? N : 0);
  // A zero that carries a full-size zero gradient: every constant below is built from it, so no
  // AutoDiff expression mixes a seeded gradient with an empty one (Eigen cannot reconcile those
  // inside nested expressions).
  const T zero = q(0) * 0.0;

  const T xh_dd = p_.hub ? qdd(ih) : zero, yh_dd = p_.hub ? qdd(ih + 1) : zero;
  const T xh_d = p_.hub ? qd(ih) : zero, yh_d = p_.hub ? qd(ih + 1) : zero;
  const int individual_pitch_input = 3 + (p_.rotor_speed_dof ? 1 : 0);  // pitch_1's index in u
  if (w.size() != static_cast<Eigen::Index>(disturbances_.size()))
    throw DimensionError("rotor: " + std::to_string(w.size()) +
                         " disturbances given, the model has " +
                         std::to_string(disturbances_.size()));
  if (u.size() != static_cast<Eigen::Index>(inputs_.size()))
    throw DimensionError("rotor: " + std::to_string(u.size()) + " inputs given, the model has " +
                         std::to_string(inputs_.size()));
  // Support and azimuth motion (hub_kinematics.hpp); without the shaft-tilt and rotor-speed DOFs
  // the body frame is the hub frame and the rotor turns at the constant Omega.
  const int is = ih + (p_.hub ? 2 : 0), ip = is + (p_.shaft_tilt ? 2 : 0), ie = ip + 1;
  const bool tilt = p_.shaft_tilt, spd = p_.rotor_speed_dof, support = tilt || spd;
  auto dof = [&zero](const VectorT<T>& v, bool on, int i) { return on ? T(v(i)) : zero; };
  const auto body = detail::body_motion<T>(
      dof(q, tilt, is), dof(qd, tilt, is), dof(qdd, tilt, is), dof(q, tilt, is + 1),
      dof(qd, tilt, is + 1), dof(qdd, tilt, is + 1),
      Vec3<T>(dof(q, p_.hub, ih), dof(q, p_.hub, ih + 1), zero), Vec3<T>(xh_d, yh_d, zero),
      Vec3<T>(xh_dd, yh_dd, zero), p_.pivot_distance, zero);
  const T phi = dof(q, spd, ip), phi_d = dof(qd, spd, ip), phi_dd = dof(qdd, spd, ip);
  // Air velocity relative to the hub axes (inertial components).
  // With dynamic inflow the given part is lambda_f = inflow_ratio + mu tan(alpha_s) and the
  // induced part varies over the disk (below, per section).
  const bool pp = inflow != nullptr;
  const double lambda_given =
      pp ? p_.inflow_ratio + p_.advance_ratio * std::tan(p_.shaft_angle) : p_.inflow_ratio;
  const T Vx = w(0) + p_.advance_ratio * Om * R, Vy = w(1), Vz = w(2) - lambda_given * Om * R;

  // Wind-turbine mode: the air velocity at a section (rotor_model.hpp), in the rotating frame.
  const double chi = p_.yaw, V = p_.wind_speed, a_ind = p_.axial_induction;
  auto turbine_air = [&](const Vec3<T>& pos, const detail::BladeFrame<T>& f,
                         const VectorT<T>& wv, const T& z0) {
    const T V_hub = z0 + V + wv(3);  // the wind_speed disturbance perturbs the hub-height speed
    T Vh = V_hub;
    if (p_.wind_shear != 0.0) {
      using std::exp, std::log;
      const T height = f.to_nominal(pos)(0) + body.p_hub(0);  // hub x (up) of the section
      Vh = V_hub * exp(p_.wind_shear * log((height + p_.hub_height) / p_.hub_height));
    }
    const T ax = wv(0), ay = wv(1) + Vh * std::sin(chi),
            az = wv(2) - Vh * (std::cos(chi) * (1.0 - a_ind));
    return f.to_rotating(Vec3<T>(ax, ay, az));
  };
  // Accumulations are written a = a + b: AutoDiffScalar's += does not reconcile a zero-length
  // derivative vector (a constant) with a seeded one.
  VectorT<T> r = VectorT<T>::Constant(nq_, zero);
  Vec3<T> hub_force = Vec3<T>::Constant(zero), hub_moment = Vec3<T>::Constant(zero);
  T thrust = zero, torque = zero, moment_1c = zero, moment_1s = zero;
  VectorT<T> flap_moment(N), lag_moment(N);
  Eigen::Matrix<T, 3, Eigen::Dynamic> root_force(3, N);  // column b: on the hub, rotating frame
  Vec3<T> flap_coordinates = Vec3<T>::Constant(zero);    // sum of beta_b (1, cos psi_b, sin psi_b)
  Vec3<T> support_force = Vec3<T>::Constant(zero),
          support_moment = Vec3<T>::Constant(zero);  // body axes

  for (int b = 0; b < N; ++b) {
    const double psi = Om * t + 2.0 * pi * b / N;  // nominal azimuth (coverage report)
    const auto frame = detail::blade_frame<T>(body, phi + psi, phi_d + Om, phi_dd);
    const T cp = frame.cp, sp = frame.sp;
    const Vec3<T> air = frame.to_rotating(Vec3<T>(Vx, Vy, Vz));
    const T theta_b = u(0) + u(1) * cp + u(2) * sp +
                      (p_.individual_pitch ? T(u(individual_pitch_input + b)) : zero);
    // Aerodynamic force per length (rotating frame) at Gauss station k, position pos, velocity
    // vel, chord direction t_sec (toward the leading edge) and normal n_sec, with the pitch
    // theta_extra added to the blade's (elastic twist); accumulates the Pitt-Peters forcing.
    auto section_force = [&](size_t k, const Vec3<T>& pos, const Vec3<T>& vel, const Vec3<T>& t_sec,
                             const Vec3<T>& n_sec, const T& theta_extra) {
      // Hub-axes position of the section in the disk plane (Pitt-Peters inflow and forcing arms).
      const T xh = pos(0) * cp - pos(1) * sp, yh = pos(0) * sp + pos(1) * cp;
      Vec3<T> air_sec = p_.wind_turbine ? turbine_air(pos, frame, w, zero) : air;
      if (pp)
        air_sec(2) =
            air_sec(2) - ((*inflow)(0) + ((*inflow)(1) * xh + (*inflow)(2) * yh) / R) * (Om * R);
      const Vec3<T> W = air_sec - vel;
      const T theta = theta_b + p_.twist * (e + gauss_s_[k]) / R + theta_extra;
      const SectionAero<T> sa =
          section_aero<T>(p_, T(-W.dot(t_sec)), T(-W.dot(n_sec)), theta, zero);
      if constexpr (std::is_same_v<T, double>)
        if (coverage && p_.airfoil && !p_.airfoil->covers(sa.alpha, sa.mach))
          coverage->push_back({b + 1, (e + gauss_s_[k]) / R, psi, sa.alpha, sa.mach});
      const Vec3<T> F = sa.Ft * t_sec + sa.Fn * n_sec;
      if (pp) {
        moment_1c = moment_1c + (gauss_w_[k] * xh * F(2));
        moment_1s = moment_1s + (gauss_w_[k] * yh * F(2));
      }
      return F;
    };
    if (elastic_) {
      // Elastic blade (elastic_blade.hpp): modal coordinates of mode i at q(i N + b); the
      // structure comes from lib/structure, the aerodynamics from the deflected stations. No
      // shaft tilt or speed DOF here (validate()), so the frame turns at the constant Omega.
      const int nm = elastic_->num_modes();
      VectorT<T> qb(nm), qbd(nm), qbdd(nm);
      for (int i = 0; i < nm; ++i)
        qb(i) = q(i * N + b), qbd(i) = qd(i * N + b), qbdd(i) = qdd(i * N + b);
      const ElasticBladeLoads<T> L =
          elastic_blade_loads<T>(*elastic_, gauss_s_, gauss_w_, Om, e, qb, qbd, qbdd, frame.a_hub,
                                 frame.v_hub, zero, section_force);
      for (int i = 0; i < nm; ++i) r(i * N + b) = L.residual(i);
      const Vec3<T> F_root = L.F_aero - L.F_inertia, hinge(zero + e, zero, zero);
      hub_force = hub_force + frame.to_body(F_root);
      root_force.col(b) = F_root;
      hub_moment = hub_moment + frame.to_body(Vec3<T>(hinge.cross(F_root) + L.M_root));
      if (p_.hub) {
        const Vec3<T> F_hub = frame.to_nominal(Vec3<T>(L.F_inertia - L.F_aero));
        r(ih) = r(ih) + F_hub(0);
        r(ih + 1) = r(ih + 1) + F_hub(1);
      }
      thrust = thrust + L.F_aero(2);
      torque = torque + (-L.M_aero(2));
      flap_moment(b) = -L.M_root(1);  // root flap bending moment, positive bending the blade up
      lag_moment(b) = -L.M_root(2);   // root lag bending moment, positive bending it back
      continue;
    }
    const T beta = q(b), beta_d = qd(b), beta_dd = qdd(b);
    const T zeta = p_.lag ? q(iz + b) : zero, zeta_d = p_.lag ? qd(iz + b) : zero,
            zeta_dd = p_.lag ? qdd(iz + b) : zero;
    const T cb = cos(beta), sb = sin(beta), cz = cos(zeta), sz = sin(zeta);
    // Blade direction u(beta, zeta) in the rotating frame (e_r, e_t, z) and its derivatives.
    const Vec3<T> uvec(cb * cz, -cb * sz, sb);
    const Vec3<T> u_b(-sb * cz, sb * sz, cb), u_z(-cb * sz, -cb * cz, zero);
    const Vec3<T> u_bb(-cb * cz, cb * sz, -sb), u_bz(sb * sz, sb * cz, zero),
        u_zz(-cb * cz, cb * sz, zero);
    const Vec3<T> u_dot = u_b * beta_d + u_z * zeta_d;
    const Vec3<T> u_ddot = u_b * beta_dd + u_z * zeta_dd + u_bb * (beta_d * beta_d) +
                           u_bz * (2.0 * beta_d * zeta_d) + u_zz * (zeta_d * zeta_d);
    const Vec3<T> hinge(zero + e, zero, zero);
    // Hub motion in the rotating frame.
    const Vec3<T> ah = frame.a_hub, vh = frame.v_hub;
    // Inertia: the acceleration of a point at s from the hinge is a0 + s a1 (hub_kinematics.hpp).
    const Vec3<T> a0 = ah + frame.transport(hinge);
    const Vec3<T> a1 = frame.transport(uvec) + 2.0 * frame.w.cross(u_dot) + u_ddot;
    const T Qb_inertia = u_b.dot(Sb * a0 + Ib * a1);
    const T Qz_inertia = u_z.dot(Sb * a0 + Ib * a1);
    const Vec3<T> F_inertia = Mb * a0 + Sb * a1;  // integral of m a ds

    // Aerodynamics by Gauss quadrature along the blade.
    const Vec3<T> t_sec(sz, cz, zero);        // chord direction, toward the leading edge
    const Vec3<T> n_sec = uvec.cross(t_sec);  // section normal, up
    Vec3<T> F_aero = Vec3<T>::Constant(zero), M_aero = Vec3<T>::Constant(zero);
    T Qb_aero = zero, Qz_aero = zero;
    for (size_t k = 0; k < gauss_s_.size(); ++k) {
      const double s = gauss_s_[k], wk = gauss_w_[k];
      const Vec3<T> pos = hinge + s * uvec;
      const Vec3<T> vel = vh + frame.w.cross(pos) + s * u_dot;
      const Vec3<T> F = section_force(k, pos, vel, t_sec, n_sec, zero);
      F_aero = F_aero + (wk * F);
      M_aero = M_aero + (wk * pos.cross(F));
      Qb_aero = Qb_aero + (wk * s * u_b.dot(F));
      Qz_aero = Qz_aero + (wk * s * u_z.dot(F));
    }

    const T Mflap = p_.flap_spring * beta + p_.flap_damper * beta_d;
    const T Mlag = p_.lag ? T(p_.lag_spring * zeta + p_.lag_damper * zeta_d) : zero;
    r(b) = Qb_inertia + Mflap - Qb_aero;
    if (p_.lag) r(iz + b) = Qz_inertia + Mlag - Qz_aero;
    // Force the blade puts on the hub through the hinge, and the moment about the hub centre.
    // Flap up is a rotation about -e_t and lag a rotation about -z, so the springs' reactions on
    // the hub are -M_flap e_t and -M_lag z.
    const Vec3<T> F_hinge = F_aero - F_inertia;
    const Vec3<T> M_hub_b = hinge.cross(F_hinge) - Vec3<T>(zero, Mflap, Mlag);
    // Rotating -> hub (shaft) axes.
    hub_force = hub_force + frame.to_body(F_hinge);
    root_force.col(b) = F_hinge;
    hub_moment = hub_moment + frame.to_body(M_hub_b);
    if (p_.hub) {
      const Vec3<T> F_hub = frame.to_nominal(Vec3<T>(F_inertia - F_aero));
      r(ih) = r(ih) + F_hub(0);
      r(ih + 1) = r(ih + 1) + F_hub(1);
    }
    thrust = thrust + (F_aero(2));
    torque = torque + (-M_aero(2));
    flap_moment(b) = Mflap;
    lag_moment(b) = Mlag;
    flap_coordinates = flap_coordinates + Vec3<T>(beta, beta * cp, beta * sp);
    if (support) {
      // Inertia minus aerodynamic loads of the blade on the support, for Kane's equations of the
      // shaft angles and the azimuth (the hinge springs are internal to blade and hub).
      const Vec3<T> M_inertia = hinge.cross(F_inertia) + uvec.cross(Sb * a0 + Ib * a1);
      support_force = support_force + frame.to_body(F_inertia - F_aero);
      support_moment = support_moment + frame.to_body(M_inertia - M_aero);
    }
  }
  T shaft_torque = zero;
  if (support) {
    const auto inertia = detail::support_inertia<T>(
        body, support_force, support_moment, p_.pivot_distance, p_.body_inertia_roll,
        p_.body_inertia_pitch, p_.hub_inertia, phi_d + Om, phi_dd, zero);
    if (tilt) {
      r(is) = inertia.roll + p_.shaft_spring_roll * q(is) + p_.shaft_damper_roll * qd(is);
      r(is + 1) =
          inertia.pitch + p_.shaft_spring_pitch * q(is + 1) + p_.shaft_damper_pitch * qd(is + 1);
    }
    if (spd) {
      const T applied =
          p_.wind_turbine ? T(-u(3)) : T(u(3));  // torque on the rotor or the drive inertia
      if (p_.drivetrain) {
        shaft_torque = p_.shaft_stiffness * (phi - q(ie)) + p_.shaft_damping * (phi_d - qd(ie));
        r(ip) = inertia.azimuth + shaft_torque;
        r(ie) = p_.drive_inertia * qdd(ie) - shaft_torque - applied;
      } else {
        r(ip) = inertia.azimuth - applied;
      }
    }
  }
  if (p_.hub) {
    r(ih) = r(ih) + (p_.hub_mass * xh_dd + p_.hub_damper_x * xh_d + p_.hub_spring_x * q(ih));
    r(ih + 1) =
        r(ih + 1) + (p_.hub_mass * yh_dd + p_.hub_damper_y * yh_d + p_.hub_spring_y * q(ih + 1));
  }
  if (res) *res = r;
  // 1 / (rho pi R^2 (Omega R)^2); 0 without air (no aerodynamic coefficients, not NaN).
  const double cn = p_.air_density > 0 ? 1.0 / thrust_normalization() : 0.0;
  if (out) {
    out->resize(static_cast<Eigen::Index>(outputs_.size()));
    (*out)(0) = thrust;
    (*out)(1) = thrust * cn;
    (*out)(2) = torque;
    (*out)(3) = hub_force(0);
    (*out)(4) = hub_force(1);
    (*out)(5) = hub_moment(0);
    (*out)(6) = hub_moment(1);
    for (int b = 0; b < N; ++b) (*out)(7 + b) = flap_moment(b);
    if (pp) {
      (*out)(7 + N) = moment_1c * (cn / R);
      (*out)(8 + N) = moment_1s * (cn / R);
    }
    Eigen::Index k = 7 + N + (pp ? 2 : 0);
    if (spd) (*out)(k++) = phi_d + Om;
    if (p_.drivetrain) (*out)(k++) = shaft_torque;
    if (p_.lag || elastic_)
      for (int b = 0; b < N; ++b) (*out)(k++) = lag_moment(b);
    for (int b = 0; b < N; ++b) {
      (*out)(k++) = root_force(0, b);
      (*out)(k++) = -root_force(1, b);
      (*out)(k++) = root_force(2, b);
    }
    if (!elastic_) {
      (*out)(k++) = flap_coordinates(0) * (1.0 / N);
      (*out)(k++) = flap_coordinates(1) * (2.0 / N);
      (*out)(k++) = flap_coordinates(2) * (2.0 / N);
    }
    if (!p_.wind_turbine) {
      (*out)(k++) = pp ? T(lambda_given + (*inflow)(0)) : T(zero + p_.inflow_ratio);
      const double ca = std::cos(p_.shaft_angle), sa = std::sin(p_.shaft_angle);
      (*out)(k++) = hub_force(2) * ca + hub_force(0) * sa;
      (*out)(k++) = hub_force(2) * sa - hub_force(0) * ca;
    }
  }
  if (inflow_forcing)
    *inflow_forcing =
        Eigen::Matrix<T, 3, 1>(thrust * cn, moment_1c * (cn / R), moment_1s * (cn / R));
}

template <typename T>
Eigen::Matrix<T, 3, 1> RotorModel::inflow_rate(const Eigen::Matrix<T, 3, 1>& lam,
                                               const Eigen::Matrix<T, 3, 1>& c) const {
  using std::sqrt;
  const double mu = p_.advance_ratio;
  const double lambda_f = p_.inflow_ratio + mu * std::tan(p_.shaft_angle);
  const T lambda = lam(0) + lambda_f;                     // total mean inflow
  const T VT = sqrt(mu * mu + lambda * lambda + 1e-300);  // (1e-300: finite derivative at rest)
  const T V = (mu * mu + lambda * (lambda + lam(0))) / VT;
  const T cos_chi = lambda / VT,
          tan_half_chi = mu / (VT + lambda + 1e-300);  // 0 in hover, descent too
  // Ltilde^-1: the (0, 1c) block [1/2 -k; k d] inverted in closed form, the 1s entry directly.
  // The off-diagonal pair is antisymmetric, so the block's symmetric part is positive definite
  // at any skew and the held-blade inflow dynamics are stable (det = d/2 + k^2 > 0).
  const T k = (15.0 * pi / 64.0) * tan_half_chi, d = 4.0 * cos_chi / (1.0 + cos_chi);
  const T det = 0.5 * d + k * k;
  const T f0 = c(0) - VT * ((d * lam(0) + k * lam(1)) / det);
  const T f1 = c(1) - V * ((0.5 * lam(1) - k * lam(0)) / det);
  const T f2 = c(2) - V * (lam(2) * (1.0 + cos_chi) / 4.0);
  const double Om = p_.rotor_speed;
  return Eigen::Matrix<T, 3, 1>(f0 * (Om * 3.0 * pi / 8.0), f1 * (Om * 45.0 * pi / 16.0),
                                f2 * (Om * 45.0 * pi / 16.0));
}

std::vector<AirfoilCoverageIssue> RotorModel::airfoil_coverage(const std::vector<Vector>& orbit,
                                                               const Vector& u,
                                                               const Vector& w) const {
  std::vector<AirfoilCoverageIssue> out;
  if (!p_.airfoil) return out;
  for (size_t k = 0; k < orbit.size(); ++k) {
    const double t = period() * static_cast<double>(k) / static_cast<double>(orbit.size());
    const Vector& x = orbit[k];
    Vector r;
    const Vector lam = p_.dynamic_inflow ? Vector(x.tail(3)) : Vector();
    // The section angles depend on q, q' and the inflow only, so q'' = 0 serves.
    evaluate_all<double>(t, x.head(nq_), x.segment(nq_, nq_), Vector::Zero(nq_), u, w,
                         p_.dynamic_inflow ? &lam : nullptr, &r, nullptr, &out);
  }
  for (auto& i : out) i.azimuth = std::fmod(i.azimuth, 2.0 * pi);
  return out;
}

template <typename T>
VectorT<T> RotorModel::residual(double t, const VectorT<T>& q, const VectorT<T>& qd,
                                const VectorT<T>& qdd, const VectorT<T>& u,
                                const VectorT<T>& w) const {
  VectorT<T> r;
  evaluate_all<T>(t, q, qd, qdd, u, w, nullptr, &r, nullptr);
  return r;
}

template <typename T>
void RotorModel::calc(double t, const VectorT<T>& x, const VectorT<T>& u, const VectorT<T>& w,
                      VectorT<T>* xdot, VectorT<T>* y) const {
  const VectorT<T> q = x.head(nq_), qd = x.segment(nq_, nq_);
  const VectorT<T> lam = p_.dynamic_inflow ? VectorT<T>(x.tail(3)) : VectorT<T>();
  const VectorT<T>* inflow = p_.dynamic_inflow ? &lam : nullptr;
  // R is linear in q'': M = R(e_i) - R(0) column by column, F = -R(0).
  const VectorT<T> zero = VectorT<T>::Constant(nq_, x(0) * 0.0);  // full-size zero gradients
  VectorT<T> r0, ri;
  Eigen::Matrix<T, 3, 1> forcing;  // C_T, C_1c, C_1s: independent of q''
  evaluate_all<T>(t, q, qd, zero, u, w, inflow, &r0, nullptr, nullptr, &forcing);
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> M(nq_, nq_);
  for (int i = 0; i < nq_; ++i) {
    VectorT<T> ei = zero;
    ei(i) = ei(i) + 1.0;
    evaluate_all<T>(t, q, qd, ei, u, w, inflow, &ri, nullptr);
    M.col(i) = ri - r0;
  }
  const VectorT<T> qdd = solve_small<T>(M, VectorT<T>(-r0));
  if (xdot) {
    xdot->resize(x.size());
    xdot->head(nq_) = qd;
    xdot->segment(nq_, nq_) = qdd;
    if (inflow) xdot->tail(3) = inflow_rate<T>(Eigen::Matrix<T, 3, 1>(lam), forcing);
  }
  if (y) evaluate_all<T>(t, q, qd, qdd, u, w, inflow, nullptr, y);
}

SecondOrderModel RotorModel::second_order_linearization(double t, const Vector& q, const Vector& qd,
                                                        const Vector& qdd, const Vector& u,
                                                        const Vector& w) const {
  if (p_.dynamic_inflow)
    throw InputError(
        "rotor: the second-order linearization has no place for the first-order Pitt-Peters "
        "inflow states; use the first-order linearize()");
  const Eigen::Index n = nq_, nu = u.size(), nw = w.size(), nz = 3 * n + nu + nw;
  auto seed = [nz](const Vector& v, Eigen::Index off) {
    VectorT<AutoDiff> a(v.size());
    for (Eigen::Index i = 0; i < v.size(); ++i) a(i) = AutoDiff(v(i), nz, off + i);
    return a;
  };
  const VectorT<AutoDiff> R = residual<AutoDiff>(t, seed(q, 0), seed(qd, n), seed(qdd, 2 * n),
                                                 seed(u, 3 * n), seed(w, 3 * n + nu));
  Matrix J = Matrix::Zero(n, nz);
  for (Eigen::Index i = 0; i < n; ++i)
    if (R(i).derivatives().size() == nz) J.row(i) = R(i).derivatives().transpose();
  SecondOrderModel m;
  m.K = J.leftCols(n);
  m.Cd = J.middleCols(n, n);
  m.M = J.middleCols(2 * n, n);
  m.F = -J.middleCols(3 * n, nu);
  m.Fw = -J.rightCols(nw);
  for (Eigen::Index i = 0; i < n; ++i) m.dofs.push_back(states_[static_cast<size_t>(i)]);
  m.inputs = inputs_;
  m.disturbances = disturbances_;
  m.op = operating_point();
  return m;
}

template void RotorModel::calc<double>(double, const VectorT<double>&, const VectorT<double>&,
                                       const VectorT<double>&, VectorT<double>*,
                                       VectorT<double>*) const;
template void RotorModel::calc<AutoDiff>(double, const VectorT<AutoDiff>&, const VectorT<AutoDiff>&,
                                         const VectorT<AutoDiff>&, VectorT<AutoDiff>*,
                                         VectorT<AutoDiff>*) const;
template Eigen::Matrix<double, 3, 1> RotorModel::inflow_rate<double>(
    const Eigen::Matrix<double, 3, 1>&, const Eigen::Matrix<double, 3, 1>&) const;
template VectorT<double> RotorModel::residual<double>(double, const VectorT<double>&,
                                                      const VectorT<double>&,
                                                      const VectorT<double>&,
                                                      const VectorT<double>&,
                                                      const VectorT<double>&) const;

}  // namespace ase
