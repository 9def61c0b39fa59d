// ase-beam and the structural path of ase-modes, end to end on bundled models
// (docs/structure.md "Tool"). Reference values: Goland 1945 data, NREL/TP-500-35328 Table 6.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "asekit/io/model_file.hpp"
#include "asekit/structure/structural_report.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

using ::testing::HasSubstr;

std::string model(const std::string& name) {
  return "'" + (test::source_dir() / "models" / name / (name + ".yaml")).string() + "'";
}

TEST(AseBeam, FanPlotCsvHasTheDocumentedColumns) {
  const auto r = test::run_tool("ase-beam", model("uniform_blade") +
                                                " --sweep rotor_speed=0:6:12 --count 3 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("rotor_speed,mode,freq_hz,freq_rad_s,damping,type", 0), 0u) << header;
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 9);  // 3 speeds x 3 branches
  // NREL/TP-500-35328 Table 6: first flap 13.170 rad/s at Omega = 12.
  EXPECT_THAT(r.out, HasSubstr("12,1,2.0961"));
}

TEST(AseBeam, VersionNamesTheTool) {
  // Found when tried: `ase-beam --version` printed an empty tool name (no app name set).
  const auto r = test::run_tool("ase-beam", "--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.out, ::testing::StartsWith("ase-beam (asekit) "));
}

TEST(AseBeam, JsonIsTheLibraryTableAndCsvGoesToTheFile) {
  // ase-beam writes structural_modes' document through the shared writer.
  const std::string path =
      (test::source_dir() / "models/uniform_blade/uniform_blade.yaml").string();
  StructuralRun run;
  run.model = path;
  run.count = 3;
  run.rotor_speed = 12.0;
  const auto lib = structural_modes(run);
  const ResultTable& t = lib.document.table("modes");
  const auto dir = test::temp_dir();
  const auto r = test::run_tool("ase-beam", model("uniform_blade") + " --count 3 --rotor-speed 12 -q -o '" +
                                                (dir / "m.json").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const auto doc = nlohmann::json::parse(test::read_text(dir / "m.json"));
  const auto& cols = doc["tables"]["modes"]["columns"];
  ASSERT_EQ(cols.size(), t.columns.size());
  ASSERT_EQ(t.columns.size(), 11u);  // single speed: participation columns
  for (std::size_t c = 0; c < t.columns.size(); ++c) EXPECT_EQ(cols[c]["name"], t.columns[c].name);
  const auto& rows = doc["tables"]["modes"]["rows"];
  ASSERT_EQ(rows.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    for (const char* c : {"freq_hz", "freq_rad_s", "part_flap"})
      EXPECT_EQ(rows[i][c].get<double>(), std::get<double>(t.rows[i][t.column(c)])) << c;
    EXPECT_EQ(rows[i]["type"], std::get<std::string>(t.rows[i][t.column("type")]));
  }
  // NREL/TP-500-35328 Table 6: first flap 13.170 rad/s at Omega = 12.
  EXPECT_EQ(rows[1]["type"], "flap");
  EXPECT_NEAR(rows[1]["freq_rad_s"].get<double>(), 13.170, 0.01);
  // -o FILE.csv picks CSV from the extension.
  const auto c = test::run_tool("ase-beam", model("uniform_blade") + " --count 3 --rotor-speed 12 -o '" +
                                                (dir / "m.csv").string() + "'");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(test::read_text(dir / "m.csv").rfind("rotor_speed,mode,freq_hz,freq_rad_s,damping,type,mac,"
                                                  "part_axial,part_lag,part_flap,part_torsion\n", 0),
            0u);
}

TEST(AseBeam, SweepWithStepZeroIsAnInputError) {
  // One range parser for every tool (core/sweep_range.hpp): its message for a zero step.
  const auto r = test::run_tool("ase-beam", model("uniform_blade") + " --sweep rotor_speed=0:0:10");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("STEP is zero"));
}

TEST(AseModes, StructureFileAndModalExport) {
  const auto dir = test::temp_dir();
  const auto out = dir / "goland.yaml";
  const auto r = test::run_tool("ase-modes", model("goland_wing") + " --format json --export '" +
                                                 out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["tool"], "ase-modes");
  EXPECT_EQ(doc["tables"]["modes"]["rows"][0]["type"], "flap");
  // The exported modal model: mode1.. DOFs, K/M = omega^2 (Goland wing: 48.2 rad/s).
  const AnyModel m = read_model(out);
  const auto& so = std::get<SecondOrderModel>(m);
  ASSERT_EQ(so.num_dofs(), 6);
  EXPECT_EQ(so.dofs[0].name, "mode1");
  EXPECT_NEAR(std::sqrt(so.K(0, 0) / so.M(0, 0)), 48.2, 0.5);
}

}  // namespace
}  // namespace ase
