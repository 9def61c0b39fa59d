// Elastic blades (lib/rotor/elastic_blade.hpp): exact AutoDiff Jacobians against central
// differences (issue 7: 1e-6 relative) through every term (modal structure, foreshortening
// Coriolis forces, hub coupling, deflected-section aerodynamics, Pitt-Peters forcing, root
// loads), the mass integrals against closed forms, and the model-file errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "asekit/core/error.hpp"
#include "asekit/core/linearize.hpp"
#include "asekit/rotor/rotor_file.hpp"
#include "asekit/rotor/rotor_model.hpp"
#include "rotor_fixtures.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

BeamModel hingeless_blade(double length) {
  BeamModel b;
  b.name = "hingeless";
  b.length = length;
  b.elements = 6;
  b.active = {false, true, true, true};
  b.pitch = 0.15;  // section axes pitched: flap and lag modes couple
  b.properties.mass = {{0.0, 1.0}, {14.0, 9.0}};
  b.properties.ei_flap = PropertyTable::uniform(3.0e5);
  b.properties.ei_lag = PropertyTable::uniform(2.0e6);
  b.properties.gj = PropertyTable::uniform(1.0e5);
  b.properties.mass_radius_y = PropertyTable::uniform(0.08);
  b.modal_damping = {0.01, 0.02};
  return b;
}

// The forward-flight rotor on the anisotropic hub with hingeless elastic blades from e = 0.4 m.
RotorParameters elastic_forward_flight(bool pitt_peters) {
  RotorParameters p = test::on_anisotropic_hub(test::forward_flight_rotor());
  p.hinge_offset = 0.4;
  p.inflow_ratio = pitt_peters ? 0.01 : 0.04;
  p.dynamic_inflow = pitt_peters;
  auto s = std::make_shared<ElasticBladeSpec>();
  s->beam = std::make_shared<const BeamModel>(hingeless_blade(5.6));
  s->flap_modes = 2;
  s->lag_modes = 1;
  s->source = "hingeless";
  p.elastic = s;
  return p;
}

TEST(ElasticBladeRotor, AutoDiffAndFiniteDifferenceJacobiansAgree) {
  for (bool pp : {false, true}) {
    const RotorModel m(elastic_forward_flight(pp));
    ASSERT_EQ(m.num_dofs(), 4 * 3 + 2);
    const int nx = m.num_states();
    Vector x(nx);
    for (int i = 0; i < nx; ++i) x(i) = 0.03 * std::sin(1.3 * i + 0.4);
    if (pp) x.tail(3) << 0.05, 0.01, -0.005;
    Vector u(3), w(3);
    u << 0.12, 0.02, -0.03;
    w << 1.0, -0.5, 2.0;
    Jacobians ad;
    ASSERT_TRUE(m.exact_jacobians(0.037, x, u, w, &ad));
    const Jacobians fd = finite_difference_jacobians(m, 0.037, x, u, w);
    test::expect_jacobians_agree(ad, fd, 1e-6, "pitt_peters " + std::to_string(pp));
  }
}

// The mass integrals of a linearly varying mass m(s) = m0 + (m1 - m0) s / L.
TEST(ElasticBladeRotor, MassIntegralsEqualClosedForms) {
  const RotorModel m(elastic_forward_flight(false));
  const ElasticBlade& eb = *m.elastic_blade();
  const double L = 5.6, m0 = 14.0, m1 = 9.0;
  EXPECT_NEAR(eb.mass, L * (m0 + m1) / 2.0, 1e-12 * eb.mass);
  EXPECT_NEAR(eb.first_moment, L * L * (m0 / 6.0 + m1 / 3.0), 1e-12 * eb.first_moment);
  EXPECT_EQ(eb.names[2], "lag1");
  // Lag modes point backward (negative e_t at the tip); flap modes up.
  EXPECT_GT(eb.station_shapes.back()(2, 0), 0.0);
  EXPECT_LT(eb.station_shapes.back()(1, 2), 0.0);
}

void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream f(p);
  f << text;
}

std::string error_of(const std::filesystem::path& file) {
  try {
    read_rotor_spec(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ElasticBladeRotor, ModelFileErrorsNameTheKey) {
  const auto dir = test::temp_dir();
  write(dir / "blade.yaml",
        "structure:\n  name: b\n  length: 4.5\n  elements: 4\n  active: [lag, flap]\n  root: "
        "clamped\n"
        "  properties: {mass: 9, ei_flap: 2.0e5, ei_lag: 2.0e6}\n");
  const std::string head = "kind: rotor\nrotor:\n  num_blades: 3\n  hinge_offset: 0.5\n";
  write(dir / "ok.yaml",
        head + "  blades: {elastic: {beam: blade.yaml, flap_modes: 2, lag_modes: 1}}\n");
  const RotorSpec ok = read_rotor_spec(dir / "ok.yaml");
  EXPECT_DOUBLE_EQ(ok.rotor.radius, 5.0);  // hinge offset + beam length
  ASSERT_TRUE(ok.rotor.elastic);
  EXPECT_EQ(ok.rotor.elastic->flap_modes, 2);

  write(dir / "radius.yaml", head + "  radius: 6\n  blades: {elastic: {beam: blade.yaml}}\n");
  EXPECT_NE(error_of(dir / "radius.yaml")
                .find("rotor/radius': found 6 m, expected hinge_offset + beam length = 5 m"),
            std::string::npos)
      << error_of(dir / "radius.yaml");
  write(dir / "rigid.yaml", head + "  flap_spring: 100\n  blades: {elastic: {beam: blade.yaml}}\n");
  EXPECT_NE(error_of(dir / "rigid.yaml").find("rotor/flap_spring': a rigid-blade setting"),
            std::string::npos)
      << error_of(dir / "rigid.yaml");
  write(dir / "missing.yaml", head + "  blades: {elastic: {beam: nothere.yaml}}\n");
  EXPECT_NE(error_of(dir / "missing.yaml").find("nothere.yaml' not found"), std::string::npos);
  write(dir / "key.yaml", head + "  blades: {elastic: {beam: blade.yaml, torsion_modes: 1}}\n");
  EXPECT_NE(error_of(dir / "key.yaml")
                .find("key.yaml:5:40: key '/rotor/blades/elastic/torsion_modes': found an "
                      "unknown key, expected one of beam, flap_modes or lag_modes"),
            std::string::npos)
      << error_of(dir / "key.yaml");
  write(dir / "count.yaml", head + "  blades: {elastic: {beam: blade.yaml, flap_modes: -1}}\n");
  EXPECT_NE(error_of(dir / "count.yaml").find("flap_modes': found -1, expected >= 0"),
            std::string::npos);
  write(dir / "none.yaml", head + "  blades: {elastic: {beam: blade.yaml, flap_modes: 0}}\n");
  EXPECT_NE(error_of(dir / "none.yaml").find("expected flap_modes + lag_modes >= 1"),
            std::string::npos);
  write(dir / "many.yaml", head + "  blades: {elastic: {beam: blade.yaml, lag_modes: 9}}\n");
  EXPECT_NE(error_of(dir / "many.yaml").find("lag modes found, 9 asked for (lag_modes)"),
            std::string::npos)
      << error_of(dir / "many.yaml");
}

// A misspelled key anywhere in a rotor file is an error naming the file, line, column and key
// and listing the allowed keys (io/document.hpp message format).
TEST(RotorFile, MisspelledKeyNamesFileLineKeyAndAllowedKeys) {
  const auto dir = test::temp_dir();
  write(dir / "typo.yaml",
        "kind: rotor\nrotor:\n  num_blades: 3\n  radius: 5\n  hinge_ofset: 0.5\n");
  std::string e = error_of(dir / "typo.yaml");
  EXPECT_NE(e.find("typo.yaml:5:3: key '/rotor/hinge_ofset': found an unknown key, expected one "
                   "of num_blades"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("hinge_offset"), std::string::npos) << e;
  write(dir / "top.yaml",
        "kind: rotor\nrotor:\n  num_blades: 3\n  radius: 5\noperating_pont: {}\n");
  e = error_of(dir / "top.yaml");
  EXPECT_NE(e.find("top.yaml:5:1: key '/operating_pont': found an unknown key, expected one of"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("operating_point"), std::string::npos) << e;
  write(dir / "kind.yaml", "kind: structure\nrotor:\n  num_blades: 3\n");
  e = error_of(dir / "kind.yaml");
  EXPECT_NE(e.find("kind.yaml:1:7: key '/kind': found 'structure', expected rotor"),
            std::string::npos)
      << e;
}

TEST(ElasticBladeRotor, ShaftTiltAndRotorSpeedDofsAreRefused) {
  // The elastic blade loads assume a constant rotor speed about a fixed shaft.
  RotorParameters tilt = elastic_forward_flight(false);
  tilt.shaft_tilt = true;
  tilt.body_inertia_roll = tilt.body_inertia_pitch = 500.0;
  RotorParameters speed = elastic_forward_flight(false);
  speed.rotor_speed_dof = true;
  speed.hub_inertia = 50.0;
  for (const RotorParameters& p : {tilt, speed}) {
    try {
      const RotorModel m(p);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(
          std::string(e.what()).find("elastic blades with shaft pitch/roll or the rotor-speed DOF"),
          std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace ase
