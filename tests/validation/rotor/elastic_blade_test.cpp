// Validation of the elastic-blade rotor (lib/rotor/elastic_blade.hpp, docs/rotor.md "Elastic
// blades"):
// - with the aerodynamics off, the rotating-frame eigenfrequencies of the linearized rotor equal
//   the rotating-beam modal frequencies of lib/structure and the published fan-plot values of the
//   uniform rotating blade (NREL/TP-500-35328, Tables 6 and 7: Wright et al. 1982 flap, RCAS
//   lag);
// - a pinned (articulated) blade that is stiff in bending behaves as the rigid hinged blade: the
//   hover flap mode has nu_beta and gamma / (16 nu_beta) (Johnson, Helicopter Theory; issue 7),
//   and with a lag hinge spring on a moving hub every eigenvalue equals the rigid rotor's.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "../../rotor/rotor_fixtures.hpp"
#include "asekit/core/linearize.hpp"
#include "asekit/rotor/rotor_model.hpp"
#include "asekit/structure/beam_file.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

std::shared_ptr<ElasticBladeSpec> spec_of(BeamModel beam, int flap, int lag) {
  auto s = std::make_shared<ElasticBladeSpec>();
  s->beam = std::make_shared<const BeamModel>(std::move(beam));
  s->flap_modes = flap;
  s->lag_modes = lag;
  s->source = "test beam";
  return s;
}

// Frequencies (rad/s) of M q'' + K q = 0, ascending.
std::vector<double> frequencies(const SecondOrderModel& so) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(0.5 * (so.K + so.K.transpose()),
                                                      0.5 * (so.M + so.M.transpose()));
  std::vector<double> f;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
    f.push_back(std::sqrt(std::max(0.0, es.eigenvalues()(i))));
  return f;
}

TEST(ElasticBlade, AeroOffFrequenciesAreTheRotatingBeamModesAndTheFanPlot) {
  const auto file =
      read_beam_file(test::source_dir() / "models/uniform_blade/uniform_blade.yaml");
  // NREL/TP-500-35328: flap (Table 6, analytical) and lag (Table 7, RCAS; EB + rotary inertia)
  // at 6 and 12 rad/s.
  struct Case {
    double omega;
    double flap[3];
    double lag[2];
  };
  for (const Case& c : {Case{6.0, {7.360, 26.809, 66.684}, {11.421, 71.069}},
                        Case{12.0, {13.170, 37.603, 79.615}, {12.219, 75.117}}}) {
    RotorParameters p;
    p.num_blades = 3;
    p.hinge_offset = 0.0;
    p.radius = file.beam.length;
    p.air_density = 0.0;  // aerodynamics off
    p.rotor_speed = c.omega;
    p.elastic = spec_of(file.beam, 3, 2);
    const RotorModel m(p);
    ASSERT_EQ(m.num_dofs(), 15);
    EXPECT_EQ(m.states()[0].name, "flap1_1");
    EXPECT_EQ(m.states()[4].name, "flap2_2");
    EXPECT_EQ(m.states()[9].name, "lag1_1");
    EXPECT_EQ(m.states()[9].blade, 1);
    EXPECT_EQ(m.states()[9].frame, Frame::rotating);
    const Vector z = Vector::Zero(m.num_dofs());
    const SecondOrderModel so =
        m.second_order_linearization(0.0, z, z, z, Vector::Zero(3), Vector::Zero(3));
    EXPECT_LT(so.Cd.norm(), 1e-9 * so.K.norm());  // no damping, no linear Coriolis (inextensible)
    const std::vector<double> f = frequencies(so);
    // lib/structure's modes at the same speed, each three times (one per blade).
    std::vector<double> ref(m.elastic_blade()->frequencies.data(),
                            m.elastic_blade()->frequencies.data() + 5);
    BeamModel b = file.beam;
    b.rotation.speed = c.omega;
    const auto bm = assemble(b);
    ModeOptions opt;
    opt.gyroscopic = false;  // symmetric problem, as make_modal_model
    const auto modes = compute_modes(bm, c.omega, opt);
    std::vector<double> expected;
    for (const auto& mode : modes.modes)
      if (mode.type == "flap" || mode.type == "lag") expected.push_back(mode.frequency);
    std::sort(ref.begin(), ref.end());
    for (size_t i = 0; i < 5; ++i) {
      EXPECT_NEAR(ref[i], expected[i], 1e-9 * expected[i]) << "mode " << i;
      for (size_t b3 = 0; b3 < 3; ++b3)
        EXPECT_NEAR(f[3 * i + b3], expected[i], 1e-9 * expected[i]) << "mode " << i;
    }
    // Published fan-plot values: flap to 4 significant digits (10 elements), lag to 0.1 %.
    const Vector& fr = m.elastic_blade()->frequencies;
    // (the third mode 2e-4 above the analytical value with 10 elements, as RCAS's 10 elements)
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(fr(i), c.flap[i], (i < 2 ? 2e-4 : 4e-4) * c.flap[i])
          << "flap " << i + 1 << " at " << c.omega;
    for (int i = 0; i < 2; ++i)
      EXPECT_NEAR(fr(3 + i), c.lag[i], 1e-3 * c.lag[i]) << "lag " << i + 1 << " at " << c.omega;
  }
}

// A blade pinned at the hinge offset, stiff in bending: its first flap and lag modes are the
// rigid flap and lag rotations about the hinge.
BeamModel stiff_pinned_blade(double length, double mass, double flap_spring,
                                        double lag_spring, double ei = 1e11) {
  BeamModel b;
  b.name = "stiff_pinned";
  b.length = length;
  b.elements = 6;
  b.active = {false, true, true, false};  // lag, flap
  b.root = Boundary::pinned;
  b.properties.mass = PropertyTable::uniform(mass);
  b.properties.ei_flap = PropertyTable::uniform(ei);
  b.properties.ei_lag = PropertyTable::uniform(ei);
  if (flap_spring > 0) b.springs.push_back({0.0, DofKind::flap_slope, flap_spring});
  if (lag_spring > 0) b.springs.push_back({0.0, DofKind::lag_slope, lag_spring});
  return b;
}

TEST(ElasticBlade, StiffPinnedBladeHasTheRigidHoverFlapFrequencyAndDamping) {
  RotorParameters rigid = test::centrally_hinged_rotor();
  rigid.flap_spring =
      0.12 * rigid.flap_inertia() * rigid.rotor_speed * rigid.rotor_speed;  // nu^2 = 1.12
  const double nu = rigid.flap_frequency_per_rev(), gamma = rigid.lock_number(),
               Om = rigid.rotor_speed;
  RotorParameters p = test::centrally_hinged_rotor();
  p.elastic = spec_of(stiff_pinned_blade(5.0, 8.0, rigid.flap_spring, 0.0), 1, 0);
  const RotorModel m(p);
  ASSERT_EQ(m.num_dofs(), 3);
  const Vector x = Vector::Zero(6), u = Vector::Zero(3), w = Vector::Zero(3);
  const StateSpace lin = linearize(m, 0.0, x, u, w);
  Eigen::EigenSolver<Matrix> es(lin.A());
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    const auto lam = es.eigenvalues()(i);
    EXPECT_NEAR(std::abs(lam) / Om, nu, 1e-6 * nu);
    EXPECT_NEAR(-lam.real() / std::abs(lam), gamma / (16.0 * nu), 1e-6 * gamma / 16.0);
  }
  // The elastic blade is softer than the rigid one by its bending flexibility, O(m Omega^2 L^4 /
  // EI): below nu and ten times closer for ten times the stiffness, so the 1e-6 above is the
  // model's, not a tolerance hiding round-off (a penalty-amplified strain round-off once made
  // the blade stiffer than rigid, by more the stiffer it was).
  auto deviation = [&](double ei) {
    RotorParameters q = test::centrally_hinged_rotor();
    q.elastic = spec_of(stiff_pinned_blade(5.0, 8.0, rigid.flap_spring, 0.0, ei), 1, 0);
    return RotorModel(q).elastic_blade()->frequencies(0) / Om - nu;
  };
  const double d9 = deviation(1e9), d10 = deviation(1e10);
  EXPECT_LT(d9, 0.0);
  EXPECT_LT(d10, 0.0);
  EXPECT_NEAR(d9 / d10, 10.0, 1.0);
  EXPECT_LT(std::abs(d9), 1e-5 * nu);
}

TEST(ElasticBlade, StiffPinnedFlapLagRotorOnAMovingHubEqualsTheRigidRotor) {
  RotorParameters rigid = test::centrally_hinged_rotor();
  rigid.hinge_offset = 0.3;
  rigid.flap_spring = 2.0e4;
  rigid.lag = true;
  rigid.lag_spring = 3.0e4;
  rigid.hub = true;
  rigid.hub_mass = 400.0;
  rigid.hub_spring_x = 1.0e6;
  rigid.hub_spring_y = 1.4e6;
  rigid.hub_damper_x = rigid.hub_damper_y = 1.0e4;
  rigid.inflow_ratio = 0.0;
  RotorParameters p = rigid;
  p.lag = false;
  p.flap_spring = p.lag_spring = 0.0;
  p.elastic = spec_of(stiff_pinned_blade(4.7, 8.0, rigid.flap_spring, rigid.lag_spring), 1, 1);
  const RotorModel mr(rigid), me(p);
  ASSERT_EQ(me.num_dofs(), mr.num_dofs());
  const Vector x = Vector::Zero(2 * mr.num_dofs()), u = Vector::Zero(3), w = Vector::Zero(3);
  auto eigenvalues = [&](const RotorModel& m) {
    Eigen::EigenSolver<Matrix> es(linearize(m, 0.0, x, u, w).A());
    return std::vector<std::complex<double>>(es.eigenvalues().data(),
                                             es.eigenvalues().data() + es.eigenvalues().size());
  };
  const auto er = eigenvalues(mr), ee = eigenvalues(me);
  for (const auto& lr : er) {  // each rigid eigenvalue has an elastic one next to it
    double best = 1e300;
    for (const auto& le : ee) best = std::min(best, std::abs(le - lr));
    EXPECT_LT(best, 1e-5 * std::abs(lr)) << lr;
  }
  // Loads (thrust, torque, hub forces and moments by force summation, root flap moments) about
  // the same equilibrium: the elastic coordinates are tip deflections, q = (R - e) (beta, zeta).
  // (Away from an equilibrium the two differ at second order: the rigid blade's exact rotation
  // against the elastic blade's linear deflection field in the hub loads.)
  const StateSpace lr = linearize(mr, 0.01, x, u, w), le = linearize(me, 0.01, x, u, w);
  Matrix Ce = le.C();
  for (int i : {0, 1, 2, 3, 4, 5, 8, 9, 10, 11, 12, 13}) Ce.col(i) *= 4.7;
  // Every elastic output (the rigid rotor has the flap coordinates beta_0/1c/1s besides) by name,
  // root lag moments and root forces included.
  for (Eigen::Index k = 0; k < Ce.rows(); ++k) {
    const std::string& name = me.outputs()[static_cast<size_t>(k)].name;
    const int kr = require_signal(mr.outputs(), name, "rigid-rotor output");
    EXPECT_LT((Ce.row(k) - lr.C().row(kr)).norm(), 1e-4 * lr.C().row(kr).norm() + 1e-6) << name;
    EXPECT_LT((le.D().row(k) - lr.D().row(kr)).norm(), 1e-4 * lr.D().norm()) << name;
  }
}

// The flap-lag Coriolis coupling of a coned blade (the foreshortening terms of elastic_blade.hpp)
// against the rigid blade's exact 2 Omega beta zeta' and 2 Omega beta beta' terms: the damping
// matrices dR/dq' at beta = 0.01, zeta = 0.005 agree to O(beta^2). Aerodynamics off.
TEST(ElasticBlade, CoriolisCouplingOfAConedBladeEqualsTheRigidBlade) {
  RotorParameters rigid = test::centrally_hinged_rotor();
  rigid.num_blades = 1;
  rigid.air_density = 0.0;
  rigid.hinge_offset = 0.3;
  rigid.flap_spring = 2.0e4;
  rigid.lag = true;
  rigid.lag_spring = 3.0e4;
  RotorParameters p = rigid;
  p.lag = false;
  p.flap_spring = p.lag_spring = 0.0;
  const double L = 4.7;
  p.elastic = spec_of(stiff_pinned_blade(L, 8.0, rigid.flap_spring, rigid.lag_spring), 1, 1);
  const RotorModel mr(rigid), me(p);
  Vector qr(2), qe(2);
  qr << 0.01, 0.005;
  qe = L * qr;
  const Vector z = Vector::Zero(2), u = Vector::Zero(3), w = Vector::Zero(3);
  const Matrix Cr = mr.second_order_linearization(0.0, qr, z, z, u, w).Cd;
  const Matrix Ce = me.second_order_linearization(0.0, qe, z, z, u, w).Cd * (L * L);
  const double coupling = 2.0 * rigid.flap_inertia() * rigid.rotor_speed * 0.01;  // 2 I Omega beta
  EXPECT_GT(std::abs(Cr(1, 0)), 0.9 * coupling);
  EXPECT_LT((Ce - Cr).norm(), 1e-3 * Cr.norm()) << "rigid\n" << Cr << "\nelastic\n" << Ce;
}

}  // namespace
}  // namespace ase
