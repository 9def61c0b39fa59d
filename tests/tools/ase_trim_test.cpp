// ase-trim with Pitt-Peters inflow: the report's mean inflow is the total (non-induced part plus
// the mean lambda_0 state) and the inflow states have their harmonics. In hover the non-induced
// part is 0, so the total is the mean lambda_0, and the axisymmetric orbit has no lambda_1c and
// no 1/rev content in lambda_0 (the momentum value itself is checked in
// tests/validation/rotor/pitt_peters_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace ase {
namespace {

TEST(AseTrim, PittPetersReportsTotalInflowAndInflowHarmonics) {
  const auto dir = test::temp_dir();
  const auto model = dir / "hover_pitt_peters.yaml";
  {
    std::ofstream f(model);
    f << "kind: rotor\nrotor:\n  num_blades: 3\n  radius: 5\n  blade_mass_per_length: 8\n"
         "  chord: 0.35\noperating_point:\n  rotor_speed: 40\n  inflow: pitt_peters\n"
         "controls:\n  theta0: 0.12\ntrim:\n  steps_per_rev: 72\n  tolerance: 1e-11\n";
  }
  const auto r = test::run_tool("ase-trim", "--format json " + model.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["converged"].get<bool>());
  ASSERT_TRUE(j["harmonics"].contains("lambda_0"));
  ASSERT_TRUE(j["harmonics"].contains("lambda_1c"));
  ASSERT_TRUE(j["harmonics"].contains("lambda_1s"));
  const double lambda0 = j["harmonics"]["lambda_0"]["mean"].get<double>();
  EXPECT_GT(lambda0, 0.0);
  EXPECT_NEAR(j["inflow_ratio"].get<double>(), lambda0, 1e-12);  // hover, no climb: lambda_f = 0
  EXPECT_NEAR(j["harmonics"]["lambda_1c"]["mean"].get<double>(), 0.0, 1e-9);  // axisymmetric
  EXPECT_NEAR(j["harmonics"]["lambda_0"]["1c"].get<double>(), 0.0, 1e-10);
  EXPECT_NEAR(j["harmonics"]["lambda_0"]["1s"].get<double>(), 0.0, 1e-10);
}

// A propulsive trim from a model file: the shaft angle is a trim variable beside the controls,
// with Pitt-Peters inflow (whose non-induced part mu tan(alpha_s) makes the shaft angle act on
// the orbit itself, not only on the wind-axis outputs).
TEST(AseTrim, ShaftAngleIsATrimVariableOfAModelFile) {
  const auto dir = test::temp_dir();
  const auto model = dir / "propulsive.yaml";
  {
    std::ofstream f(model);
    f << "kind: rotor\nrotor:\n  num_blades: 4\n  radius: 5\n  blade_mass_per_length: 8\n"
         "  chord: 0.35\n  profile_drag: 0.008\noperating_point:\n  rotor_speed: 40\n"
         "  advance_ratio: 0.2\n  inflow: pitt_peters\ncontrols:\n  theta0: 0.12\n"
         "trim:\n  variables: [theta0, theta1c, theta1s, shaft_angle]\n"
         "  targets: {lift: 23000, propulsive_force: 1200, beta_1c: 0, beta_1s: 0}\n"
         "  steps_per_rev: 72\n  tolerance: 1e-10\n";
  }
  const auto r = test::run_tool("ase-trim", "--format json " + model.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["converged"].get<bool>()) << r.out;
  ASSERT_TRUE(j["trim_variables"].contains("shaft_angle"));
  const double alpha = j["trim_variables"]["shaft_angle"].get<double>();
  EXPECT_EQ(j["shaft_angle"].get<double>(), alpha);
  // Tilted forward, near the force tilt atan(D / W) with the tip-path plane normal to the shaft.
  EXPECT_NEAR(alpha, std::atan(1200.0 / 23000.0), 0.2 * std::atan(1200.0 / 23000.0));
  for (const auto& [name, v] : j["targets"].items())
    EXPECT_NEAR(v["residual"].get<double>(), 0.0, 1e-6 * std::max(1.0, v["target"].get<double>()))
        << name;

  // The linearized model carries the trimmed shaft angle in its operating point.
  const auto lin = dir / "propulsive.json";
  const auto l =
      test::run_tool("ase-linearize", model.string() + " --azimuths 12 -o " + lin.string());
  ASSERT_EQ(l.exit_code, 0) << l.err;
  EXPECT_NE(test::read_text(lin).find("shaft_angle"), std::string::npos);
}

TEST(AseTrim, TrimVariablesMustBeInputsOrTheShaftAngle) {
  const auto dir = test::temp_dir();
  const auto model = dir / "bad_variable.yaml";
  {
    std::ofstream f(model);
    f << "kind: rotor\noperating_point:\n  rotor_speed: 40\n"
         "trim:\n  variables: [theta0, shaft_tilt]\n  targets: {CT: 0.005, lift: 0}\n";
  }
  const auto r = test::run_tool("ase-trim", model.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("trim/variables/1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("found 'shaft_tilt'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the parameter shaft_angle"), std::string::npos) << r.err;

  const auto turbine = dir / "turbine_shaft_angle.yaml";
  {
    std::ofstream f(turbine);
    f << "kind: rotor\noperating_point:\n  rotor_speed: 1.2\n  wind_speed: 11\n"
         "trim:\n  variables: [shaft_angle]\n  targets: {torque: -1e5}\n";
  }
  const auto t = test::run_tool("ase-trim", turbine.string());
  EXPECT_NE(t.exit_code, 0);
  EXPECT_NE(t.err.find("helicopter-rotor trim variable"), std::string::npos) << t.err;
}

}  // namespace
}  // namespace ase
