#pragma once
/// @file
/// Discrete "1-cos" gusts (CS-25.341(a) / FAR 25.341(a)): for each gradient length H the gust
///   U(s) = (U_ds / 2) (1 - cos(pi s / H)),  0 <= s <= 2 H  (s: distance penetrated, m),
///   U_ds = U_ref F_g (H / H_ref)^(1/6),   H_ref = 107 m (350 ft),
/// seen in time at t = s / V, is applied to the plant from rest; the time history of every
/// output and its peak over the gradient lengths ("critical H") are returned. The time
/// integration is exact for inputs linear between samples (time_response.hpp, first-order hold).

#include <string>
#include <vector>

#include "asekit/analysis/gust_plant.hpp"

namespace ase {

/// CS-25.341(a)(5)(i) reference gust velocity U_ref (m/s, EAS) at an altitude (m):
/// 17.07 m/s (56 ft/s) at sea level, reduced linearly to 13.41 m/s (44 ft/s) at 4572 m
/// (15 000 ft), then linearly to 6.36 m/s (20.86 ft/s) at 18 288 m (60 000 ft), at V_C;
/// (a)(5)(ii): half of these values at V_D. @throws InputError for an altitude outside 0..18288 m.
double cs25_reference_gust_velocity(double altitude_m);

struct DiscreteGustOptions {
  /// Gradient lengths H (m). CS-25.341: a sufficient number between 9 m (30 ft) and 107 m
  /// (350 ft); default: 12 values spaced evenly in H from 9 to 107 m.
  std::vector<double> gradients;
  double u_ref = 17.07;        ///< U_ref, m/s (EAS; multiply by 1/sqrt(density ratio) for TAS)
  double density_ratio = 1.0;  ///< sigma = rho / rho_0: gust TAS = EAS / sqrt(sigma)
  double f_g = 1.0;            ///< flight profile alleviation factor F_g (CS-25.341(a)(6))
  double h_ref = 107.0;        ///< m (350 ft)
  double velocity = 0.0;       ///< true airspeed V, m/s (required)
  double dt = 0.0;             ///< time step, s; 0: min(2H/V / 100, 1/(20 f_max)) (f_max from A)
  double t_end = 0.0;          ///< s; 0: 2H/V + 3 periods of the slowest mode (at least 2 s)
  bool keep_histories = true;
};

/// One gradient length.
struct DiscreteGustCase {
  double H = 0;                            ///< m
  double u_ds = 0;                         ///< design gust velocity (TAS), m/s
  double duration = 0;                     ///< 2 H / V, s
  std::vector<double> time;                ///< s (when keep_histories)
  std::vector<double> gust;                ///< gust velocity at each time, m/s
  Matrix outputs;                          ///< time x ny (when keep_histories)
  std::vector<double> peak_max, peak_min;  ///< per output: max and min over time
  std::vector<double> time_of_max, time_of_min;
};

/// Per output: the largest |peak| over all H and the H that gives it.
struct DiscreteGustPeak {
  std::string name, unit;
  double peak = 0;        ///< signed value with the largest magnitude
  double critical_H = 0;  ///< m
  double time = 0;        ///< s after gust entry
};

struct DiscreteGustResult {
  std::vector<DiscreteGustCase> cases;
  std::vector<DiscreteGustPeak> peaks;
};

/// @throws InputError for V <= 0, an H <= 0, or non-positive U_ref, F_g, density ratio.
DiscreteGustResult discrete_gust_response(const GustPlant& plant,
                                          const DiscreteGustOptions& options);

/// The default gradient set (12 values, 9..107 m).
std::vector<double> default_gradients();

}  // namespace ase
