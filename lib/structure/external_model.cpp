#include "asekit/structure/external_model.hpp"

#include <cmath>
#include <sstream>

#include "asekit/core/error.hpp"
#include "asekit/io/matrix_market.hpp"

namespace ase {
namespace {

void check_symmetric(const SparseMatrix& A, const std::filesystem::path& file) {
  if (A.rows() != A.cols())
    throw InputError(file.string() + ": matrix is " + std::to_string(A.rows()) + "x" +
                     std::to_string(A.cols()) + "; expected square");
  const SparseMatrix D = A - SparseMatrix(A.transpose());
  double worst = 0, scale = 0;
  int wi = 0, wj = 0;
  for (int c = 0; c < A.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(A, c); it; ++it) scale = std::max(scale, std::abs(it.value()));
  for (int c = 0; c < D.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(D, c); it; ++it)
      if (std::abs(it.value()) > worst) worst = std::abs(it.value()), wi = static_cast<int>(it.row()), wj = c;
  if (worst > 1e-10 * scale) {
    std::ostringstream os;
    os << file.string() << ": matrix not symmetric: entry (" << wi + 1 << ", " << wj + 1
       << ") differs from its transpose by " << worst << "; expected a symmetric matrix";
    throw InputError(os.str());
  }
}

}  // namespace

ModalModel modal_model_from_matrix_market(const std::filesystem::path& mass,
                                          const std::filesystem::path& stiffness,
                                          const BeamModeSelection& select, const ModeOptions& options) {
  const SparseMatrix M = read_matrix_market(mass);
  const SparseMatrix K = read_matrix_market(stiffness);
  check_symmetric(M, mass);
  check_symmetric(K, stiffness);
  if (M.rows() != K.rows())
    throw InputError(stiffness.string() + ": K is " + std::to_string(K.rows()) + "x" +
                     std::to_string(K.cols()) + " but M (" + mass.string() + ") is " +
                     std::to_string(M.rows()) + "x" + std::to_string(M.cols()));
  ModalModel mm = make_modal_model(M, K, select, options);
  mm.model.op.set_info("mass_matrix", mass.string());
  mm.model.op.set_info("stiffness_matrix", stiffness.string());
  return mm;
}

}  // namespace ase
