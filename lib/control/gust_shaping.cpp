#include "asekit/control/gust_shaping.hpp"

#include "asekit/core/error.hpp"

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
  const auto filter = shaping_filter(t, shaping.order);

  // The gust's derivatives folded into one column w_g (the rule of ase-gust).
  GustColumns cols;
  cols.A = plant.A();
  cols.C = plant.C();
  const Vector zx = Vector::Zero(plant.num_states()), zy = Vector::Zero(plant.num_outputs());
  cols.g = plant.G().col(ig);
  cols.d = plant.H().col(ig);
  cols.g1 = ir >= 0 ? Vector(plant.G().col(ir)) : zx;
  cols.d1 = ir >= 0 ? Vector(plant.H().col(ir)) : zy;
  cols.g2 = ia >= 0 ? Vector(plant.G().col(ia)) : zx;
  cols.d2 = ia >= 0 ? Vector(plant.H().col(ia)) : zy;
  for (const auto& s : plant.outputs()) cols.output_names.push_back(s.name);
  cols.gust_input = shaping.input;
  cols.has_derivatives = ir >= 0 || ia >= 0;
  const FoldedGust f = fold_gust_derivatives(cols, shaping.rolloff);

  // [z; x_f]' = [Af_g  g C_f; 0  A_f] [z; x_f] + [B; 0] u + [0; B_f] n, y = [C  d C_f] + D u.
  const auto nz = f.A.rows(), nf = filter.A.rows();
  const auto nx = plant.num_states();
  Matrix A = Matrix::Zero(nz + nf, nz + nf);
  A.topLeftCorner(nz, nz) = f.A;
  A.topRightCorner(nz, nf) = f.g * filter.C;
  A.bottomRightCorner(nf, nf) = filter.A;
  Matrix B = Matrix::Zero(nz + nf, plant.num_inputs());
  B.topRows(nx) = plant.B();
  Matrix Gn = Matrix::Zero(nz + nf, 1);
  Gn.bottomRows(nf) = filter.B;
  Matrix C(plant.num_outputs(), nz + nf);
  C.leftCols(nz) = f.C;
  C.rightCols(nf) = f.d * filter.C;
  const Matrix Hn = Matrix::Zero(plant.num_outputs(), 1);

  SignalList states = plant.states();
  auto add_state = [&](const std::string& name, const std::string& description) {
    Signal s;
    s.name = name;
    s.description = description;
    s.derivative_order = 1;
    states.push_back(s);
  };
  for (const auto& name : f.rolloff_states)
    add_state(name, "gust roll-off state (the gust's derivatives feed an output)");
  for (Eigen::Index i = 0; i < nf; ++i)
    add_state("gust_filter.x" + std::to_string(i + 1), "turbulence shaping filter state");
  Signal n;
  n.name = shaping.input + "_white";
  n.description = "unit white noise driving the " + std::string(to_string(t.kind)) +
                  " gust filter (sigma = " + std::to_string(t.sigma) + " m/s)";
  return StateSpace(A, B, Gn, C, plant.D(), Hn, states, plant.inputs(), {n}, plant.outputs(),
                    plant.operating_point());
}

}  // namespace ase
