#include "asekit/structure/modal_model.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "asekit/core/error.hpp"

namespace ase {
namespace {

std::vector<BeamMode> select_modes(const SparseMatrix& M, const SparseMatrix& K,
                               const std::vector<DofKind>& kinds, const BeamModeSelection& s,
                               ModeOptions o, const std::string& who) {
  if (s.count < 1)
    throw InputError(who + ": mode count " + std::to_string(s.count) + "; expected >= 1");
  const int n = static_cast<int>(M.rows());
  const bool filtered = !s.types.empty() || s.min_frequency > 0 || std::isfinite(s.max_frequency);
  o.gyroscopic = false;
  o.count = filtered ? std::min(n - 1 > 0 ? n - 1 : 1, std::max(3 * s.count, s.count + 30))
                     : std::min(s.count, n);
  if (o.method != EigenMethod::sparse && n <= o.sparse_threshold) o.count = std::min(o.count, n);
  const BeamModalResult r = compute_modes(M, SparseMatrix(), K, kinds, o);
  std::vector<BeamMode> kept;
  for (const auto& m : r.modes) {
    if (!s.types.empty() && std::find(s.types.begin(), s.types.end(), m.type) == s.types.end())
      continue;
    if (m.frequency < s.min_frequency || m.frequency > s.max_frequency) continue;
    if (static_cast<int>(kept.size()) < s.count) kept.push_back(m);
  }
  if (kept.empty()) {
    std::ostringstream os;
    os << who << ": no mode matches the selection (types";
    for (const auto& t : s.types) os << ' ' << t;
    os << ", band " << s.min_frequency << " .. " << s.max_frequency << " rad/s); found:";
    for (std::size_t i = 0; i < r.modes.size() && i < 12; ++i)
      os << ' ' << r.modes[i].frequency << " (" << r.modes[i].type << ")";
    throw InputError(os.str());
  }
  return kept;
}

ModalModel build(const SparseMatrix& M, const SparseMatrix& K, const SparseMatrix& G,
                 double omega, const std::vector<BeamMode>& modes, const BeamModeSelection& s,
                 const std::function<double(const Vector&, const BeamMode&)>& scale_of,
                 const std::vector<std::string>& names) {
  const int r = static_cast<int>(modes.size()), n = static_cast<int>(M.rows());
  ModalModel mm;
  mm.rotor_speed = omega;
  mm.shapes.resize(n, r);
  mm.frequencies.resize(r);
  mm.damping_ratio.resize(r);
  for (int i = 0; i < r; ++i) {
    const BeamMode& m = modes[static_cast<std::size_t>(i)];
    Vector x = m.shape.real();
    x /= scale_of(x, m);
    mm.shapes.col(i) = x;
    mm.frequencies(i) = m.frequency;
    mm.types.push_back(m.type);
    mm.participation.push_back(m.participation);
    mm.damping_ratio(i) =
        s.damping.empty() ? 0.0
                          : s.damping[std::min(static_cast<std::size_t>(i), s.damping.size() - 1)];
  }
  const Matrix& P = mm.shapes;
  Matrix Mr = P.transpose() * (M * P), Kr = P.transpose() * (K * P);
  Mr = 0.5 * (Mr + Mr.transpose());
  Kr = 0.5 * (Kr + Kr.transpose());
  mm.generalized_mass = Mr.diagonal();
  mm.generalized_stiffness = Kr.diagonal();
  SecondOrderModel& so = mm.model;
  so.M = Mr;
  so.K = Kr;
  so.Cd = Matrix::Zero(r, r);
  for (int i = 0; i < r; ++i)
    so.Cd(i, i) = 2.0 * mm.damping_ratio(i) * mm.frequencies(i) * mm.generalized_mass(i);
  if (G.size() > 0 && G.nonZeros() > 0) so.Cd += P.transpose() * (G * P);
  for (int i = 0; i < r; ++i) {
    Signal sig;
    sig.name = "mode" + std::to_string(i + 1);
    std::ostringstream d;
    d << mm.types[static_cast<std::size_t>(i)] << " mode, " << mm.frequencies(i) << " rad/s";
    sig.description = d.str();
    sig.derivative_order = 2;
    sig.kind = StateKind::displacement;
    so.dofs.push_back(sig);
  }
  (void)names;
  return mm;
}

}  // namespace

Matrix ModalModel::shapes_at(double x) const {
  if (beam == nullptr)
    throw InputError("modal model: shapes_at needs the beam (external matrices have no geometry)");
  return beam->fields_at(x, shapes);
}

ModalModel make_modal_model(const BeamMatrices& b, double omega, const BeamModeSelection& s,
                            const ModeOptions& o) {
  std::vector<DofKind> kinds;
  for (const auto& d : b.dofs) kinds.push_back(d.kind);
  const SteadyRotation st = b.steady(omega);
  const SparseMatrix& K = st.K;
  const auto modes = select_modes(st.M, K, kinds, s, o, "beam '" + b.name + "'");
  auto scale = [&](const Vector& x, const BeamMode& m) {
    const bool tors = m.type == "torsion";
    double best = 0, val = 1;
    for (int i = 0; i < x.size(); ++i) {
      const auto& d = b.dofs[static_cast<std::size_t>(i)];
      if (d.node < 0) continue;
      const bool pick = tors ? d.kind == DofKind::torsion
                             : (d.kind == DofKind::axial || d.kind == DofKind::lag ||
                                d.kind == DofKind::flap);
      if (pick && std::abs(x(i)) > best) best = std::abs(x(i)), val = x(i);
    }
    if (best == 0) {  // e.g. only slopes or interior DOFs move: use the largest entry
      Eigen::Index k = 0;
      x.cwiseAbs().maxCoeff(&k);
      val = x(k);
    }
    return val;
  };
  ModalModel mm = build(st.M, K, st.G, omega, modes, s, scale, {});
  mm.beam = &b;
  mm.node_x = b.node_x;
  const int nn = static_cast<int>(b.node_x.size());
  mm.node_shapes = Matrix::Zero(kNodeDofs * nn, mm.num_modes());
  for (int nd = 0; nd < nn; ++nd)
    for (int k = 0; k < kNodeDofs; ++k) {
      const int g = b.node_dof[static_cast<std::size_t>(nd)][static_cast<std::size_t>(k)];
      if (g >= 0) mm.node_shapes.row(kNodeDofs * nd + k) = mm.shapes.row(g);
    }
  // Outputs: nodal displacements y = node_shapes eta (the mode shapes travel with the model).
  static const char* suffix[] = {"u", "v", "w", "phi", "w_slope", "v_slope"};
  mm.model.Cq = mm.node_shapes;
  for (int nd = 0; nd < nn; ++nd)
    for (int k = 0; k < kNodeDofs; ++k) {
      Signal y;
      y.name = "n" + std::to_string(nd) + "." + suffix[k];
      y.unit = (k == 0 || k == 1 || k == 2) ? "m" : "rad";
      y.description = b.name + " " + dof_kind_name(static_cast<DofKind>(k)) + " at x = " +
                      std::to_string(b.node_x[static_cast<std::size_t>(nd)]) + " m";
      if (b.rotating) {
        y.frame = Frame::rotating;
        y.blade = 1;
      }
      mm.model.outputs.push_back(y);
    }
  if (b.rotating) {
    mm.model.op.set(op::rotor_speed, omega, "rad/s");
    for (auto& d : mm.model.dofs) {
      d.frame = Frame::rotating;
      d.blade = 1;
    }
  }
  mm.model.op.set_info("source", "ase::make_modal_model (" + b.name + ")");
  mm.model.normalize();
  return mm;
}

ModalModel make_modal_model(const SparseMatrix& M, const SparseMatrix& K, const BeamModeSelection& s,
                            const ModeOptions& o, const std::vector<std::string>& names) {
  if (!names.empty() && static_cast<int>(names.size()) != M.rows())
    throw DimensionError("modal model: " + std::to_string(names.size()) + " DOF names for " +
                         std::to_string(M.rows()) + " DOFs");
  const auto modes = select_modes(M, K, {}, s, o, "external M, K");
  auto scale = [](const Vector& x, const BeamMode&) {
    Eigen::Index k = 0;
    x.cwiseAbs().maxCoeff(&k);
    return x(k);
  };
  ModalModel mm = build(M, K, SparseMatrix(), 0.0, modes, s, scale, names);
  mm.model.op.set_info("source", "ase::make_modal_model (external M, K)");
  mm.model.normalize();
  return mm;
}

}  // namespace ase
