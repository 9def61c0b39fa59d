#include "asekit/control/gust_shaping.hpp"

#include "asekit/core/error.hpp"

#include <algorithm>

namespace ase {

StateSpace shape_gust(const StateSpace& plant, const GustShaping& shaping) {
  const int ig = require_signal(plant.disturbances(), shaping.input, "gust disturbance");
  const int ir = find_signal(plant.disturbances(), shaping.input + "_rate");
  const int ia = find_signal(plant.disturbances(), shaping.input + "_accel");
  Turbulence t = shaping.turbulence;
  if (t.velocity <= 0) {
    const auto v = plant.operating_point().get("V");
    if (!v)
      throw InputError("gust filter for '" + shaping.input +
                       "': the plant's operating point has no V; give the velocity");
    t.velocity = *v;
  }
  const auto f = shaping_filter(t, shaping.order);
  Matrix Af = f.A, Bf = f.B, Cf = f.C;
  auto uses = [&](int i) {
    return i >= 0 && (plant.G().col(i).cwiseAbs().maxCoeff() > 0 ||
                      plant.H().col(i).cwiseAbs().maxCoeff() > 0);
  };
  // Relative degree needed: 2 with the acceleration column, 1 otherwise (the filter has >= 1).
  if (uses(ia)) {
    double wr = shaping.rolloff;
    if (wr <= 0) {
      const double lam = plant.num_states() ? plant.A().eigenvalues().cwiseAbs().maxCoeff() : 1.0;
      wr = 10 * std::max(lam, 1.0);
    }
    // Series roll-off x_r' = -wr x_r + wr w_g, new w_g = x_r.
    const auto n = Af.rows();
    Matrix A2 = Matrix::Zero(n + 1, n + 1);
    A2.topLeftCorner(n, n) = Af;
    A2.block(n, 0, 1, n) = wr * Cf;
    A2(n, n) = -wr;
    Matrix B2 = Matrix::Zero(n + 1, 1);
    B2.topRows(n) = Bf;
    Matrix C2 = Matrix::Zero(1, n + 1);
    C2(0, n) = 1;
    Af = A2;
    Bf = B2;
    Cf = C2;
  }
  // Rows mapping the filter state to w_g, w_g', w_g'' (and their white-noise feed-through).
  const Matrix Cg = Cf, Cr = Cf * Af, Ca = Cf * Af * Af;
  const Matrix Dr = Cf * Bf, Da = Cf * Af * Bf;
  const auto nx = plant.num_states(), nf = static_cast<int>(Af.rows());
  const Matrix& G = plant.G();
  const Matrix& H = plant.H();
  Matrix A = Matrix::Zero(nx + nf, nx + nf);
  A.topLeftCorner(nx, nx) = plant.A();
  A.bottomRightCorner(nf, nf) = Af;
  Matrix Gn = Matrix::Zero(nx + nf, 1);
  Gn.bottomRows(nf) = Bf;
  Matrix C = Matrix::Zero(plant.num_outputs(), nx + nf);
  C.leftCols(nx) = plant.C();
  Matrix Hn = Matrix::Zero(plant.num_outputs(), 1);
  auto feed = [&](int col, const Matrix& row, const Matrix& d) {
    if (col < 0) return;
    A.topRightCorner(nx, nf) += G.col(col) * row;
    Gn.topRows(nx) += G.col(col) * d;
    C.rightCols(nf) += H.col(col) * row;
    Hn += H.col(col) * d;
  };
  feed(ig, Cg, Matrix::Zero(1, 1));
  feed(ir, Cr, Dr);
  feed(ia, Ca, Da);
  SignalList states = plant.states();
  for (int i = 0; i < nf; ++i) {
    Signal s;
    s.name = "gust_filter.x" + std::to_string(i + 1);
    s.description = "turbulence shaping filter state";
    s.derivative_order = 1;
    states.push_back(s);
  }
  Signal n;
  n.name = shaping.input + "_white";
  n.description = "unit white noise driving the " + std::string(to_string(t.kind)) +
                  " gust filter (sigma = " + std::to_string(t.sigma) + " m/s)";
  Matrix B = Matrix::Zero(nx + nf, plant.num_inputs());
  B.topRows(nx) = plant.B();
  return StateSpace(A, B, Gn, C, plant.D(), Hn, states, plant.inputs(), {n}, plant.outputs(),
                    plant.operating_point());
}

}  // namespace ase
