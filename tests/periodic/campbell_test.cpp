#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "../validation/periodic/isotropic_rotor.hpp"
#include "periodic/campbell.hpp"
#include "periodic/mbc.hpp"
#include "periodic/mode_table.hpp"

namespace ase {
namespace {

// Independent first-order blades in MBC: the cyclic pair at -a +- j Omega whirls forward with the
// rotor (a pattern fixed to the blades seen from the fixed frame).
TEST(ModeTable, CyclicPairIsProgressiveForStaticBladePattern) {
  SignalList xs;
  for (int b = 1; b <= 3; ++b) xs.push_back({"x of blade " + std::to_string(b), "", "", Frame::rotating, b, 1, StateKind::none});
  const StateSpace r = StateSpace::without_disturbances(-0.5 * Matrix::Identity(3, 3), Matrix::Zero(3, 0),
                                                        Matrix::Zero(0, 3), Matrix::Zero(0, 0), xs);
  const auto rows = eigen_modes(mbc(r, 0.0, 2.0), "mbc-eigen");
  ASSERT_EQ(rows.size(), 2u);  // the real collective and one row for the pair
  EXPECT_EQ(rows[0].dominant_dofs, "x, collective 100%");
  EXPECT_NEAR(rows[1].eigenvalue.imag(), 2.0, 1e-12);
  EXPECT_EQ(rows[1].dominant_dofs, "x, cyclic progressive 100%");
  const std::string csv = mode_table_csv(rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "mode,freq_hz,damping,method,dominant_dofs,real,imag");
}

TEST(Campbell, TracksIsotropicRotorModesAcrossRotorSpeeds) {
  std::vector<CampbellPoint> points;
  for (double om : {1.0, 1.2, 1.4, 1.6}) {
    test::RotorParameters p;
    p.omega = om;
    points.push_back({om, test::isotropic_rotor_periodic(p, 6), "omega " + std::to_string(om)});
  }
  CampbellOptions o;
  const auto rows = campbell(points, o);
  std::set<int> tracks;
  for (const auto& r : rows) tracks.insert(r.track);
  // Every point has the same modes (5 rows: 10 states in complex pairs); small steps in
  // rotor speed keep every mode on its track.
  EXPECT_EQ(rows.size(), 4u * 5u);
  EXPECT_EQ(tracks.size(), 5u);
  for (const auto& r : rows) {
    EXPECT_GT(r.mac, 0.9) << r.dominant_dofs << " at " << r.value;
    EXPECT_FALSE(r.low_confidence) << r.dominant_dofs << " at " << r.value;
  }
  const std::string csv = campbell_csv(rows, "rotor_speed");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "track,rotor_speed,method,freq_hz,damping,mac,low_confidence,dominant_dofs,real,imag");
  EXPECT_NE(csv.find("regressive"), std::string::npos);
}

}  // namespace
}  // namespace ase
