// Issue 15, found when tried: the trim solution (collective and cyclic pitch, shaft angle,
// inflow) was not in the operating point of the exported rotor models, where OpenFAST's .lin
// files carry their u_op and x_op. ase-linearize of the bundled forward-flight rotor must write
// it with names and units, equal to what ase-trim reports for the same file.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>

#include "asekit/io/model_file.hpp"
#include "support/result_json.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

const OperatingParameter* find_parameter(const OperatingPoint& op, const std::string& name) {
  for (const OperatingParameter& p : op.parameters)
    if (p.name == name) return &p;
  return nullptr;
}

void expect_trim(const OperatingPoint& op, const nlohmann::json& trim, const std::string& file) {
  for (const auto& row : test::table_rows(trim, "trim_variables")) {
    const std::string name = row["variable"].get<std::string>();
    const nlohmann::json& value = row["value"];
    const OperatingParameter* p = find_parameter(op, "trim_" + name);
    ASSERT_NE(p, nullptr) << file << ": no trim_" << name;
    EXPECT_NEAR(p->value, value.get<double>(), 1e-10 * std::max(1.0, std::abs(value.get<double>())))
        << file << ": trim_" << name;
    EXPECT_EQ(p->unit, "rad") << file << ": trim_" << name;
  }
  const OperatingParameter* shaft = find_parameter(op, "shaft_angle");
  ASSERT_NE(shaft, nullptr) << file;
  EXPECT_EQ(shaft->unit, "rad");
  const OperatingParameter* inflow = find_parameter(op, "inflow_ratio");
  ASSERT_NE(inflow, nullptr) << file;
  EXPECT_GT(inflow->value, 0.0) << file << ": momentum inflow at trim";
  const OperatingParameter* residual = find_parameter(op, "trim_target_residual");
  ASSERT_NE(residual, nullptr) << file;
  EXPECT_LT(residual->value, 1e-6) << file;
  EXPECT_EQ(op.get_info("trim_variables").value_or(""), "theta0,theta1c,theta1s") << file;
  EXPECT_EQ(op.get_info("trim").value_or(""), "converged") << file;
}

TEST(RotorTrimOperatingPoint, ExportedModelsCarryTheTrimSolution) {
  const auto model = test::source_dir() / "models" / "rotor_forward_flight" / "rotor.yaml";
  const auto dir = test::temp_dir();
  const auto trim = test::run_tool("ase-trim", "--format json " + model.string());
  ASSERT_EQ(trim.exit_code, 0) << trim.err;
  const auto t = nlohmann::json::parse(trim.out);
  ASSERT_EQ(test::table_rows(t, "trim_variables").size(), 3u) << trim.out;

  for (const char* ext : {".mat", ".json"}) {
    const auto file = dir / (std::string("plant") + ext);
    const auto lin = test::run_tool("ase-linearize", model.string() + " -o " + file.string());
    ASSERT_EQ(lin.exit_code, 0) << lin.err;
    const AnyModel read = read_model(file);
    ASSERT_TRUE(std::holds_alternative<PeriodicStateSpace>(read)) << file;
    const auto& p = std::get<PeriodicStateSpace>(read);
    expect_trim(p.reference().operating_point(), t, file.string());
    expect_trim(p.sample(p.num_samples() - 1).operating_point(), t, file.string());
    if (std::string(ext) == ".mat") {  // and YAML, written from the same model
      const auto yaml = dir / "plant.yaml";
      write_model(read, yaml);
      const AnyModel again = read_model(yaml);
      expect_trim(std::get<PeriodicStateSpace>(again).reference().operating_point(), t,
                  yaml.string());
    }
  }
}

}  // namespace
}  // namespace ase
