#include "asekit/structure/beam_assembly.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <set>

#include "asekit/core/error.hpp"
#include "asekit/structure/detail/beam_evaluator.hpp"
#include "asekit/linalg/gauss_legendre.hpp"

namespace ase {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using detail::axial_local;
using detail::element_size;
using detail::torsion_local;

// The six points of a rigid body with the inertia (about its c.g.) given; each mass m/6.
std::array<Vec3, 6> body_points(const PointMass& pm, const std::string& who) {
  Mat3 J;
  const auto& I = pm.inertia;  // Ixx Iyy Izz Ixy Ixz Iyz
  J << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
  // Second-moment tensor C = int rho rho^T dm = tr(J)/2 I - J must be positive semidefinite.
  const Mat3 C = 0.5 * J.trace() * Mat3::Identity() - J;
  Eigen::SelfAdjointEigenSolver<Mat3> es(C);
  if (es.eigenvalues().minCoeff() < -1e-12 * std::max(1.0, J.trace()))
    throw InputError(who + ": point mass '" + pm.name +
                     "' has an inertia tensor that violates the triangle inequality "
                     "(Ixx + Iyy >= Izz etc.); no rigid body has it");
  const Vec3 off(pm.offset[0], pm.offset[1], pm.offset[2]);
  std::array<Vec3, 6> pts;
  for (int k = 0; k < 3; ++k) {
    const double a = std::sqrt(3.0 * std::max(0.0, es.eigenvalues()(k)) / pm.mass);
    pts[static_cast<std::size_t>(2 * k)] = off + a * es.eigenvectors().col(k);
    pts[static_cast<std::size_t>(2 * k + 1)] = off - a * es.eigenvectors().col(k);
  }
  return pts;
}

detail::SectionData section_at(const BeamModel& b, double x) {
  const auto& p = b.properties;
  const double lref = b.reference_length > 0 ? b.reference_length : b.length;
  const double xi = x / lref;
  auto val = [&](const PropertyTable& t) { return t.empty() ? 0.0 : t.at(xi); };
  detail::SectionData s;
  s.m = val(p.mass);
  s.ky = val(p.mass_radius_y);
  s.kz = val(p.mass_radius_z);
  s.theta = b.pitch + val(p.twist);
  const double ey = val(p.ea_y), ez = val(p.ea_z);
  s.cy = val(p.cg_y) - ey;
  s.cz = val(p.cg_z) - ez;
  s.ty = val(p.tc_y) - ey;
  s.tz = val(p.tc_z) - ez;
  s.ea = val(p.ea);
  s.ei_flap = val(p.ei_flap);
  s.ei_lag = val(p.ei_lag);
  s.ei_cross = val(p.ei_cross);
  s.gj = val(p.gj);
  s.k_a = val(p.tension_radius);
  return s;
}

SparseMatrix from_triplets(int n, const detail::Triplets& t) {
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

// Rows and columns `keep` of A.
SparseMatrix select(const SparseMatrix& A, const std::vector<int>& rows,
                    const std::vector<int>& cols) {
  std::vector<int> rmap(static_cast<std::size_t>(A.rows()), -1), cmap(static_cast<std::size_t>(A.cols()), -1);
  for (std::size_t i = 0; i < rows.size(); ++i) rmap[static_cast<std::size_t>(rows[i])] = static_cast<int>(i);
  for (std::size_t i = 0; i < cols.size(); ++i) cmap[static_cast<std::size_t>(cols[i])] = static_cast<int>(i);
  detail::Triplets t;
  for (int k = 0; k < A.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(A, k); it; ++it) {
      const int r = rmap[static_cast<std::size_t>(it.row())], c = cmap[static_cast<std::size_t>(it.col())];
      if (r >= 0 && c >= 0) t.emplace_back(r, c, it.value());
    }
  SparseMatrix B(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols.size()));
  B.setFromTriplets(t.begin(), t.end());
  return B;
}

SparseMatrix symmetric(const SparseMatrix& A) { return SparseMatrix(0.5 * (A + SparseMatrix(A.transpose()))); }
SparseMatrix skew(const SparseMatrix& A) { return SparseMatrix(0.5 * (A - SparseMatrix(A.transpose()))); }

}  // namespace

BeamMatrices assemble(const BeamModel& b) {
  b.validate();
  const std::string who = (b.source.empty() ? "" : b.source + ": ") + "beam '" + b.name + "'";
  BeamMatrices out;
  out.name = b.name;
  out.node_x = b.nodes();
  out.axial_order = b.axial_order;
  out.torsion_order = b.torsion_order;
  out.rotor_speed = b.rotation.speed;
  out.rotating = b.rotation.speed != 0 || b.rotation.hub_radius != 0 || b.rotation.precone != 0;
  const int pa = b.axial_order, pt = b.torsion_order;
  const int ne = static_cast<int>(out.node_x.size()) - 1, nn = ne + 1;
  auto ev = std::make_shared<detail::BeamEvaluator>();
  ev->model = b;
  ev->who = who;
  ev->rotating = out.rotating;

  // Number the DOFs node by node, then element interiors: the augmented numbering counts the
  // axial field even when it is inactive; the public numbering (out.dofs) only active fields.
  auto kind_active = [&](int k) {
    switch (static_cast<DofKind>(k)) {
      case DofKind::axial: return b.active.axial;
      case DofKind::lag: case DofKind::lag_slope: return b.active.lag;
      case DofKind::flap: case DofKind::flap_slope: return b.active.flap;
      case DofKind::torsion: return b.active.torsion;
    }
    return false;
  };
  auto kind_augmented = [&](int k) { return k == static_cast<int>(DofKind::axial) || kind_active(k); };
  static const char* suffix[] = {"u", "v", "w", "phi", "w_slope", "v_slope"};
  std::vector<std::array<int, kNodeDofs>> node_aug(static_cast<std::size_t>(nn), {-1, -1, -1, -1, -1, -1});
  out.node_dof.assign(static_cast<std::size_t>(nn), {-1, -1, -1, -1, -1, -1});
  auto add_dof = [&](bool is_public, BeamDof d) {
    const int a = ev->num_aug++;
    if (is_public) {
      ev->public_to_aug.push_back(a);
      out.dofs.push_back(std::move(d));
      return std::pair{a, out.size() - 1};
    }
    ev->internal.push_back(a);
    return std::pair{a, -1};
  };
  for (int n = 0; n < nn; ++n)
    for (int k = 0; k < kNodeDofs; ++k) {
      if (!kind_augmented(k)) continue;
      if (n == 0 && b.root == Boundary::clamped) continue;
      if (n == 0 && b.root == Boundary::pinned && k < 4) continue;
      const auto [a, pub] = add_dof(kind_active(k), {"n" + std::to_string(n) + "." + suffix[k],
                                                    static_cast<DofKind>(k), n, -1});
      node_aug[static_cast<std::size_t>(n)][static_cast<std::size_t>(k)] = a;
      out.node_dof[static_cast<std::size_t>(n)][static_cast<std::size_t>(k)] = pub;
    }
  std::vector<std::vector<int>> local_public(static_cast<std::size_t>(ne));
  ev->element_map.resize(static_cast<std::size_t>(ne));
  out.element_axial.resize(static_cast<std::size_t>(ne));
  out.element_torsion.resize(static_cast<std::size_t>(ne));
  for (int e = 0; e < ne; ++e) {
    auto& pub = local_public[static_cast<std::size_t>(e)];
    auto& aug = ev->element_map[static_cast<std::size_t>(e)];
    pub.assign(static_cast<std::size_t>(element_size(pa, pt)), -1);
    aug.assign(static_cast<std::size_t>(element_size(pa, pt)), -1);
    for (int k = 0; k < kNodeDofs; ++k)
      for (int end = 0; end < 2; ++end) {
        const auto node = static_cast<std::size_t>(e + end);
        pub[static_cast<std::size_t>(kNodeDofs * end + k)] = out.node_dof[node][static_cast<std::size_t>(k)];
        aug[static_cast<std::size_t>(kNodeDofs * end + k)] = node_aug[node][static_cast<std::size_t>(k)];
      }
    auto add_interior = [&](bool is_public, int local, DofKind kind, const char* nm, int j) {
      const auto [a, p] = add_dof(is_public, {"e" + std::to_string(e) + "." + nm + "." +
                                                  std::to_string(j), kind, -1, e});
      aug[static_cast<std::size_t>(local)] = a;
      pub[static_cast<std::size_t>(local)] = p;
    };
    for (int j = 1; j < pa; ++j) add_interior(b.active.axial, axial_local(j, pa), DofKind::axial, "u", j);
    if (b.active.torsion)
      for (int j = 1; j < pt; ++j) add_interior(true, torsion_local(j, pa, pt), DofKind::torsion, "phi", j);
    for (int j = 0; j <= pa; ++j)
      out.element_axial[static_cast<std::size_t>(e)].push_back(pub[static_cast<std::size_t>(axial_local(j, pa))]);
    for (int j = 0; j <= pt; ++j)
      out.element_torsion[static_cast<std::size_t>(e)].push_back(
          pub[static_cast<std::size_t>(torsion_local(j, pa, pt))]);
  }
  const int n = out.size();
  if (n == 0) throw InputError(who + ": every DOF is constrained; nothing to analyse");

  // Rotation: unit axis and root position in beam axes (docs/structure.md, "Rotation").
  const auto& rot = b.rotation;
  ev->spin_axis = Vec3(std::sin(rot.precone), 0.0, std::cos(rot.precone));
  ev->root = rot.hub_radius * Vec3(std::cos(rot.precone), 0.0, -std::sin(rot.precone));

  // Integration points: gauss_points per piece of each element between property stations, so
  // that the piecewise-linear property tables are integrated exactly.
  std::set<double> brk;
  const double lref = b.reference_length > 0 ? b.reference_length : b.length;
  for (const PropertyTable* t : b.properties.all())
    for (double x : t->x) brk.insert(x * lref);
  const QuadratureRule rule = gauss_legendre(b.gauss_points);
  const std::vector<double>&gxi = rule.nodes, &gw = rule.weights;
  for (int e = 0; e < ne; ++e) {
    const double x1 = out.node_x[static_cast<std::size_t>(e)], x2 = out.node_x[static_cast<std::size_t>(e + 1)];
    const double h = x2 - x1;
    std::vector<double> cuts{x1};
    for (double x : brk)
      if (x > x1 + 1e-9 * h && x < x2 - 1e-9 * h) cuts.push_back(x);
    cuts.push_back(x2);
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c)
      for (std::size_t g = 0; g < gxi.size(); ++g) {
        detail::BeamEvaluator::Point p;
        p.element = e;
        p.x = cuts[c] + gxi[g] * (cuts[c + 1] - cuts[c]);
        p.weight = gw[g] * (cuts[c + 1] - cuts[c]);
        detail::shape_rows((p.x - x1) / h, h, pa, pt, p.B);
        p.section = section_at(b, p.x);
        ev->points.push_back(std::move(p));
      }
  }
  // Rigid bodies on nodes: six points each, evaluated with the element that ends (or, at the
  // root, starts) at the node.
  auto node_of = [&](double x) {
    for (int i = 0; i < nn; ++i)
      if (std::abs(out.node_x[static_cast<std::size_t>(i)] - x) <= 1e-9 * b.length) return i;
    return 0;
  };
  for (const auto& pm : b.masses) {
    const int node = node_of(pm.x);
    const int e = node == 0 ? 0 : node - 1;
    const double x1 = out.node_x[static_cast<std::size_t>(e)];
    const double h = out.node_x[static_cast<std::size_t>(e + 1)] - x1;
    for (const Vec3& r : body_points(pm, who)) {
      detail::BeamEvaluator::BodyPoint bp;
      bp.element = e;
      bp.x = out.node_x[static_cast<std::size_t>(node)];
      bp.mass = pm.mass / 6.0;
      bp.offset = r;
      detail::shape_rows(node == 0 ? 0.0 : 1.0, h, pa, pt, bp.B);
      ev->bodies.push_back(std::move(bp));
    }
  }
  for (const auto& s : b.springs) {
    const int a = node_aug[static_cast<std::size_t>(node_of(s.x))][static_cast<std::size_t>(s.dof)];
    if (a >= 0 && out.node_dof[static_cast<std::size_t>(node_of(s.x))][static_cast<std::size_t>(s.dof)] >= 0)
      ev->springs.emplace_back(a, s.stiffness);
  }

  // The undeformed state: mass, Coriolis per unit Omega and elastic stiffness (axial held at
  // zero where inactive, so EA acts only through tension-centre offsets).
  const Vector zero = Vector::Zero(ev->num_aug);
  detail::Triplets tm, tg, tk;
  ev->inertia(zero, &tm, &tg);
  Vector grad = Vector::Zero(ev->num_aug);
  ev->energy(zero, 0.0, 0.0, &grad, &tk);
  const int na = ev->num_aug;
  out.M = symmetric(select(from_triplets(na, tm), ev->public_to_aug, ev->public_to_aug));
  out.G1 = skew(select(from_triplets(na, tg), ev->public_to_aug, ev->public_to_aug));
  out.K0 = symmetric(select(from_triplets(na, tk), ev->public_to_aug, ev->public_to_aug));
  out.evaluator = ev;
  return out;
}

SteadyRotation BeamMatrices::steady(double omega) const {
  SteadyRotation st;
  st.rotor_speed = omega;
  st.deflection = Vector::Zero(size());
  if (omega == 0.0 || !evaluator) {
    st.M = M;
    st.G = SparseMatrix(omega * G1);
    st.K = K0;
    return st;
  }
  const detail::BeamEvaluator& ev = *evaluator;
  const int na = ev.num_aug;
  const double penalty = ev.model.active.axial ? 0.0 : ev.axial_penalty(omega);
  const double w2 = omega * omega;
  // Newton on the energy gradient, continuation in the load factor lambda of Omega^2.
  Vector q = Vector::Zero(na);
  SparseMatrix K;
  double lambda = 0.0, step = 1.0;
  auto solve_at = [&](double lam, Vector& x) {
    for (int it = 0; it < 30; ++it) {
      Vector g = Vector::Zero(na);
      detail::Triplets t;
      ev.energy(x, lam * w2, penalty, &g, &t);
      K = symmetric(from_triplets(na, t));
      Eigen::SparseLU<SparseMatrix> lu(K);
      if (lu.info() != Eigen::Success) return false;
      const Vector dx = lu.solve(-g);
      if (!dx.allFinite()) return false;
      x += dx;
      ++st.iterations;
      const double scale = ev.model.length + x.cwiseAbs().maxCoeff();
      if (dx.cwiseAbs().maxCoeff() <= 1e-11 * scale) return true;
    }
    return false;
  };
  while (lambda < 1.0) {
    const double next = std::min(1.0, lambda + step);
    Vector trial = q;
    if (solve_at(next, trial)) {
      q = trial;
      lambda = next;
      step = std::min(1.0, 2.0 * step);
    } else {
      step *= 0.25;
      if (step < 1e-4)
        throw NumericalError(ev.who + ": no steady equilibrium found at rotor speed " +
                             std::to_string(omega) + " rad/s (Newton failed at " +
                             std::to_string(100.0 * lambda) + " % of the centrifugal load); a "
                             "free or diverging beam has none");
    }
  }
  // Tangent at the converged state, mass and Coriolis there.
  {
    Vector g = Vector::Zero(na);
    detail::Triplets t;
    ev.energy(q, w2, penalty, &g, &t);
    K = symmetric(from_triplets(na, t));
  }
  detail::Triplets tm, tg;
  ev.inertia(q, &tm, &tg);
  SparseMatrix Ma = symmetric(from_triplets(na, tm)), Ga = skew(from_triplets(na, tg)) * omega;
  const auto& P = ev.public_to_aug;
  for (int i = 0; i < size(); ++i) st.deflection(i) = q(P[static_cast<std::size_t>(i)]);
  if (ev.internal.empty()) {
    st.K = select(K, P, P);
    st.M = select(Ma, P, P);
    st.G = select(Ga, P, P);
    return st;
  }
  // Static condensation of the internal (inextensible) axial DOFs:
  // q_a = -K_aa^-1 K_ap q_p, T = [I; -K_aa^-1 K_ap].
  const auto& A = ev.internal;
  const SparseMatrix Kaa = select(K, A, A), Kap = select(K, A, P);
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(Kaa);
  if (ldlt.info() != Eigen::Success)
    throw NumericalError(ev.who + ": the inextensible axial constraint is singular");
  const Matrix X = ldlt.solve(Matrix(Kap));  // K_aa^-1 K_ap
  std::vector<int> all(P);
  all.insert(all.end(), A.begin(), A.end());
  Matrix T(static_cast<Eigen::Index>(all.size()), static_cast<Eigen::Index>(P.size()));
  T.topRows(static_cast<Eigen::Index>(P.size())).setIdentity();
  T.bottomRows(static_cast<Eigen::Index>(A.size())) = -X;
  auto reduce = [&](const SparseMatrix& Z) { return Matrix(T.transpose() * (Matrix(select(Z, all, all)) * T)); };
  const Matrix Kr = reduce(K), Mr = reduce(Ma), Gr = reduce(Ga);
  st.K = Matrix(0.5 * (Kr + Kr.transpose())).sparseView();
  st.M = Matrix(0.5 * (Mr + Mr.transpose())).sparseView();
  st.G = Matrix(0.5 * (Gr - Gr.transpose())).sparseView();
  return st;
}

SecondOrderModel BeamMatrices::at(double omega) const {
  const SteadyRotation st = steady(omega);
  SecondOrderModel s;
  s.M = Matrix(st.M);
  s.Cd = Matrix(st.G);
  s.K = Matrix(st.K);
  for (const auto& d : dofs) {
    Signal sig;
    sig.name = d.name;
    const bool angle = d.kind == DofKind::torsion || d.kind == DofKind::flap_slope ||
                       d.kind == DofKind::lag_slope;
    sig.unit = angle ? "rad" : "m";
    sig.description = name + " " + dof_kind_name(d.kind) +
                      (d.node >= 0 ? " at x = " + std::to_string(node_x[static_cast<std::size_t>(d.node)]) + " m"
                                   : " interior of element " + std::to_string(d.element));
    sig.frame = rotating ? Frame::rotating : Frame::fixed;
    sig.blade = rotating ? 1 : 0;
    sig.derivative_order = 2;
    sig.kind = StateKind::displacement;
    s.dofs.push_back(sig);
  }
  if (rotating) s.op.set(op::rotor_speed, omega, "rad/s");
  s.op.set_info("source", "ase::assemble (" + name + ")");
  s.normalize();
  return s;
}

Matrix BeamMatrices::fields_at(double x, const Matrix& q) const {
  const double L = node_x.back();
  if (!(x >= -1e-12 * L && x <= L * (1 + 1e-12)))
    throw InputError("beam '" + name + "': position x = " + std::to_string(x) +
                     " m outside 0 .. " + std::to_string(L) + " m");
  x = std::clamp(x, 0.0, L);
  const auto it = std::upper_bound(node_x.begin(), node_x.end(), x);
  int e = static_cast<int>(it - node_x.begin()) - 1;
  e = std::clamp(e, 0, static_cast<int>(node_x.size()) - 2);
  const double x1 = node_x[static_cast<std::size_t>(e)], h = node_x[static_cast<std::size_t>(e + 1)] - x1;
  detail::KinMatrix R;
  detail::shape_rows((x - x1) / h, h, axial_order, torsion_order, R);
  const int nd = detail::element_size(axial_order, torsion_order);
  std::vector<int> map(static_cast<std::size_t>(nd), -1);
  for (int k = 0; k < kNodeDofs; ++k) {
    map[static_cast<std::size_t>(k)] = node_dof[static_cast<std::size_t>(e)][static_cast<std::size_t>(k)];
    map[static_cast<std::size_t>(kNodeDofs + k)] = node_dof[static_cast<std::size_t>(e + 1)][static_cast<std::size_t>(k)];
  }
  for (int j = 0; j <= axial_order; ++j)
    map[static_cast<std::size_t>(detail::axial_local(j, axial_order))] =
        element_axial[static_cast<std::size_t>(e)][static_cast<std::size_t>(j)];
  for (int j = 0; j <= torsion_order; ++j)
    map[static_cast<std::size_t>(detail::torsion_local(j, axial_order, torsion_order))] =
        element_torsion[static_cast<std::size_t>(e)][static_cast<std::size_t>(j)];
  Matrix f = Matrix::Zero(6, q.cols());
  for (int i = 0; i < nd; ++i) {
    const int g = map[static_cast<std::size_t>(i)];
    if (g < 0) continue;
    for (int r = 0; r < 6; ++r) f.row(r) += R(r, i) * q.row(g);
  }
  return f;
}

}  // namespace ase
