#include "asekit/control/structured_gain.hpp"

#include "asekit/core/error.hpp"

#include <string>

namespace ase {

StructuredGain StructuredGain::full(const Eigen::MatrixXd& K0) {
  StructuredGain g;
  g.value = K0;
  g.free.setConstant(K0.rows(), K0.cols(), true);
  const double inf = std::numeric_limits<double>::infinity();
  g.lower.setConstant(K0.rows(), K0.cols(), -inf);
  g.upper.setConstant(K0.rows(), K0.cols(), inf);
  return g;
}

void StructuredGain::check() const {
  auto same = [&](Eigen::Index r, Eigen::Index c, const char* what) {
    if (r != value.rows() || c != value.cols())
      throw DimensionError(std::string("StructuredGain: ") + what + " is " + std::to_string(r) +
                           "x" + std::to_string(c) + ", expected " + std::to_string(value.rows()) +
                           "x" + std::to_string(value.cols()));
  };
  same(free.rows(), free.cols(), "mask");
  same(lower.rows(), lower.cols(), "lower bound");
  same(upper.rows(), upper.cols(), "upper bound");
  for (Eigen::Index j = 0; j < value.cols(); ++j)
    for (Eigen::Index i = 0; i < value.rows(); ++i)
      if (free(i, j) && lower(i, j) > upper(i, j))
        throw InputError("StructuredGain: entry (" + std::to_string(i) + "," + std::to_string(j) +
                         ") has lower bound " + std::to_string(lower(i, j)) + " > upper " +
                         std::to_string(upper(i, j)));
}

int StructuredGain::parameter_count() const { return static_cast<int>(free.count()); }

namespace {
Eigen::VectorXd pick(const Eigen::MatrixXd& M,
                     const Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>& free) {
  Eigen::VectorXd p(free.count());
  Eigen::Index k = 0;
  for (Eigen::Index j = 0; j < M.cols(); ++j)
    for (Eigen::Index i = 0; i < M.rows(); ++i)
      if (free(i, j)) p(k++) = M(i, j);
  return p;
}
}  // namespace

Eigen::VectorXd StructuredGain::parameters() const { return pick(value, free); }
Eigen::VectorXd StructuredGain::pack(const Eigen::MatrixXd& dK) const {
  if (dK.rows() != value.rows() || dK.cols() != value.cols())
    throw DimensionError("StructuredGain::pack: gradient size differs from the gain");
  return pick(dK, free);
}
Eigen::VectorXd StructuredGain::lower_bounds() const { return pick(lower, free); }
Eigen::VectorXd StructuredGain::upper_bounds() const { return pick(upper, free); }

Eigen::MatrixXd StructuredGain::gain(const Eigen::VectorXd& p) const {
  if (p.size() != parameter_count())
    throw DimensionError("StructuredGain::gain: " + std::to_string(p.size()) +
                         " parameters, expected " + std::to_string(parameter_count()));
  Eigen::MatrixXd K = value;
  Eigen::Index k = 0;
  for (Eigen::Index j = 0; j < K.cols(); ++j)
    for (Eigen::Index i = 0; i < K.rows(); ++i)
      if (free(i, j)) K(i, j) = p(k++);
  return K;
}

}  // namespace ase
