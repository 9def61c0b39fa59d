#include "asekit/reduce/reduction_result.hpp"

#include "asekit/core/error.hpp"
#include "asekit/core/finite_result.hpp"

namespace ase {

StateSpace with_signals_of(const StateSpace& like, Matrix A, const Matrix& Bw, Matrix C,
                           const Matrix& Dw, SignalList states) {
  const int nu = like.num_inputs(), nw = like.num_disturbances();
  if (Bw.cols() != nu + nw || Dw.cols() != nu + nw)
    throw DimensionError("with_signals_of: input matrices have " + std::to_string(Bw.cols()) +
                         " columns, expected " + std::to_string(nu + nw));
  // Every reduction method builds its model here: a projection or residualization that
  // overflowed (an ill-conditioned basis, a nearly singular A22) stops as a numerical failure
  // of the reduction rather than as bad input "A(2,1) is Inf".
  const char* step = "model reduction: the reduced model";
  require_finite_result(A, step, "A");
  require_finite_result(Bw, step, "[B G]");
  require_finite_result(C, step, "C");
  require_finite_result(Dw, step, "[D H]");
  return StateSpace(std::move(A), Bw.leftCols(nu), Bw.rightCols(nw), std::move(C),
                    Dw.leftCols(nu), Dw.rightCols(nw), std::move(states), like.inputs(),
                    like.disturbances(), like.outputs(), like.operating_point());
}

StateSpace project(const StateSpace& sys, const Matrix& V, const Matrix& Wt, SignalList states) {
  const int n = sys.num_states();
  if (V.rows() != n || Wt.cols() != n || Wt.rows() != V.cols())
    throw DimensionError("project: V is " + std::to_string(V.rows()) + "x" +
                         std::to_string(V.cols()) + " and Wt " + std::to_string(Wt.rows()) + "x" +
                         std::to_string(Wt.cols()) + " for a model of " + std::to_string(n) +
                         " states");
  Matrix Bw(n, sys.num_inputs() + sys.num_disturbances());
  Bw << sys.B(), sys.G();
  Matrix Dw(sys.num_outputs(), Bw.cols());
  Dw << sys.D(), sys.H();
  return with_signals_of(sys, Wt * sys.A() * V, Wt * Bw, sys.C() * V, Dw, std::move(states));
}

SignalList numbered_states(const std::string& prefix, int n, const std::string& description) {
  SignalList s(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    s[static_cast<size_t>(i)].name = prefix + std::to_string(i + 1);
    s[static_cast<size_t>(i)].description = description;
    s[static_cast<size_t>(i)].derivative_order = 1;
  }
  return s;
}

}  // namespace ase
