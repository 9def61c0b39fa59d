// ase-trim and ase-linearize on the bundled free-flight helicopter (kind: free_flight,
// docs/free-flight.md): the hover trim report and the 6-DOF model with names, units and the
// trim operating point.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "asekit/io/model_file.hpp"
#include "support/result_json.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

const std::string kModel =
    (test::source_dir() / "models/helicopter_free_flight/helicopter.yaml").string();

TEST(AseTrimFreeFlight, HoverTrimReportsEquilibriumAndRotorLoads) {
  const auto r = test::run_tool("ase-trim", "--format json " + kModel);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["metadata"]["converged"], "true");
  const double W = 2200.0 * 9.80665;
  for (const char* t : {"X", "Y", "Z"})
    EXPECT_LT(std::abs(test::table_row(j, "residuals", "target", t)["value"].get<double>()),
              1e-6 * W);
  // The main rotor carries the weight; the tail rotor's thrust times its arm balances the main
  // rotor's torque (less the tail rotor's own torque, which acts in pitch).
  const auto& main = test::table_row(j, "rotors", "rotor", "main");
  const auto& tail = test::table_row(j, "rotors", "rotor", "tail");
  EXPECT_NEAR(-main["force_z"].get<double>() - tail["force_z"].get<double>(), W, 0.02 * W);
  EXPECT_NEAR(main["moment_z"].get<double>(), -tail["moment_z"].get<double>(), 1e-3);
  EXPECT_GT(tail["force_y"].get<double>(), 0);  // pushes the tail to the right
}

TEST(AseTrimFreeFlight, BadOverrideIsAnInputError) {
  const auto r = test::run_tool("ase-trim", kModel + " --at rotor_speed=30");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("speed, flight_path_angle, sideslip"), std::string::npos) << r.err;
}

TEST(AseLinearizeFreeFlight, SixDofModelCarriesNamesUnitsAndTrim) {
  const auto out = test::temp_dir() / "hover.json";
  const auto r = test::run_tool("ase-linearize", kModel + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const StateSpace ss = std::get<StateSpace>(read_model(out));
  ASSERT_EQ(ss.num_states(), 9);
  ASSERT_EQ(ss.num_inputs(), 4);
  EXPECT_EQ(ss.states()[2].name, "w");
  EXPECT_EQ(ss.states()[2].unit, "m/s");
  EXPECT_EQ(ss.inputs()[0].name, "collective");
  const OperatingPoint& op = ss.operating_point();
  EXPECT_TRUE(op.get("speed").has_value());
  EXPECT_TRUE(op.get("main_thrust").has_value());
  // Gravity in the state matrix: u' = ... - g cos(theta) theta.
  EXPECT_NEAR(ss.A()(0, 7), -9.80665 * std::cos(op.require("pitch")), 1e-9);
  // Heave damping: the real root Z_w / m, negative.
  EXPECT_LT(ss.A()(2, 2), 0);
}

}  // namespace
}  // namespace ase
