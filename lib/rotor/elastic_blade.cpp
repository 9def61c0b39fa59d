#include "asekit/rotor/elastic_blade.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "asekit/core/error.hpp"
#include "asekit/structure/beam_assembly.hpp"
#include "asekit/structure/modal_model.hpp"
#include "asekit/linalg/gauss_legendre.hpp"

namespace ase {
namespace {

bool all_zero(const PropertyTable& t) {
  return std::all_of(t.value.begin(), t.value.end(), [](double v) { return v == 0.0; });
}

// eps_mkn Q(k, n): the 3-vector of the antisymmetric part of Q.
Eigen::Vector3d axial_vector(const Eigen::Matrix3d& Q) {
  return {Q(1, 2) - Q(2, 1), Q(2, 0) - Q(0, 2), Q(0, 1) - Q(1, 0)};
}

}  // namespace

std::shared_ptr<const ElasticBlade> build_elastic_blade(const ElasticBladeSpec& spec, double omega,
                                                        double hinge_offset, double span_length,
                                                        const std::vector<double>& stations) {
  const std::string who = "rotor: elastic blade beam '" + spec.source + "'";
  if (!spec.beam) throw InputError(who + ": no beam model");
  if (spec.flap_modes < 0 || spec.lag_modes < 0 || spec.flap_modes + spec.lag_modes < 1)
    throw InputError(who + ": flap_modes = " + std::to_string(spec.flap_modes) +
                     ", lag_modes = " + std::to_string(spec.lag_modes) +
                     ", expected counts >= 0 with at least one mode");
  BeamModel beam = *spec.beam;
  if (beam.root == Boundary::free)
    throw InputError(who + ": root: free, expected clamped (hingeless) or pinned (articulated)");
  if (!beam.masses.empty())
    throw InputError(
        who + ": " + std::to_string(beam.masses.size()) +
        " point masses, expected none (the rotor's hub loads integrate the section mass only)");
  if (!all_zero(beam.properties.cg_y) || !all_zero(beam.properties.cg_z))
    throw InputError(
        who +
        ": c.g. offsets (cg_y, cg_z) are not supported with elastic rotor blades, expected 0");
  if (beam.rotation.precone != 0.0)
    throw InputError(who + ": precone = " + std::to_string(beam.rotation.precone) + ", expected 0");
  if (std::abs(beam.length - span_length) > 1e-9 * span_length)
    throw InputError(who + ": length = " + std::to_string(beam.length) +
                     " m, expected the blade span radius - hinge_offset = " +
                     std::to_string(span_length) + " m");
  beam.rotation = {omega, hinge_offset, 0.0};
  const BeamMatrices bm = assemble(beam);

  // Modes: the lowest flap and the lowest lag modes of the rotating beam, one basis.
  auto pick = [&](const char* type, int count) -> Matrix {
    if (count == 0) return Matrix(bm.size(), 0);
    BeamModeSelection sel;
    sel.count = count;
    sel.types = {type};
    const ModalModel mm = make_modal_model(bm, omega, sel);
    if (mm.num_modes() < count)
      throw InputError(who + ": " + std::to_string(mm.num_modes()) + " " + type + " modes found, " +
                       std::to_string(count) + " asked for (" + type + "_modes)");
    return mm.shapes;
  };
  const Matrix flap = pick("flap", spec.flap_modes), lag = pick("lag", spec.lag_modes);
  const int nf = spec.flap_modes, nl = spec.lag_modes, n = nf + nl;
  Matrix Phi(bm.size(), n);
  Phi.leftCols(nf) = flap;
  Phi.rightCols(nl) = -lag;  // lag positive backward, as the rigid lag angle

  auto eb = std::make_shared<ElasticBlade>();
  eb->num_flap = nf;
  eb->num_lag = nl;
  for (int i = 1; i <= nf; ++i) eb->names.push_back("flap" + std::to_string(i));
  for (int i = 1; i <= nl; ++i) eb->names.push_back("lag" + std::to_string(i));
  eb->rotor_speed = omega;
  eb->length = beam.length;
  const SteadyRotation st = bm.steady(omega);
  eb->M = Phi.transpose() * (st.M * Phi);
  eb->K = Phi.transpose() * (st.K * Phi);
  eb->M = 0.5 * (eb->M + eb->M.transpose()).eval();
  eb->K = 0.5 * (eb->K + eb->K.transpose()).eval();
  eb->frequencies.resize(n);
  for (int i = 0; i < n; ++i)
    eb->frequencies(i) = std::sqrt(std::max(0.0, eb->K(i, i) / eb->M(i, i)));
  eb->C = Matrix::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const auto& z = beam.modal_damping;
    const double zeta = z.empty() ? 0.0 : z[std::min(static_cast<std::size_t>(i), z.size() - 1)];
    eb->C(i, i) = 2.0 * zeta * eb->frequencies(i) * eb->M(i, i);
  }
  if (st.G.nonZeros() > 0) eb->C += Phi.transpose() * (st.G * Phi);

  for (double s : stations) eb->station_shapes.push_back(bm.fields_at(s, Phi));

  // Mass integrals over the span, Gauss rules between the nodes and the mass-table stations
  // (the mass is linear in between, the shapes cubic: exact).
  const double L = beam.length, lref = beam.reference_length > 0 ? beam.reference_length : L;
  std::vector<double> cuts = bm.node_x;
  for (double xi : beam.properties.mass.x)
    if (xi * lref > 0 && xi * lref < L) cuts.push_back(xi * lref);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end(),
                         [](double a, double b) { return std::abs(a - b) < 1e-12; }),
             cuts.end());
  const QuadratureRule six = gauss_legendre(6), three = gauss_legendre(3);
  const std::vector<double>&gx = six.nodes, &gw = six.weights, &hx = three.nodes,
        &hw = three.weights;
  eb->S = Matrix::Zero(3, n);
  eb->T = Matrix::Zero(3, n);
  std::vector<Eigen::Matrix3d> P(static_cast<std::size_t>(n * n), Eigen::Matrix3d::Zero());
  eb->coriolis.assign(static_cast<std::size_t>(n * n * n), 0.0);
  Matrix A0 = Matrix::Zero(n, n);  // A_jk at the start of the segment
  // Transverse slope products v_j' v_k' + w_j' w_k' at x.
  auto slope_products = [&](double x) {
    const Matrix f = bm.fields_at(x, Phi);
    return Matrix(f.row(5).transpose() * f.row(5) + f.row(4).transpose() * f.row(4));
  };
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
    const double a = cuts[c], h = cuts[c + 1] - a;
    for (std::size_t g = 0; g < gx.size(); ++g) {
      const double x = a + h * gx[g], wgt = h * gw[g] * beam.properties.mass.at(x / lref);
      const Matrix f = bm.fields_at(x, Phi);
      const Matrix phi = f.topRows(3);
      Matrix A = A0;  // A_jk(x) = A_jk(a) + int_a^x
      for (std::size_t k = 0; k < hx.size(); ++k)
        A += (x - a) * hw[k] * slope_products(a + (x - a) * hx[k]);
      eb->mass += wgt;
      eb->first_moment += wgt * x;
      eb->S += wgt * phi;
      eb->T += (wgt * x) * phi;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          P[static_cast<std::size_t>(i * n + j)] += wgt * phi.col(i) * phi.col(j).transpose();
          for (int k = 0; k < n; ++k)
            eb->coriolis[static_cast<std::size_t>((i * n + j) * n + k)] +=
                wgt * phi(1, i) * A(j, k);
        }
    }
    for (std::size_t k = 0; k < hx.size(); ++k) A0 += h * hw[k] * slope_products(a + h * hx[k]);
  }
  Eigen::Matrix3d Pl = Eigen::Matrix3d::Zero(), Z = Eigen::Matrix3d::Zero();
  Pl(0, 0) = Pl(1, 1) = 1.0;
  Z(0, 1) = -1.0;
  Z(1, 0) = 1.0;
  for (const auto& Pij : P) {
    eb->cross_I.push_back(axial_vector(Pij));
    eb->cross_P.push_back(axial_vector(Pij * Pl.transpose()));
    eb->cross_Z.push_back(axial_vector(Pij * Z.transpose()));
  }
  return eb;
}

}  // namespace ase
