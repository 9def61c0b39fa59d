#include "asekit/analysis/gust_discrete.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "asekit/analysis/eigen_decomposition.hpp"
#include "asekit/analysis/time_response.hpp"
#include "asekit/core/error.hpp"

namespace ase {
namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void require_positive(double v, const std::string& what) {
  if (!(std::isfinite(v) && v > 0))
    throw InputError(what + " = " + fmt(v) + ": expected a positive finite value");
}

}  // namespace

double cs25_reference_gust_velocity(double altitude_m) {
  if (!(altitude_m >= 0 && altitude_m <= 18288.0))
    throw InputError("altitude " + std::to_string(altitude_m) +
                     " m: CS-25.341 gives U_ref from 0 to 18288 m (60000 ft)");
  if (altitude_m <= 4572.0) return 17.07 - (17.07 - 13.41) * altitude_m / 4572.0;
  return 13.41 - (13.41 - 6.36) * (altitude_m - 4572.0) / (18288.0 - 4572.0);
}

std::vector<double> default_gradients() {
  std::vector<double> h;
  for (int i = 0; i < 12; ++i) h.push_back(9.0 + (107.0 - 9.0) * i / 11.0);
  return h;
}

DiscreteGustResult discrete_gust_response(const GustPlant& plant,
                                          const DiscreteGustOptions& options) {
  if (!(options.velocity > 0))
    throw InputError("velocity: missing or not positive (found " + fmt(options.velocity) +
                     "); a discrete gust of gradient H lasts 2H/V and needs the true airspeed V");
  require_positive(options.velocity, "velocity");
  require_positive(options.u_ref, "U_ref");
  require_positive(options.f_g, "F_g");
  require_positive(options.density_ratio, "density ratio");
  require_positive(options.h_ref, "H_ref");
  const std::vector<double> Hs =
      options.gradients.empty() ? default_gradients() : options.gradients;
  for (double H : Hs) require_positive(H, "gradient length H");

  double w_max = 0, w_min = std::numeric_limits<double>::infinity();
  if (plant.num_states() > 0) {
    const auto eig = eigen_decomposition(plant.A, false);
    for (Eigen::Index i = 0; i < eig.values.size(); ++i) {
      const double w = std::abs(eig.values(i));
      w_max = std::max(w_max, w);
      if (w > 1e-9) w_min = std::min(w_min, w);
    }
  }
  const StateSpace sys = StateSpace::without_disturbances(plant.A, plant.g, plant.C, plant.d);
  DiscreteGustResult result;
  const int ny = plant.num_outputs();
  for (double H : Hs) {
    DiscreteGustCase c;
    c.H = H;
    c.u_ds = options.u_ref * options.f_g * std::pow(H / options.h_ref, 1.0 / 6.0) /
             std::sqrt(options.density_ratio);
    c.duration = 2.0 * H / options.velocity;
    double dt = options.dt;
    if (dt <= 0) {
      dt = c.duration / 100.0;
      if (w_max > 0) dt = std::min(dt, 2.0 * std::numbers::pi / w_max / 20.0);
    }
    double t_end = options.t_end;
    if (t_end <= 0) {
      t_end = c.duration + (std::isfinite(w_min) ? 3.0 * 2.0 * std::numbers::pi / w_min : 0.0);
      t_end = std::max(t_end, std::max(2.0, 2.0 * c.duration));
    }
    InputSignal u;
    u.shape = InputShape::one_minus_cosine;
    u.amplitude = c.u_ds;
    u.start = 0.0;
    u.duration = c.duration;
    const TimeResponse r = simulate(sys, 0, u, dt, t_end);
    c.peak_max.assign(static_cast<std::size_t>(ny), -std::numeric_limits<double>::infinity());
    c.peak_min.assign(static_cast<std::size_t>(ny), std::numeric_limits<double>::infinity());
    c.time_of_max.assign(static_cast<std::size_t>(ny), 0.0);
    c.time_of_min.assign(static_cast<std::size_t>(ny), 0.0);
    for (std::size_t k = 0; k < r.time.size(); ++k)
      for (int j = 0; j < ny; ++j) {
        const double y = r.outputs(static_cast<Eigen::Index>(k), j);
        const auto jj = static_cast<std::size_t>(j);
        if (y > c.peak_max[jj]) {
          c.peak_max[jj] = y;
          c.time_of_max[jj] = r.time[k];
        }
        if (y < c.peak_min[jj]) {
          c.peak_min[jj] = y;
          c.time_of_min[jj] = r.time[k];
        }
      }
    if (options.keep_histories) {
      c.time = r.time;
      c.gust.resize(r.time.size());
      for (std::size_t k = 0; k < r.time.size(); ++k)
        c.gust[k] = r.input(static_cast<Eigen::Index>(k), 0);
      c.outputs = r.outputs;
    }
    result.cases.push_back(std::move(c));
  }
  for (int j = 0; j < ny; ++j) {
    DiscreteGustPeak p;
    const auto jj = static_cast<std::size_t>(j);
    p.name = plant.output_names[jj];
    p.unit = plant.output_units[jj];
    double best = -1;
    for (const auto& c : result.cases) {
      for (auto [v, t] : {std::pair{c.peak_max[jj], c.time_of_max[jj]},
                          std::pair{c.peak_min[jj], c.time_of_min[jj]}}) {
        if (std::abs(v) > best) {
          best = std::abs(v);
          p.peak = v;
          p.critical_H = c.H;
          p.time = t;
        }
      }
    }
    result.peaks.push_back(p);
  }
  return result;
}

}  // namespace ase
