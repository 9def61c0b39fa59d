// ase-tune (control/tuning_spec.hpp): a normal run of the two-mass example and the defects
// found when it was tried (issue 15): an unnamed file plant named by its full path, names not
// quoted in the written YAML, --lqr silently ignoring the tuning file, counts that are not
// integers, and an infeasible constraint that ran to the iteration limit as "converged".
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "asekit/io/document.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

const std::string kPlant =
    (test::source_dir() / "models/two_dof_oscillator/two_dof_oscillator.yaml").string();

// examples/tune/tune.yaml with the plant entry and extra lines given.
std::string tuning(
    const std::string& plant, const std::string& extra = "",
    const std::string& constraints = "  damping: {zeta_min: 0.15, omega_min: 0.01, rho: 100}\n",
    const std::string& solver = "{method: ipopt, tolerance: 1e-10}") {
  return "plants:\n  - " + plant +
         "\nmeasured: [disp1, vel2]\ninputs: [force2]\nperformance: {disp1: 1}\n"
         "effort: {force2: 0.1}\ngain:\n  start: [[0, 0]]\n  lower: -20\n  upper: 20\n"
         "constraints:\n" +
         constraints + "solver: " + solver + "\n" + extra;
}

// Rows of table `name` of a JSON report with stage `stage`.
std::vector<nlohmann::json> rows(const nlohmann::json& doc, const std::string& name,
                                 const std::string& stage) {
  std::vector<nlohmann::json> out;
  for (const auto& r : doc["tables"][name]["rows"])
    if (r["stage"] == stage) out.push_back(r);
  return out;
}

TEST(AseTune, NormalRunReportsTablesAndWritesParameters) {
  const auto dir = test::temp_dir();
  test::write_text(dir / "tune.yaml",
                   tuning("{name: nominal, file: " + kPlant + "}", "history: history.csv\n"));
  const auto r = test::run_tool("ase-tune", (dir / "tune.yaml").string() + " -q --format json " +
                                                "--parameters " + (dir / "p.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["metadata"]["success"], "true");
  const auto before = rows(doc, "plants", "before"), after = rows(doc, "plants", "after");
  ASSERT_EQ(before.size(), 1u);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(after[0]["plant"], "nominal");
  EXPECT_LT(before[0]["min_damping"].get<double>(), 0.05);
  EXPECT_GE(after[0]["min_damping"].get<double>(), 0.15 - 1e-9);
  EXPECT_LT(after[0]["cost"].get<double>(), 0.7 * before[0]["cost"].get<double>());
  EXPECT_EQ(rows(doc, "poles", "after").size(), 4u);  // two masses: four closed-loop poles
  for (const auto& p : rows(doc, "poles", "after")) EXPECT_LT(p["real"].get<double>(), 0);
  ASSERT_EQ(doc["tables"]["parameters"]["rows"].size(), 2u);  // K is 1 x 2
  EXPECT_EQ(doc["tables"]["constraints"]["rows"][0]["constraint"], "nominal: damping");
  // The YAML parameters read back with the project's reader.
  const Document p = Document::load(dir / "p.yaml");
  EXPECT_EQ(p.root()["parameters"]["K"].matrix(1, 2)(0, 0),
            doc["tables"]["parameters"]["rows"][0]["value"].get<double>());
  EXPECT_TRUE(p.root()["status"]["success"].boolean());
  EXPECT_NE(test::read_text(dir / "history.csv").find("iteration,evaluations"), std::string::npos);
  // Without -q the text tables and the summary on stderr (status, start violations).
  const auto text = test::run_tool("ase-tune", (dir / "tune.yaml").string());
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("min_damping"), std::string::npos) << text.out;
  EXPECT_NE(text.err.find("status: Ipopt: solve succeeded ("), std::string::npos) << text.err;
  EXPECT_NE(text.err.find("infeasible at the start: nominal: damping"), std::string::npos);
}

TEST(AseTune, UnnamedFilePlantIsCalledByItsFileStem) {
  const auto dir = test::temp_dir();
  test::write_text(dir / "tune.yaml",
                   tuning("{file: " + kPlant + "}", "closed_loop: cl_{plant}.yaml\n"));
  const auto r = test::run_tool("ase-tune", (dir / "tune.yaml").string() + " -q --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The name was the full path: cl_/abs/path/two_dof_oscillator.yaml.yaml could not be written.
  EXPECT_TRUE(std::filesystem::exists(dir / "cl_two_dof_oscillator.yaml")) << r.out;
  EXPECT_EQ(rows(nlohmann::json::parse(r.out), "plants", "after")[0]["plant"],
            "two_dof_oscillator");
}

TEST(AseTune, NamesInTheWrittenYamlAreQuoted) {
  const auto dir = test::temp_dir();
  const std::string plant = R"(nom "a": b\c)";
  test::write_text(
      dir / "tune.yaml",
      tuning("{name: 'nom \"a\": b\\c', file: " + kPlant + "}",
             "elements:\n  - {name: 'lead: \"x\"', kind: lead_lag, from: vel2, to: force2, "
             "parameters: {k: -0.5, T1: 0.5, T2: 0.1}, lower: {T2: 0.01}}\n"));
  const auto r = test::run_tool("ase-tune", (dir / "tune.yaml").string() + " -q --format json " +
                                                "--parameters " + (dir / "p.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Node root = Document::load(dir / "p.yaml").root();  // threw: "lead: "x"" is no YAML
  EXPECT_TRUE(root["parameters"].has("lead: \"x\""));
  EXPECT_EQ(root["parameters"]["lead: \"x\""]["kind"].text(), "lead_lag");
  EXPECT_TRUE(root["constraints"].has(plant + ": damping"));
}

TEST(AseTune, LqrWithATuningFileIsAnError) {
  const auto dir = test::temp_dir();
  test::write_text(dir / "tune.yaml", tuning("{name: nominal, file: " + kPlant + "}"));
  const auto r = test::run_tool(
      "ase-tune", (dir / "tune.yaml").string() + " --lqr " + kPlant + " --q 1,1,1,1 --r 0.1");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find("not both"), std::string::npos) << r.err;
  const auto ok = test::run_tool("ase-tune", "--lqr " + kPlant + " --q 1,1,1,1 --r 0.1");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("status: ok"), std::string::npos);
}

TEST(AseTune, VersionNamesTheTool) {
  const auto r = test::run_tool("ase-tune", "--version");  // printed " (asekit) 0.1.0"
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("ase-tune (asekit)", 0), 0u) << r.out;
}

TEST(AseTune, CountsArePositiveIntegers) {
  const auto dir = test::temp_dir();
  const std::pair<std::string, std::string> cases[] = {
      {"{method: ipopt, max_iterations: 2.5}", "key '/solver/max_iterations': found 2.5"},
      {"{method: multistart, starts: 0}", "key '/solver/starts': found 0"},
      {"{method: ipopt, max_iterations: 1e12}", "key '/solver/max_iterations': found 1e12"}};
  for (const auto& [solver, message] : cases) {
    test::write_text(dir / "tune.yaml",
                     tuning("{name: nominal, file: " + kPlant + "}", "",
                            "  damping: {zeta_min: 0.15, omega_min: 0.01, rho: 100}\n", solver));
    const auto r = test::run_tool("ase-tune", (dir / "tune.yaml").string() + " -q");
    EXPECT_EQ(r.exit_code, 2) << solver;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("expected an integer"), std::string::npos) << r.err;
  }
}

TEST(AseTune, InfeasibleConstraintIsNamedAndStopsEarly) {
  const auto dir = test::temp_dir();
  // 90 % damping of both modes is out of reach of a static gain on (disp1, vel2).
  test::write_text(dir / "tune.yaml",
                   tuning("{name: nominal, file: " + kPlant + "}", "",
                          "  damping: {zeta_min: 0.9, omega_min: 0.01, rho: 100}\n",
                          "{method: multistart, starts: 8, max_iterations: 3000}"));
  const auto r = test::run_tool("ase-tune", (dir / "tune.yaml").string() + " -q --format json");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("infeasible: constraint 'nominal: damping'"), std::string::npos) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["metadata"]["success"], "false");
  EXPECT_EQ(doc["metadata"]["violated_constraint"], "nominal: damping");
  EXPECT_GT(std::stod(doc["metadata"]["violation"].get<std::string>()), 1e-6);
  // It ran all 8 x 3000 evaluations before; the stall stops it after a few hundred.
  EXPECT_LT(std::stoi(doc["metadata"]["evaluations"].get<std::string>()), 3000);
}

}  // namespace
}  // namespace ase
