// Assembly of beams, rigid bodies and joints (structure/assembly.hpp).
#include "asekit/structure/assembly.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "asekit/core/error.hpp"
#include "asekit/structure/detail/beam_evaluator.hpp"

namespace ase {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

Mat3 cross_matrix(const Vec3& a) {
  Mat3 s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

std::string vec_text(const Vec3& v) {
  return "(" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " + std::to_string(v.z()) +
         ")";
}

// Interpolated preload N(x), zero outside the table.
double preload_at(const PlacedBeam& b, double x) {
  const auto& xs = b.preload_x;
  if (xs.empty()) return 0.0;
  if (x <= xs.front()) return b.preload.front();
  if (x >= xs.back()) return b.preload.back();
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - xs.begin());
  const double t = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
  return (1 - t) * b.preload[i - 1] + t * b.preload[i];
}

}  // namespace

Matrix AssembledStructure::point_motion(const std::string& name, const Vec3& at) const {
  const int n = static_cast<int>(full_names.size());
  Matrix J = Matrix::Zero(6, n);
  if (name == "ground") return J;
  const auto c = std::find_if(components.begin(), components.end(),
                              [&](const ComponentDofs& d) { return d.name == name; });
  if (c == components.end())
    throw InputError("assembly: unknown component '" + name +
                     "'; expected a body, a beam or ground");
  if (!c->beam) {
    // Rigid body: DOFs (translation of the c.g., rotation); point translation u - r x theta.
    const Vec3 cg = body_cg[static_cast<std::size_t>(c - components.begin())];
    J.block(0, c->first, 3, 3).setIdentity();
    J.block(0, c->first + 3, 3, 3) = -cross_matrix(at - cg);
    J.block(3, c->first + 3, 3, 3).setIdentity();
    return J;
  }
  const std::size_t bi = static_cast<std::size_t>(c->beam_index);
  const BeamMatrices& bm = beams[bi];
  const Vec3 local = beam_axes[bi].transpose() * (at - beam_origin[bi]);
  const double L = bm.node_x.back();
  const double tol = 1e-6 * std::max(1.0, L);
  int node = -1;
  for (std::size_t i = 0; i < bm.node_x.size(); ++i)
    if (std::abs(bm.node_x[i] - local.x()) <= tol) node = static_cast<int>(i);
  if (node < 0 || std::hypot(local.y(), local.z()) > tol)
    throw InputError("assembly: point " + vec_text(at) + " is not a node of beam '" + name +
                     "' (beam coordinates " + vec_text(local) + "); put a node there");
  const auto& nd = bm.node_dof[static_cast<std::size_t>(node)];
  // Local translation (u v w) and rotation vector (phi, -w', v').
  Eigen::Matrix<double, 6, 6> S = Eigen::Matrix<double, 6, 6>::Zero();
  S(0, 0) = S(1, 1) = S(2, 2) = 1.0;
  S(3, 3) = 1.0;
  S(4, 4) = -1.0;
  S(5, 5) = 1.0;
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  A.topLeftCorner<3, 3>() = beam_axes[bi];
  A.bottomRightCorner<3, 3>() = beam_axes[bi];
  const Eigen::Matrix<double, 6, 6> G = A * S;
  for (int k = 0; k < kNodeDofs; ++k)
    if (nd[static_cast<std::size_t>(k)] >= 0)
      J.col(c->first + nd[static_cast<std::size_t>(k)]) = G.col(k);
  return J;
}

AssembledStructure assemble(const Assembly& a) {
  AssembledStructure s;
  auto known = [&](const std::string& nm) {
    return std::any_of(s.components.begin(), s.components.end(),
                       [&](const ComponentDofs& d) { return d.name == nm; });
  };
  int n = 0;
  static const char* body_dof[] = {"x", "y", "z", "rx", "ry", "rz"};
  for (const RigidBody& b : a.bodies) {
    if (b.name.empty() || b.name == "ground" || known(b.name))
      throw InputError("assembly: body name '" + b.name + "' is empty, 'ground' or used twice");
    if (!(b.mass >= 0))
      throw InputError("assembly: body '" + b.name + "': mass " + std::to_string(b.mass) +
                       "; expected >= 0");
    ComponentDofs d{b.name, false, n, 6, -1};
    s.components.push_back(d);
    s.body_cg.push_back(b.cg);
    for (const char* x : body_dof) s.full_names.push_back(b.name + "." + x);
    n += 6;
  }
  for (const PlacedBeam& pb : a.beams) {
    if (pb.name.empty() || pb.name == "ground" || known(pb.name))
      throw InputError("assembly: beam name '" + pb.name + "' is empty, 'ground' or used twice");
    if (!(pb.axes.transpose() * pb.axes).isApprox(Mat3::Identity(), 1e-9))
      throw InputError("assembly: beam '" + pb.name + "': axes are not orthonormal");
    if (pb.preload_x.size() != pb.preload.size() ||
        !std::is_sorted(pb.preload_x.begin(), pb.preload_x.end()))
      throw InputError("assembly: beam '" + pb.name +
                       "': preload stations and values differ in "
                       "count or are not increasing");
    BeamModel m = pb.model;
    m.name = pb.name;
    m.root = Boundary::free;
    m.active = ActiveDofs{};
    s.beams.push_back(assemble(m));
    s.beam_axes.push_back(pb.axes);
    s.beam_origin.push_back(pb.origin);
    s.body_cg.push_back(Vec3::Zero());
    const BeamMatrices& bm = s.beams.back();
    ComponentDofs d{pb.name, true, n, bm.size(), static_cast<int>(s.beams.size()) - 1};
    s.components.push_back(d);
    for (const auto& dof : bm.dofs) s.full_names.push_back(pb.name + "." + dof.name);
    n += bm.size();
  }
  s.M_full = Matrix::Zero(n, n);
  s.K_full = Matrix::Zero(n, n);
  s.C_full = Matrix::Zero(n, n);
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    const RigidBody& b = a.bodies[i];
    const int f = s.components[i].first;
    s.M_full.block(f, f, 3, 3) = b.mass * Mat3::Identity();
    s.M_full.block(f + 3, f + 3, 3, 3) = 0.5 * (b.inertia + b.inertia.transpose());
  }
  for (std::size_t i = 0; i < a.beams.size(); ++i) {
    const ComponentDofs& d = s.components[a.bodies.size() + i];
    const BeamMatrices& bm = s.beams[i];
    s.M_full.block(d.first, d.first, d.count, d.count) = Matrix(bm.M);
    Matrix K = Matrix(bm.K0);
    const PlacedBeam& pb = a.beams[i];
    if (!pb.preload_x.empty()) {
      // Geometric stiffness of the axial preload: int N (v'^2 + w'^2) / 2 dx.
      const detail::BeamEvaluator& ev = *bm.evaluator;
      if (!ev.internal.empty())
        throw NumericalError("assembly: beam '" + pb.name + "' has internal DOFs");
      for (const auto& p : ev.points) {
        const double N = preload_at(pb, p.x) * p.weight;
        const auto& map = ev.element_map[static_cast<std::size_t>(p.element)];
        const Eigen::MatrixXd Ke = N * (p.B.row(detail::kVs).transpose() * p.B.row(detail::kVs) +
                                        p.B.row(detail::kWs).transpose() * p.B.row(detail::kWs));
        for (std::size_t r = 0; r < map.size(); ++r)
          for (std::size_t c = 0; c < map.size(); ++c)
            if (map[r] >= 0 && map[c] >= 0)
              K(map[r], map[c]) += Ke(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c));
      }
    }
    s.K_full.block(d.first, d.first, d.count, d.count) = 0.5 * (K + K.transpose());
  }

  // Joints: constraint rows, springs and dampers.
  std::vector<Eigen::RowVectorXd> rows;
  std::vector<std::pair<std::string, Eigen::RowVectorXd>> relative;  // revolute alpha rows
  for (const Joint& j : a.joints) {
    const std::string who = "assembly: joint '" + j.name + "'";
    if (j.parent == j.child)
      throw InputError(who + ": parent and child are both '" + j.parent + "'");
    for (const std::string* c : {&j.parent, &j.child})
      if (*c != "ground" && !known(*c)) throw InputError(who + ": unknown component '" + *c + "'");
    const Matrix D = s.point_motion(j.child, j.at) - s.point_motion(j.parent, j.at);
    if (j.kind == JointKind::rigid) {
      for (int r = 0; r < 6; ++r) rows.emplace_back(D.row(r));
      continue;
    }
    const double an = j.axis.norm();
    if (!(an > 0)) throw InputError(who + ": axis " + vec_text(j.axis) + " has zero length");
    if (!(j.stiffness >= 0) || !(j.damping >= 0))
      throw InputError(who + ": stiffness " + std::to_string(j.stiffness) + ", damping " +
                       std::to_string(j.damping) + "; expected >= 0");
    const Vec3 nrm = j.axis / an;
    Vec3 e1 = nrm.unitOrthogonal(), e2 = nrm.cross(e1);
    for (int r = 0; r < 3; ++r) rows.emplace_back(D.row(r));
    rows.emplace_back(e1.transpose() * D.bottomRows(3));
    rows.emplace_back(e2.transpose() * D.bottomRows(3));
    const Eigen::RowVectorXd alpha = nrm.transpose() * D.bottomRows(3);
    if (j.locked) rows.push_back(alpha);
    s.K_full += j.stiffness * alpha.transpose() * alpha;
    s.C_full += j.damping * alpha.transpose() * alpha;
    relative.emplace_back(j.name, alpha);
  }
  for (const Gear& g : a.gears) {
    auto find = [&](const std::string& nm) -> const Eigen::RowVectorXd& {
      for (const auto& [name, row] : relative)
        if (name == nm) return row;
      throw InputError("assembly: gear '" + g.name + "': '" + nm + "' is not a revolute joint");
    };
    if (!(g.ratio != 0) || !std::isfinite(g.ratio))
      throw InputError("assembly: gear '" + g.name + "': ratio " + std::to_string(g.ratio) +
                       "; expected a finite ratio other than 0");
    rows.emplace_back(find(g.output) - g.ratio * find(g.input));
  }
  if (rows.empty()) {
    s.T = Matrix::Identity(n, n);
  } else {
    Matrix C(static_cast<Eigen::Index>(rows.size()), n);
    for (std::size_t r = 0; r < rows.size(); ++r) C.row(static_cast<Eigen::Index>(r)) = rows[r];
    Eigen::FullPivLU<Matrix> lu(C);
    s.T = lu.kernel();
    if (lu.rank() == n || s.T.cols() == 0)
      throw InputError("assembly: the joints leave no DOF free");
  }
  for (Eigen::Index j = 0; j < s.T.cols(); ++j) {
    Eigen::Index best = 0;
    s.T.col(j).cwiseAbs().maxCoeff(&best);
    s.names.push_back(s.full_names[static_cast<std::size_t>(best)]);
  }
  s.M = s.T.transpose() * s.M_full * s.T;
  s.K = s.T.transpose() * s.K_full * s.T;
  s.C = s.T.transpose() * s.C_full * s.T;
  s.M = (0.5 * (s.M + s.M.transpose())).eval();
  s.K = (0.5 * (s.K + s.K.transpose())).eval();
  s.C = (0.5 * (s.C + s.C.transpose())).eval();
  return s;
}

SecondOrderModel AssembledStructure::model() const {
  SecondOrderModel m;
  m.M = M;
  m.Cd = C;
  m.K = K;
  for (const auto& nm : names) {
    Signal sig;
    sig.name = nm;
    m.dofs.push_back(sig);
  }
  m.normalize();
  return m;
}

std::vector<AssemblyMode> assembly_modes(const AssembledStructure& s, int count) {
  const int r = static_cast<int>(s.M.rows());
  Eigen::SelfAdjointEigenSolver<Matrix> me(s.M);
  const double mmax = me.eigenvalues().cwiseAbs().maxCoeff();
  std::vector<int> heavy, light;
  for (int i = 0; i < r; ++i) (me.eigenvalues()(i) > 1e-12 * mmax ? heavy : light).push_back(i);
  Matrix V(r, static_cast<Eigen::Index>(heavy.size())),
      Z(r, static_cast<Eigen::Index>(light.size()));
  for (std::size_t i = 0; i < heavy.size(); ++i)
    V.col(static_cast<Eigen::Index>(i)) = me.eigenvectors().col(heavy[i]);
  for (std::size_t i = 0; i < light.size(); ++i)
    Z.col(static_cast<Eigen::Index>(i)) = me.eigenvectors().col(light[i]);
  Matrix Kc = V.transpose() * s.K * V;
  const Matrix Mc = V.transpose() * s.M * V;
  Matrix X;  // massless coordinates per heavy coordinate: b = X a
  if (!light.empty()) {
    const Matrix Kbb = Z.transpose() * s.K * Z, Kba = Z.transpose() * s.K * V;
    Eigen::LDLT<Matrix> ldlt(Kbb);
    if (ldlt.info() != Eigen::Success || ldlt.rcond() < 1e-13)
      throw InputError(
          "assembly: a massless part has no stiffness holding it (a free massless "
          "body or joint)");
    X = -ldlt.solve(Kba);
    Kc += Kba.transpose() * X;
  }
  Kc = (0.5 * (Kc + Kc.transpose())).eval();
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> ge(Kc, (0.5 * (Mc + Mc.transpose())).eval());
  if (ge.info() != Eigen::Success) throw NumericalError("assembly: the eigenproblem failed");
  std::vector<AssemblyMode> out;
  for (int i = 0; i < std::min<int>(count, static_cast<int>(ge.eigenvalues().size())); ++i) {
    AssemblyMode m;
    m.frequency = std::sqrt(std::max(0.0, ge.eigenvalues()(i)));
    Vector red = V * ge.eigenvectors().col(i);
    if (!light.empty()) red += Z * (X * ge.eigenvectors().col(i));
    m.shape = s.T * red;
    const double mm = m.shape.dot(s.M_full * m.shape);
    m.shape /= std::sqrt(mm);
    for (const auto& c : s.components) {
      const Vector q = m.shape.segment(c.first, c.count);
      m.energy_fraction.push_back(q.dot(s.M_full.block(c.first, c.first, c.count, c.count) * q));
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace ase
