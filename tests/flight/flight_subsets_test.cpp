// Longitudinal and lateral subsets: a symmetric side-by-side helicopter (two identical rotors
// turning opposite ways, mirror images in the x-z plane, mirrored mixing) decouples, and the
// subsets' eigenvalues are the full model's; the single-main-rotor helicopter couples and the
// error names the entry. (A coaxial pair at two heights is not symmetric: the rotors' opposite
// side forces on a pitch rate act at different heights and roll the aircraft.)
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "asekit/core/error.hpp"
#include "asekit/flight/flight_dynamics.hpp"
#include "asekit/flight/flight_subsets.hpp"
#include "flight/flight_fixtures.hpp"

namespace ase {
namespace {

std::vector<double> sorted_real_parts(const Matrix& A) {
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Matrix>(A).eigenvalues();
  std::vector<double> v;
  for (Eigen::Index i = 0; i < ev.size(); ++i) v.push_back(ev(i).real());
  std::sort(v.begin(), v.end());
  return v;
}

TEST(FlightSubsets, SymmetricSideBySideHelicopterSplits) {
  FlightVehicle v = test::test_single_rotor_vehicle();
  v.rotors[0].name = "right";
  v.rotors[0].hub = Eigen::Vector3d(0, 6, -1.5);
  FlightRotor left = v.rotors[0];
  left.name = "left";
  left.direction = -1;
  left.hub = Eigen::Vector3d(0, -6, -1.5);
  v.rotors.push_back(left);
  v.airframe.mass = 4000;
  // Mirrored mixing: theta1s alike; theta1c and the differential collective (on pedal, for the
  // test: an antisymmetric control) opposite.
  Matrix g = Matrix::Zero(6, 4);
  g(0, 0) = g(3, 0) = 1;
  g(2, 1) = g(5, 1) = 1;
  g(1, 2) = 1, g(4, 2) = -1;
  g(0, 3) = 1, g(3, 3) = -1;
  v.mixing.gains = g;
  const FreeFlightModel m(v);
  FlightTrimSpec s;
  s.pilot_start(0) = 0.15;
  const FlightTrim t = trim_free_flight(m, s);
  ASSERT_TRUE(t.converged) << t.message;
  const StateSpace full = flight_dynamics_model(m, t, stability_derivatives(m, t));
  const FlightDynamicsSubsets sub = longitudinal_lateral(full);
  EXPECT_LT(sub.coupling, 1e-3);
  ASSERT_EQ(sub.longitudinal.num_states(), 4);
  ASSERT_EQ(sub.lateral.num_states(), 5);
  EXPECT_EQ(sub.lateral.inputs()[1].name, "pedal");
  std::vector<double> both = sorted_real_parts(sub.longitudinal.A());
  const std::vector<double> lat = sorted_real_parts(sub.lateral.A());
  both.insert(both.end(), lat.begin(), lat.end());
  std::sort(both.begin(), both.end());
  const std::vector<double> all = sorted_real_parts(full.A());
  ASSERT_EQ(both.size(), all.size());
  for (size_t i = 0; i < all.size(); ++i)
    EXPECT_NEAR(both[i], all[i], 1e-3 * (1 + std::abs(all[i])));
}

TEST(FlightSubsets, SingleMainRotorCouplesAndTheErrorNamesTheEntry) {
  const FreeFlightModel m(test::test_helicopter());
  FlightTrimSpec s;
  s.pilot_start << 0.15, 0, 0, 0.1;
  const FlightTrim t = trim_free_flight(m, s);
  ASSERT_TRUE(t.converged) << t.message;
  const StateSpace full = flight_dynamics_model(m, t, stability_derivatives(m, t));
  try {
    longitudinal_lateral(full);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("couple: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not symmetric"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ase
