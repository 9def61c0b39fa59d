#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "../validation/periodic/isotropic_rotor.hpp"
#include "asekit/periodic/campbell.hpp"
#include "asekit/periodic/mbc.hpp"
#include "asekit/periodic/mode_table.hpp"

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
  EXPECT_EQ(rows[0].dominant_dofs, "x.collective 100%");
  EXPECT_NEAR(rows[1].eigenvalue.imag(), 2.0, 1e-12);
  EXPECT_EQ(rows[1].dominant_dofs, "x.cyclic1 progressive 100%");
  const ResultTable t = mode_table(rows);
  std::string names;
  for (const auto& c : t.columns) names += (names.empty() ? "" : ",") + c.name;
  EXPECT_EQ(names, "mode,freq_hz,damping,method,dominant_dofs,real,imag");
  ASSERT_EQ(t.rows.size(), rows.size());
  EXPECT_EQ(std::get<std::string>(t.rows[1][t.column("dominant_dofs")]),
            "x.cyclic1 progressive 100%");
  EXPECT_EQ(std::get<double>(t.rows[1][t.column("imag")]), rows[1].eigenvalue.imag());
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
  const ResultTable t = campbell_table(rows, "rotor_speed", "rad/s");
  std::string names;
  for (const auto& c : t.columns) names += (names.empty() ? "" : ",") + c.name;
  EXPECT_EQ(names, "track,rotor_speed,method,freq_hz,damping,mac,low_confidence,dominant_dofs,real,imag");
  EXPECT_EQ(t.columns[1].unit, "rad/s");
  ASSERT_EQ(t.rows.size(), rows.size());
  bool regressive = false;
  for (const auto& row : t.rows) {
    regressive |= std::get<std::string>(row[t.column("dominant_dofs")]).find("regressive") != std::string::npos;
    EXPECT_FALSE(std::get<bool>(row[t.column("low_confidence")]));
  }
  EXPECT_TRUE(regressive);
}

// The DOF names of a dominant_dofs text ("hub x 45%; lag.cyclic1 regressive 11%"), shares dropped.
std::set<std::string> dof_names(const std::string& text) {
  std::set<std::string> out;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find("; ", start);
    if (end == std::string::npos) end = text.size();
    const std::string entry = text.substr(start, end - start);
    out.insert(entry.substr(0, entry.rfind(' ')));
    start = end + 2;
  }
  return out;
}

// Issue 6, Campbell: the Floquet rows must land on the tracks of the MBC + average rows of the
// same modes. Isotropic rotor with 4 blades on an isotropic support (Johnson, Helicopter
// Theory, ch. 8): the MBC model is time invariant, so its Floquet exponents equal the averaged
// eigenvalues exactly, and the collective and differential lag modes share one eigenvalue (a
// repeated eigenvalue whose two Floquet modes must take its two tracks, not one).
TEST(Campbell, FloquetRowsLandOnTheTracksOfTheirAveragedModes) {
  std::vector<CampbellPoint> points;
  for (double om : {2.5, 3.0, 3.5}) {
    test::RotorParameters p;
    p.blades = 4;
    p.omega = om;
    points.push_back({om, test::isotropic_rotor_periodic(p, 8), "omega " + std::to_string(om)});
  }
  CampbellOptions o;
  o.floquet = true;
  o.floquet_options.transition.steps = 72;
  const auto rows = campbell(points, o);
  int floquet_rows = 0;
  for (size_t pi = 0; pi < points.size(); ++pi) {
    std::multiset<int> floquet_tracks, average_tracks;
    for (const auto& r : rows) {
      if (r.point != static_cast<int>(pi)) continue;
      (r.method == "floquet-mbc" ? floquet_tracks : average_tracks).insert(r.track);
    }
    // One Floquet row per averaged row, track for track (the repeated eigenvalue included).
    EXPECT_EQ(floquet_tracks, average_tracks) << "point " << pi;
  }
  bool repeated = false;
  for (const auto& f : rows) {
    if (f.method != "floquet-mbc") continue;
    ++floquet_rows;
    const CampbellRow* mate = nullptr;
    int same_eigenvalue = 0;
    for (const auto& a : rows) {
      if (a.method != "mbc-average" || a.point != f.point) continue;
      if (a.track == f.track) mate = &a;
      if (std::abs(a.eigenvalue - f.eigenvalue) < 1e-8 * std::abs(f.eigenvalue)) ++same_eigenvalue;
    }
    ASSERT_NE(mate, nullptr) << f.dominant_dofs;
    EXPECT_LT(std::abs(mate->eigenvalue - f.eigenvalue), 1e-8 * std::abs(f.eigenvalue)) << f.dominant_dofs;
    EXPECT_GT(f.mac, 0.999) << f.dominant_dofs;
    EXPECT_FALSE(f.low_confidence) << f.dominant_dofs;
    // Same DOFs on both rows (collective to collective, differential to differential).
    EXPECT_EQ(dof_names(f.dominant_dofs), dof_names(mate->dominant_dofs)) << f.dominant_dofs << " vs " << mate->dominant_dofs;
    repeated = repeated || same_eigenvalue > 1;
  }
  EXPECT_EQ(floquet_rows, 3 * 6);  // 12 states in 6 complex pairs at each point
  EXPECT_TRUE(repeated) << "the case should hold a repeated eigenvalue";
}

// A soft in-plane (lag) rotor, omega_r < Omega: the regressive lag mode whirls forward at
// Omega - omega_r and is named regressive from the rotor speed, the progressive one at
// Omega + omega_r (mode_table.hpp).
TEST(ModeTable, SoftInPlaneRegressiveLagWhirlsForwardButIsRegressive) {
  SignalList xs;
  for (int k : {0, 1})
    for (int b = 1; b <= 3; ++b) {
      Signal s{"lag of blade " + std::to_string(b) + (k ? " rate" : ""), "", "", Frame::rotating, b, 2,
               k ? StateKind::rate : StateKind::displacement};
      xs.push_back(s);
    }
  const double wr = 0.4, Om = 1.0;  // undamped blades z'' + wr^2 z = 0
  Matrix A = Matrix::Zero(6, 6);
  A.topRightCorner(3, 3).setIdentity();
  A.bottomLeftCorner(3, 3) = -wr * wr * Matrix::Identity(3, 3);
  OperatingPoint op;
  op.set("rotor_speed", Om, "rad/s");
  const StateSpace r = StateSpace::without_disturbances(A, Matrix::Zero(6, 0), Matrix::Zero(0, 6),
                                                        Matrix::Zero(0, 0), xs, {}, {}, op);
  const auto rows = eigen_modes(mbc(r, 0.0, Om), "mbc-eigen");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_NEAR(rows[0].eigenvalue.imag(), wr, 1e-12);
  EXPECT_EQ(rows[0].dominant_dofs, "lag.collective 100%");
  EXPECT_NEAR(rows[1].eigenvalue.imag(), Om - wr, 1e-12);
  EXPECT_EQ(rows[1].dominant_dofs, "lag.cyclic1 regressive 100%");
  EXPECT_NEAR(rows[2].eigenvalue.imag(), Om + wr, 1e-12);
  EXPECT_EQ(rows[2].dominant_dofs, "lag.cyclic1 progressive 100%");
}

}  // namespace
}  // namespace ase
