// Every bundled rotor model goes through the command-line chain the rotor issue names: ase-trim
// (converged, targets met), ase-linearize (periodic model at the file's azimuths) and
// ase-periodic --mbc --floquet. Each bundled model describes a stable rotor at its operating
// point (aerodynamic flap damping, lag dampers below the ground-resonance band, air resonance
// 3 % below its rotor speed, wind-turbine blades at rated wind), so every Floquet exponent must
// have a negative real part; the rigid azimuth of a free rotor would be the exception, and none of
// these has one.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "support/result_json.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

class BundledRotorModel : public ::testing::TestWithParam<const char*> {};

TEST_P(BundledRotorModel, TrimsLinearizesAndGoesThroughFloquet) {
  const std::string name = GetParam();
  const auto model = test::source_dir() / "models" / name / "rotor.yaml";
  const auto dir = test::temp_dir();

  const auto trim = test::run_tool("ase-trim", "--format json " + model.string());
  ASSERT_EQ(trim.exit_code, 0) << trim.err;
  const auto t = nlohmann::json::parse(trim.out);
  ASSERT_EQ(t["metadata"]["converged"], "true") << trim.out;
  for (const auto& v : test::table_rows(t, "targets")) {
    const double target = v["target"].get<double>();
    EXPECT_LE(std::abs(v["residual"].get<double>()), 1e-6 * std::max(1.0, std::abs(target)))
        << name << ": " << v["output"];
  }

  const auto lin_file = dir / (name + "_periodic.mat");
  const auto lin = test::run_tool("ase-linearize", model.string() + " -o " + lin_file.string());
  ASSERT_EQ(lin.exit_code, 0) << lin.err;

  const auto modes_file = dir / (name + "_modes.json");
  const auto per = test::run_tool(
      "ase-periodic",
      lin_file.string() + " --mbc --floquet --quiet --format json --modes " + modes_file.string());
  ASSERT_EQ(per.exit_code, 0) << per.err;
  const auto doc = nlohmann::json::parse(test::read_text(modes_file));
  const auto& modes = doc.at("tables").at("modes").at("rows");
  ASSERT_TRUE(modes.is_array());
  ASSERT_FALSE(modes.empty());
  int floquet_rows = 0;
  for (const auto& m : modes) {
    if (m["method"] != "floquet-mbc") continue;
    ++floquet_rows;
    EXPECT_LT(m["real"].get<double>(), 0.0)
        << name << ": mode " << m["mode"] << " (" << m["dominant_dofs"] << ")";
  }
  EXPECT_GT(floquet_rows, 0) << name << ": no floquet-mbc rows in " << modes_file;
}

INSTANTIATE_TEST_SUITE_P(Models, BundledRotorModel,
                         ::testing::Values("rotor_flap_hover", "rotor_forward_flight",
                                           "ground_resonance", "wind_turbine_rigid",
                                           "air_resonance"));

}  // namespace
}  // namespace ase
