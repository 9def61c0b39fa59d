#include "asekit/flight/flight_subsets.hpp"

#include <vector>

#include "asekit/core/error.hpp"
#include "asekit/io/number_format.hpp"

namespace ase {

namespace {

std::vector<int> find_all(const SignalList& list, const std::vector<std::string>& names) {
  std::vector<int> idx;
  for (const std::string& n : names) {
    const int i = find_signal(list, n);
    if (i < 0)
      throw InputError("flight subsets: the model has no signal '" + n +
                       "' (expected the 6-DOF flight-dynamics model)");
    idx.push_back(i);
  }
  return idx;
}

StateSpace subset(const StateSpace& f, const std::vector<int>& xs, const std::vector<int>& us) {
  const auto nx = static_cast<Eigen::Index>(xs.size()), nu = static_cast<Eigen::Index>(us.size());
  Matrix A(nx, nx), B(nx, nu), C(nx, nx), D = Matrix::Zero(nx, nu);
  SignalList states, inputs, outputs;
  for (Eigen::Index i = 0; i < nx; ++i) {
    for (Eigen::Index j = 0; j < nx; ++j) A(i, j) = f.A()(xs[i], xs[j]);
    for (Eigen::Index j = 0; j < nu; ++j) B(i, j) = f.B()(xs[i], us[j]);
    states.push_back(f.states()[static_cast<size_t>(xs[i])]);
  }
  C.setIdentity();
  for (const int j : us) inputs.push_back(f.inputs()[static_cast<size_t>(j)]);
  outputs = states;
  return StateSpace::without_disturbances(A, B, C, D, states, inputs, outputs, f.operating_point());
}

}  // namespace

FlightDynamicsSubsets longitudinal_lateral(const StateSpace& f, double tolerance) {
  const std::vector<int> lon = find_all(f.states(), {"u", "w", "q", "theta"}),
                         lat = find_all(f.states(), {"v", "p", "r", "phi", "psi"}),
                         ulon = find_all(f.inputs(), {"collective", "longitudinal_cyclic"}),
                         ulat = find_all(f.inputs(), {"lateral_cyclic", "pedal"});
  FlightDynamicsSubsets out;
  std::string worst;
  // Cross entries of one group of rows: columns of the other group's states and controls.
  auto check = [&](const std::vector<int>& rows, const std::vector<int>& own_x,
                   const std::vector<int>& other_x, const std::vector<int>& own_u,
                   const std::vector<int>& other_u) {
    for (const int i : rows) {
      double row_max = 0;
      for (const int j : own_x) row_max = std::max(row_max, std::abs(f.A()(i, j)));
      for (const int j : other_x) row_max = std::max(row_max, std::abs(f.A()(i, j)));
      for (const int j : own_u) row_max = std::max(row_max, std::abs(f.B()(i, j)));
      for (const int j : other_u) row_max = std::max(row_max, std::abs(f.B()(i, j)));
      if (row_max == 0) continue;
      auto cross = [&](double v, const std::string& what) {
        const double c = std::abs(v) / row_max;
        if (c > out.coupling) {
          out.coupling = c;
          worst = what + " = " + format_double(v) + " (largest entry of its row " +
                  format_double(row_max) + ")";
        }
      };
      const std::string& ri = f.states()[static_cast<size_t>(i)].name;
      for (const int j : other_x)
        cross(f.A()(i, j), "A(" + ri + ", " + f.states()[static_cast<size_t>(j)].name + ")");
      for (const int j : other_u)
        cross(f.B()(i, j), "B(" + ri + ", " + f.inputs()[static_cast<size_t>(j)].name + ")");
    }
  };
  check(lon, lon, lat, ulon, ulat);
  check(lat, lat, lon, ulat, ulon);
  if (out.coupling > tolerance)
    throw InputError("flight subsets: the longitudinal and lateral motions couple: " + worst +
                     ", relative " + format_double(out.coupling) + " above the tolerance " +
                     format_double(tolerance) + " (the aircraft is not symmetric)");
  out.longitudinal = subset(f, lon, ulon);
  out.lateral = subset(f, lat, ulat);
  return out;
}

}  // namespace ase
