// Assembly of beams, rigid bodies and joints (structure/assembly.hpp): symmetric matrices, six
// rigid-body modes of a free-free assembly, a placed cantilever against the beam alone, and the
// drivetrain of the RCAS verification report (NREL/TP-500-35328, Table 15) against its closed form.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "asekit/core/error.hpp"
#include "asekit/structure/assembly.hpp"
#include "asekit/structure/modal_analysis.hpp"

namespace ase {
namespace {

using ::testing::HasSubstr;

BeamModel uniform_beam(double length, int elements) {
  BeamModel b;
  b.length = length;
  b.elements = elements;
  auto& p = b.properties;
  p.mass = PropertyTable::uniform(100.0);
  p.ei_flap = PropertyTable::uniform(1e8);
  p.ei_lag = PropertyTable::uniform(4e8);
  p.gj = PropertyTable::uniform(1e7);
  p.ea = PropertyTable::uniform(1e10);
  p.mass_radius_y = PropertyTable::uniform(0.2);
  p.mass_radius_z = PropertyTable::uniform(0.1);
  b.axial_order = 1;
  b.torsion_order = 1;
  return b;
}

// A tilted frame: beam x along (1, 1, 1)/sqrt(3).
Eigen::Matrix3d tilted_axes() {
  const Eigen::Vector3d x = Eigen::Vector3d(1, 1, 1).normalized();
  const Eigen::Vector3d y = x.unitOrthogonal();
  Eigen::Matrix3d A;
  A << x, y, x.cross(y);
  return A;
}

TEST(Assembly, FreeFreeBeamWithBodyHasSixRigidBodyModesAndSymmetricMatrices) {
  Assembly a;
  PlacedBeam pb{"beam", uniform_beam(20.0, 8), Eigen::Vector3d(1, 2, 3), tilted_axes(), {}, {}};
  a.beams.push_back(pb);
  RigidBody tip{"tip", 500.0, pb.origin + 20.0 * pb.axes.col(0) + Eigen::Vector3d(0.3, 0, 0.5),
                Eigen::Vector3d(40, 60, 80).asDiagonal()};
  a.bodies.push_back(tip);
  a.joints.push_back({"weld", JointKind::rigid, "beam", "tip", pb.origin + 20.0 * pb.axes.col(0),
                      Eigen::Vector3d::UnitX(), 0, 0, false});
  const AssembledStructure s = assemble(a);
  EXPECT_LT((s.M_full - s.M_full.transpose()).norm(), 1e-12 * s.M_full.norm());
  EXPECT_LT((s.K_full - s.K_full.transpose()).norm(), 1e-12 * s.K_full.norm());
  EXPECT_EQ(s.T.cols(), s.T.rows() - 6);  // the weld removes the body's six DOFs
  const auto modes = assembly_modes(s, 8);
  for (int i = 0; i < 6; ++i) EXPECT_LT(modes[static_cast<std::size_t>(i)].frequency, 1e-4) << i;
  EXPECT_GT(modes[6].frequency, 1.0);
  // A rigid translation d of everything: mass 2000 kg + 500 kg, no strain, root moves by d.
  Vector q = Vector::Zero(static_cast<Eigen::Index>(s.full_names.size()));
  const Eigen::Vector3d d(0.3, -0.5, 0.8);
  const Eigen::Vector3d loc = pb.axes.transpose() * d;
  const BeamMatrices& bm = s.beams[0];
  const int beam = s.components[1].first, body = s.components[0].first;
  for (int i = 0; i < bm.size(); ++i) {
    const auto k = bm.dofs[static_cast<std::size_t>(i)].kind;
    if (k == DofKind::axial) q(beam + i) = loc.x();
    if (k == DofKind::lag) q(beam + i) = loc.y();
    if (k == DofKind::flap) q(beam + i) = loc.z();
  }
  q.segment(body, 3) = d;
  const Matrix Jb = s.point_motion("beam", pb.origin);
  EXPECT_NEAR(q.dot(s.M_full * q), 2500.0 * d.squaredNorm(), 1e-9 * 2500.0);
  EXPECT_LT((s.K_full * q).norm(), 1e-6);
  EXPECT_NEAR((Jb * q).head(3).norm(), d.norm(), 1e-12);
}

TEST(Assembly, PlacedCantileverMatchesTheBeamAlone) {
  const BeamModel b = uniform_beam(30.0, 10);
  ModeOptions o;
  o.count = 8;
  o.gyroscopic = false;
  const BeamModalResult ref = compute_modes(assemble(b), 0.0, o);
  Assembly a;
  a.beams.push_back({"tower", b, Eigen::Vector3d(5, -4, 2), tilted_axes(), {}, {}});
  a.joints.push_back({"base", JointKind::rigid, "ground", "tower", Eigen::Vector3d(5, -4, 2),
                      Eigen::Vector3d::UnitX(), 0, 0, false});
  const auto modes = assembly_modes(assemble(a), 8);
  for (int i = 0; i < 8; ++i)
    EXPECT_NEAR(modes[static_cast<std::size_t>(i)].frequency /
                    ref.modes[static_cast<std::size_t>(i)].frequency,
                1.0, 1e-9)
        << i;
}

// NREL/TP-500-35328, Table 15: hub inertia 2.0e11 kg m^2 on a low-speed shaft whose flexible 0.1 m
// (GJ 7.0e8) gives 7.0e9 N m/rad, kinematic gearbox 87.965, high-speed shaft GJ 3.62e6 over
// 1.0 m, generator 1.0e3 kg m^2. With the generator end held, the report's 0.0266 Hz.
struct Drivetrain {
  double J = 2.0e11, k_lss = 7.0e8 / 0.1, N = 87.965, k_hss = 3.62e6 / 1.0, Jg = 1.0e3;
  Assembly build(bool brake) const {
    Assembly a;
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
    a.bodies.push_back(
        {"hub", 1e4, Eigen::Vector3d(-3.3, 0, 0), Eigen::Vector3d(J, 0, 0).asDiagonal()});
    a.bodies.push_back({"gear_in", 0.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()});
    a.bodies.push_back({"gear_out", 0.0, Eigen::Vector3d(0.5, 0, 0), Eigen::Matrix3d::Zero()});
    a.bodies.push_back(
        {"generator", 50.0, Eigen::Vector3d(1.5, 0, 0), Eigen::Vector3d(Jg, 0, 0).asDiagonal()});
    a.joints.push_back({"lss", JointKind::revolute, "gear_in", "hub", Eigen::Vector3d::Zero(), x,
                        k_lss, 0, false});
    a.joints.push_back({"bearing_in", JointKind::revolute, "ground", "gear_in",
                        Eigen::Vector3d::Zero(), x, 0, 0, false});
    a.joints.push_back({"bearing_out", JointKind::revolute, "ground", "gear_out",
                        Eigen::Vector3d(0.5, 0, 0), x, 0, 0, false});
    a.joints.push_back({"hss", JointKind::revolute, "gear_out", "generator",
                        Eigen::Vector3d(1.5, 0, 0), x, k_hss, 0, false});
    a.joints.push_back({"brake", JointKind::revolute, "ground", "generator",
                        Eigen::Vector3d(1.5, 0, 0), x, 0, 0, brake});
    a.gears.push_back({"gearbox", "bearing_in", "bearing_out", N});
    return a;
  }
  double k_eq() const { return 1.0 / (1.0 / k_lss + 1.0 / (k_hss * N * N)); }
};

TEST(Assembly, DrivetrainOfRcasTable15MatchesTheClosedForm) {
  const Drivetrain d;
  const double two_pi = 2.0 * std::numbers::pi;
  // Brake on: one torsion mode of the hub on the series springs, 0.02663 Hz (NREL/TP-500-35328
  // gives 0.0266 Hz).
  const auto locked = assembly_modes(assemble(d.build(true)), 4);
  ASSERT_EQ(locked.size(), 1u);
  EXPECT_NEAR(locked[0].frequency / std::sqrt(d.k_eq() / d.J), 1.0, 1e-8);
  EXPECT_NEAR(locked[0].frequency / two_pi, 0.0266, 0.00005);
  // Brake off: a free rotation and the two-inertia mode with the generator reflected N^2 Jg.
  const auto free = assembly_modes(assemble(d.build(false)), 4);
  ASSERT_EQ(free.size(), 2u);
  EXPECT_LT(free[0].frequency, 1e-6);
  const double w = std::sqrt(d.k_eq() * (1.0 / d.J + 1.0 / (d.N * d.N * d.Jg)));
  EXPECT_NEAR(free[1].frequency / w, 1.0, 1e-8);
  // Reverse gearing gives the same frequencies.
  Assembly rev = d.build(false);
  rev.gears[0].ratio = -d.N;
  EXPECT_NEAR(assembly_modes(assemble(rev), 4)[1].frequency / w, 1.0, 1e-8);
}

TEST(Assembly, BadInputNamesTheItem) {
  const Drivetrain d;
  Assembly a = d.build(true);
  a.gears[0].ratio = 0;
  EXPECT_THAT([&] { assemble(a); }, ::testing::ThrowsMessage<InputError>(HasSubstr("ratio 0")));
  a = d.build(true);
  a.gears[0].input = "lss_typo";
  EXPECT_THAT([&] { assemble(a); }, ::testing::ThrowsMessage<InputError>(HasSubstr("'lss_typo'")));
  Assembly b;
  b.beams.push_back({"tower",
                     uniform_beam(30.0, 10),
                     Eigen::Vector3d::Zero(),
                     Eigen::Matrix3d::Identity(),
                     {},
                     {}});
  b.joints.push_back({"base", JointKind::rigid, "ground", "tower", Eigen::Vector3d(1.0, 0, 0),
                      Eigen::Vector3d::UnitX(), 0, 0, false});
  EXPECT_THAT([&] { assemble(b); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("not a node of beam 'tower'")));
  b.joints[0].at = Eigen::Vector3d::Zero();
  b.joints[0].child = "towr";
  EXPECT_THAT([&] { assemble(b); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("unknown component 'towr'")));
}

}  // namespace
}  // namespace ase
