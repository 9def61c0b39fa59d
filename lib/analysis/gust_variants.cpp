// Many turbulence variants of one plant in its modal coordinates (gust_variants.hpp).
#include "asekit/analysis/gust_variants.hpp"

#include <cmath>
#include <limits>

#include "asekit/analysis/detail/modal_basis.hpp"
#include "asekit/linalg/parallel_for.hpp"
#include "asekit/analysis/gust_statistics.hpp"
#include "asekit/core/error.hpp"
#include "asekit/linalg/lyapunov.hpp"

namespace ase {

using cd = std::complex<double>;

struct ModalGustPlant::Data {
  const GustPlant& plant;
  detail::ModalBasis basis;
  ComplexVector g;    ///< X^-1 D^-1 g
  ComplexMatrix O;    ///< 2 ny x n: C D X (outputs), C D X diag(lambda) (their rates)
  ComplexMatrix res;  ///< ny x n: residues (C D X)_ai g^_i of h(jw)
  ComplexMatrix H;    ///< n x 2 ny: H_ja = sum_i O_ai g^_i / (lambda_i + conj(lambda_j))
  Vector Cg;          ///< C g: the rates' direct term from the gust velocity

  explicit Data(const GustPlant& p) : plant(p), basis(detail::modal_basis(p.A)) {
    const int n = p.num_states(), ny = p.num_outputs();
    g = n > 0 ? ComplexMatrix(basis.to_modal_rows(p.g)).col(0) : ComplexVector();
    const ComplexMatrix CX = n > 0 ? basis.to_modal_columns(p.C) : ComplexMatrix(ny, 0);
    O.resize(2 * ny, n);
    O.topRows(ny) = CX;
    O.bottomRows(ny) = CX * basis.lambda.asDiagonal();
    res = CX * g.asDiagonal();
    Cg = p.C * p.g;
    // The variant-independent half of O Z O^H: the Cauchy matrix 1 / (lambda_i + conj lambda_j)
    // against alpha_ai = O_ai g^_i, O(n^2 ny). Row blocks of j keep the inner loop contiguous.
    const ComplexMatrix alpha = O * g.asDiagonal();  // 2 ny x n
    H = ComplexMatrix::Zero(n, 2 * ny);
    const ComplexVector& l = basis.lambda;
    ComplexVector cauchy(n);
    for (int j = 0; j < n; ++j) {
      cauchy = (l.array() + std::conj(l(j))).inverse();
      H.row(j) = (alpha * cauchy).transpose();
    }
  }
};

ModalGustPlant::ModalGustPlant(const GustPlant& plant) : d_(std::make_unique<Data>(plant)) {}
ModalGustPlant::~ModalGustPlant() = default;

const GustPlant& ModalGustPlant::plant() const { return d_->plant; }
const ComplexVector& ModalGustPlant::eigenvalues() const { return d_->basis.lambda; }
double ModalGustPlant::basis_condition() const { return d_->basis.condition; }

MethodResult ModalGustPlant::lyapunov(const Turbulence& turbulence, int von_karman_order) const {
  const Data& d = *d_;
  const GustPlant& p = d.plant;
  const ShapingFilter f = shaping_filter(turbulence, von_karman_order);
  const int n = p.num_states(), ny = p.num_outputs(), nf = static_cast<int>(f.A.rows());
  const int no = 2 * ny;
  // Filter covariance and the Sylvester block P12 = X Y (rows Y_i from one triangular solve
  // each: the cascade's A_f is lower triangular).
  const Matrix P22 = solve_lyapunov(f.A, f.B * f.B.transpose()).X;
  const Vector c = P22 * f.C.transpose();
  const bool lower = f.A.isLowerTriangular(0.0);
  ComplexMatrix Y(n, nf), L(nf, nf);
  for (int i = 0; i < n; ++i) {
    L = f.A.cast<cd>();
    L.diagonal().array() += d.basis.lambda(i);
    const ComplexVector y =
        lower ? ComplexVector(L.triangularView<Eigen::Lower>().solve(c.cast<cd>()))
              : ComplexVector(L.partialPivLu().solve(c.cast<cd>()));
    Y.row(i) = (-d.g(i)) * y.transpose();
  }
  const ComplexVector s = Y * f.C.transpose().cast<cd>();  // s^ = X^-1 D^-1 P12 C_f^T
  // O_x P11 O_x^T = O^ Z O^H = -(T + T^H), T_ab = sum_j H_ja conj(O_bj s^_j).
  const ComplexMatrix beta = d.O * s.asDiagonal();
  const ComplexMatrix T = (beta.conjugate() * d.H).transpose();
  Matrix cov = -(T + T.adjoint()).real();
  // Filter columns of the outputs: y = ... + d C_f x_f, y' = ... + (C g C_f + d C_f A_f) x_f.
  Matrix Of(no, nf);
  Of.topRows(ny) = p.d * f.C;
  Of.bottomRows(ny) = p.C * p.g * f.C + p.d * (f.C * f.A);
  const Matrix OP12 = (d.O * Y).real() * Of.transpose();  // O_x P12 O_f^T
  cov += OP12 + OP12.transpose() + Of * P22 * Of.transpose();
  Vector rate(ny);
  const double direct = (f.C * f.B)(0, 0);
  for (int i = 0; i < ny; ++i)
    rate(i) = p.d(i) != 0.0 && direct != 0.0 ? std::numeric_limits<double>::infinity()
                                             : cov(ny + i, ny + i);
  MethodResult r;
  r.method = "lyapunov";
  r.error_estimate = d.basis.condition * std::numeric_limits<double>::epsilon();
  fill_statistics(r, p, cov.topLeftCorner(ny, ny), rate, turbulence.sigma);
  return r;
}

Eigen::VectorXcd ModalGustPlant::frequency_response(double omega) const {
  const Data& d = *d_;
  const int n = d.plant.num_states(), ny = d.plant.num_outputs();
  Eigen::VectorXcd h = d.plant.d.cast<cd>();
  const cd jw(0.0, omega);
  for (int i = 0; i < n; ++i) {
    const cd t = 1.0 / (jw - d.basis.lambda(i));
    for (int a = 0; a < ny; ++a) h(a) += d.res(a, i) * t;
  }
  return h;
}

MethodResult ModalGustPlant::frequency(const Turbulence& turbulence,
                                       const GustOptions& options) const {
  return frequency_path(d_->plant, turbulence, options, d_->basis.lambda,
                        [this](double w) { return frequency_response(w); });
}

PsdTable ModalGustPlant::psd(const Turbulence& turbulence,
                             const std::vector<double>& omegas) const {
  validate(turbulence);
  PsdTable t;
  t.omega = omegas;
  t.outputs.resize(static_cast<Eigen::Index>(omegas.size()), d_->plant.num_outputs());
  for (std::size_t k = 0; k < omegas.size(); ++k) {
    const double phi = temporal_psd(turbulence, omegas[k]);
    t.gust.push_back(phi);
    const Eigen::VectorXcd h = frequency_response(omegas[k]);
    for (int i = 0; i < d_->plant.num_outputs(); ++i)
      t.outputs(static_cast<Eigen::Index>(k), i) = std::norm(h(i)) * phi;
  }
  return t;
}

GustResult ModalGustPlant::response(const Turbulence& turbulence,
                                    const GustOptions& options) const {
  validate(turbulence);
  require_stable_eigenvalues(d_->basis.lambda);
  GustResult out;
  out.turbulence = turbulence;
  out.filter = &rational_shape(turbulence.kind, options.von_karman_order);
  if (options.method != Method::frequency)
    out.lyapunov = lyapunov(turbulence, options.von_karman_order);
  if (options.method != Method::lyapunov) out.frequency = frequency(turbulence, options);
  if (out.lyapunov && out.frequency) {
    for (std::size_t i = 0; i < out.lyapunov->outputs.size(); ++i) {
      const double a = out.lyapunov->outputs[i].rms, b = out.frequency->outputs[i].rms;
      out.rms_relative_difference.push_back(b > 0 ? std::abs(a - b) / b : std::abs(a - b));
    }
  }
  return out;
}

std::vector<GustResult> gust_response_variants(const GustPlant& plant,
                                               const std::vector<Turbulence>& variants,
                                               const GustOptions& options, int threads,
                                               VariantsReport* report) {
  for (const auto& t : variants) validate(t);
  // The von Karman fit is cached behind a mutex: compute it before the workers start.
  rational_shape(SpectrumKind::von_karman, options.von_karman_order);
  std::vector<GustResult> out(variants.size());
  VariantsReport rep;
  std::unique_ptr<ModalGustPlant> modal;
  if (options.modal_variants && plant.num_states() > 0) {
    modal = std::make_unique<ModalGustPlant>(plant);
    rep.basis_condition = modal->basis_condition();
    if (!(modal->basis_condition() <= options.max_basis_condition)) {
      rep.reason = "the eigenvector basis is ill-conditioned (condition " +
                   std::to_string(modal->basis_condition()) + ")";
      modal.reset();
    } else {
      require_stable_eigenvalues(modal->eigenvalues());
    }
  } else {
    rep.reason = options.modal_variants ? "no states" : "modal variants switched off";
  }
  rep.modal = modal != nullptr;
  parallel_for(variants.size(), thread_count(threads), [&](std::size_t i) {
    out[i] =
        modal ? modal->response(variants[i], options) : gust_response(plant, variants[i], options);
  });
  if (report) *report = rep;
  return out;
}

}  // namespace ase
