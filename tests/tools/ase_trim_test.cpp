// ase-trim with Pitt-Peters inflow: the report's mean inflow is the total (non-induced part plus
// the mean lambda_0 state) and the inflow states have their harmonics. In hover the non-induced
// part is 0, so the total is the mean lambda_0, and the axisymmetric orbit has no lambda_1c and
// no 1/rev content in lambda_0 (the momentum value itself is checked in
// tests/validation/rotor/pitt_peters_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/result_json.hpp"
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
  ASSERT_EQ(j["metadata"]["converged"], "true");
  const auto& h0 = test::table_row(j, "harmonics", "state", "lambda_0");
  const auto& h1c = test::table_row(j, "harmonics", "state", "lambda_1c");
  (void)test::table_row(j, "harmonics", "state", "lambda_1s");
  const double lambda0 = h0["mean"].get<double>();
  EXPECT_GT(lambda0, 0.0);
  EXPECT_NEAR(test::table_row(j, "summary", "quantity", "inflow_ratio")["value"].get<double>(),
              lambda0, 1e-12);  // hover, no climb: lambda_f = 0
  EXPECT_NEAR(h1c["mean"].get<double>(), 0.0, 1e-9);  // axisymmetric
  EXPECT_NEAR(h0["cos1"].get<double>(), 0.0, 1e-10);
  EXPECT_NEAR(h0["sin1"].get<double>(), 0.0, 1e-10);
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
  ASSERT_EQ(j["metadata"]["converged"], "true") << r.out;
  const double alpha =
      test::table_row(j, "trim_variables", "variable", "shaft_angle")["value"].get<double>();
  EXPECT_EQ(test::table_row(j, "summary", "quantity", "shaft_angle")["value"].get<double>(), alpha);
  // Tilted forward, near the force tilt atan(D / W) with the tip-path plane normal to the shaft.
  EXPECT_NEAR(alpha, std::atan(1200.0 / 23000.0), 0.2 * std::atan(1200.0 / 23000.0));
  for (const auto& v : test::table_rows(j, "targets"))
    EXPECT_NEAR(v["residual"].get<double>(), 0.0, 1e-6 * std::max(1.0, v["target"].get<double>()))
        << v["output"];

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
