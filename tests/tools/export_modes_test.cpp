// ase-export and ase-modes run as a user runs them: exit codes, messages, files written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "asekit/analysis/modes.hpp"
#include "asekit/core/interconnect.hpp"
#include "asekit/io/model_file.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

fs::path oscillator() { return test::source_dir() / "models/two_dof_oscillator/two_dof_oscillator.yaml"; }

TEST(AseExportModes, HelpAndVersion) {
  for (const char* tool : {"ase-export", "ase-modes"}) {
    const auto help = test::run_tool(tool, "--help");
    EXPECT_EQ(help.exit_code, 0) << tool;
    EXPECT_THAT(help.out, HasSubstr("Example:\n  " + std::string(tool))) << tool;
    EXPECT_THAT(help.out, HasSubstr("Exit status")) << tool;
    const auto version = test::run_tool(tool, "--version");
    EXPECT_EQ(version.exit_code, 0) << tool;
    EXPECT_THAT(version.out, HasSubstr(std::string(tool) + " (asekit) ")) << tool;
    const auto none = test::run_tool(tool, "");
    EXPECT_EQ(none.exit_code, 2) << tool;
    const auto unknown = test::run_tool(tool, "--no-such-option x");
    EXPECT_EQ(unknown.exit_code, 2) << tool;
  }
}

// The example of `ase-export --help` failed (exit 2: the parked turbine has no outputs for
// --outputs 'ED*'); run it as printed, from the source folder, writing into a temporary one.
TEST(AseExportModes, HelpExampleWorks) {
  const auto help = test::run_tool("ase-export", "--help");
  const std::size_t at = help.out.find("Example:\n  ");
  ASSERT_NE(at, std::string::npos) << help.out;
  std::string example = help.out.substr(at + 11);
  example = example.substr(0, example.find('\n'));
  ASSERT_EQ(example.rfind("ase-export ", 0), 0u) << example;
  std::string args = example.substr(11);
  const std::size_t o = args.find("-o ");
  ASSERT_NE(o, std::string::npos) << example;
  const std::size_t end = args.find(' ', o + 3);
  const fs::path out = test::temp_dir() / args.substr(o + 3, end - o - 3);
  args.replace(o + 3, end - o - 3, quoted(out));
  const auto r = test::run_tool("ase-export", "-q " + (test::source_dir() / "").string() + args);
  ASSERT_EQ(r.exit_code, 0) << example << ": " << r.err;
  EXPECT_GT(read_state_space(out).num_outputs(), 0);
}

TEST(AseExportModes, ExportListsFormatsInHelp) {
  const auto help = test::run_tool("ase-export", "--help");
  for (const auto& f : model_formats())
    for (const auto& e : f.extensions) EXPECT_THAT(help.out, HasSubstr(e));
}

TEST(AseExportModes, MissingFileIsBadInput) {
  const auto r = test::run_tool("ase-modes", "no_such_model.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "ase-modes: error: no_such_model.yaml: no such file\n");
  EXPECT_TRUE(r.out.empty());
}

TEST(AseExportModes, NonNumericYamlIsBadInputWithLine) {
  const fs::path dir = test::temp_dir();
  std::ofstream(dir / "bad.yaml") << "matrices:\n  A: [[0, 1], [-4, x]]\n";
  for (const char* tool : {"ase-modes", "ase-export"}) {
    const auto r = test::run_tool(tool, quoted(dir / "bad.yaml") + " -o " + quoted(dir / "out.json"));
    EXPECT_EQ(r.exit_code, 2) << tool;
    EXPECT_THAT(r.err, HasSubstr("bad.yaml:2:20: key '/matrices/A/1/1': found 'x', expected a number"));
    EXPECT_FALSE(fs::exists(dir / "out.json")) << tool;
  }
}

TEST(AseExportModes, ExportUnknownExtensionAndUnknownSignal) {
  const fs::path dir = test::temp_dir();
  auto r = test::run_tool("ase-export", quoted(oscillator()) + " -o " + quoted(dir / "m.xyz"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown extension '.xyz' for writing; expected one of"));
  r = test::run_tool("ase-export", quoted(oscillator()) + " -o " + quoted(dir / "m.json") + " --outputs acc3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("no output matches 'acc3'; closest: 'acc2'"));
  EXPECT_FALSE(fs::exists(dir / "m.json"));
}

TEST(AseExportModes, ExportRoundTripThroughEveryWritableFormat) {
  const fs::path dir = test::temp_dir();
  const StateSpace reference = read_state_space(oscillator());
  for (const auto& f : model_formats()) {
    if (!f.write) continue;
    const fs::path out = dir / ("m" + f.extensions.front());
    const auto r = test::run_tool("ase-export", quoted(oscillator()) + " -o " + quoted(out));
    ASSERT_EQ(r.exit_code, 0) << f.name << ": " << r.err;
    // The summary goes to stderr like every tool's (docs/tools.md: -q suppresses it).
    EXPECT_THAT(r.err, HasSubstr("ase-export: wrote " + out.string() + " (" + f.name + "): "));
    EXPECT_THAT(r.err, HasSubstr("4 states, 1 inputs, 1 disturbances, 3 outputs"));
    EXPECT_TRUE(r.out.empty()) << r.out;
    const StateSpace back = read_state_space(out);
    // Matrices bit for bit in every format; names wherever the format carries them.
    EXPECT_EQ(back.A(), reference.A()) << f.name;
    EXPECT_EQ(back.B(), reference.B()) << f.name;
    EXPECT_EQ(back.G(), reference.G()) << f.name;
    EXPECT_EQ(back.C(), reference.C()) << f.name;
    EXPECT_EQ(back.D(), reference.D()) << f.name;
    EXPECT_EQ(back.H(), reference.H()) << f.name;
    if (f.carries_signals) {
      EXPECT_TRUE(identical(back, reference)) << f.name;
    }
  }
}

TEST(AseExportModes, ExportSelectsSignalsByPattern) {
  const fs::path dir = test::temp_dir();
  const auto r = test::run_tool("ase-export", quoted(oscillator()) + " -o " + quoted(dir / "m.yaml") +
                                                  " --outputs 'acc*,disp1' --disturbances ''");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("state space, 4 states, 1 inputs, 1 disturbances, 2 outputs"));
  const auto quiet = test::run_tool("ase-export", quoted(oscillator()) + " -o " + quoted(dir / "q.yaml") + " -q");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_TRUE(quiet.err.empty() && quiet.out.empty()) << quiet.err << quiet.out;
  const StateSpace expected = select(read_state_space(oscillator()), "", "acc*,disp1");
  EXPECT_TRUE(identical(read_state_space(dir / "m.yaml"), expected));
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::string field;
    bool quoted_field = false;
    for (char c : line) {
      if (c == '"') quoted_field = !quoted_field;
      else if (c == ',' && !quoted_field) row.push_back(std::exchange(field, ""));
      else field += c;
    }
    row.push_back(field);
    rows.push_back(row);
  }
  return rows;
}

TEST(AseExportModes, ModesCsvOfTheTwoMassOscillatorMatchesTheAnalyticModes) {
  // models/two_dof_oscillator/README.md: omega^2 = 0.5, 2; zeta_i = 0.1/(2 w_i) + 0.02 w_i / 2.
  const fs::path dir = test::temp_dir();
  const auto r = test::run_tool("ase-modes", quoted(oscillator()) + " -o " + quoted(dir / "modes.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = parse_csv(test::read_text(dir / "modes.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"mode", "eigenvalue", "real", "imag", "freq_hz",
                                               "freq_damped_hz", "damping", "dominant_states"}));
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < 2; ++i) {
    const double w = std::sqrt(i == 0 ? 0.5 : 2.0), z = 0.1 / (2 * w) + 0.02 * w / 2;
    const auto& row = rows[static_cast<size_t>(i + 1)];
    ASSERT_EQ(row.size(), 8u);
    EXPECT_NEAR(std::stod(row[2]), -z * w, 1e-13);
    EXPECT_NEAR(std::stod(row[3]), w * std::sqrt(1 - z * z), 1e-13);
    EXPECT_NEAR(std::stod(row[4]), w / (2 * pi), 1e-13);
    EXPECT_NEAR(std::stod(row[5]), w * std::sqrt(1 - z * z) / (2 * pi), 1e-13);
    EXPECT_NEAR(std::stod(row[6]), z, 1e-13);
  }
  // Mode 1 has shape [1, 2]: mass 2 dominates; mode 2 has shape [1, -1] with M = diag(2, 1):
  // participation of q1 is 2/3.
  EXPECT_THAT(rows[1][7], testing::StartsWith("q2"));
  EXPECT_THAT(rows[2][7], testing::StartsWith("q1"));
}

TEST(AseExportModes, ModesJsonAndTableAreTheLibraryModeTable) {
  // ase-modes writes analysis/modes.hpp's modes_document through the shared writer: the JSON
  // rows are the library's table, column by column and value by value.
  const StateSpace sys = as_state_space(read_model(oscillator()), "oscillator");
  const ResultDocument lib = modes_document(sys, "oscillator");
  const ResultTable& t = lib.table("modes");
  const auto j = test::run_tool("ase-modes", quoted(oscillator()) + " --format json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const auto doc = nlohmann::json::parse(j.out);
  EXPECT_EQ(doc["tool"], "ase-modes");
  EXPECT_EQ(doc["metadata"]["states"], "4");
  const auto& cols = doc["tables"]["modes"]["columns"];
  ASSERT_EQ(cols.size(), t.columns.size());
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    EXPECT_EQ(cols[c]["name"], t.columns[c].name);
    EXPECT_EQ(cols[c]["unit"], t.columns[c].unit);
  }
  const auto& rows = doc["tables"]["modes"]["rows"];
  ASSERT_EQ(rows.size(), t.rows.size());
  ASSERT_EQ(rows.size(), 2u);
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    for (const char* c : {"real", "imag", "freq_hz", "freq_damped_hz", "damping"})
      EXPECT_EQ(rows[i][c].get<double>(), std::get<double>(t.rows[i][t.column(c)])) << c;
  EXPECT_EQ(rows[0]["dominant_states"], std::get<std::string>(t.rows[0][t.column("dominant_states")]));
  // freq_hz is undamped, |lambda| / 2 pi (docs/tools.md): omega^2 = 2 for mode 2.
  EXPECT_NEAR(rows[1]["freq_hz"].get<double>(), std::sqrt(2.0) / (2 * 3.14159265358979323846), 1e-13);
  EXPECT_THAT(rows[0]["dominant_states"].get<std::string>(), testing::StartsWith("q2 ("));
  const auto tx = test::run_tool("ase-modes", quoted(oscillator()));
  ASSERT_EQ(tx.exit_code, 0);
  EXPECT_THAT(tx.out, HasSubstr("freq_damped_hz"));
  EXPECT_THAT(tx.out, HasSubstr("0.2250790790392766"));
}

TEST(AseExportModes, ModesOfAnOpenFastFile) {
  const fs::path lin = test::shared_data_dir() / "openfast/nrel5mw_bladeonly.1.lin";
  ASE_REQUIRE_SHARED(lin);
  const auto r = test::run_tool("ase-modes", quoted(lin) + " --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = parse_csv(r.out);
  ASSERT_EQ(rows.size(), 4u);  // 6 states: three blade modes
  // Sanity only: the first flapwise mode of the NREL 5-MW blade is about 0.67 Hz (compare
  // Jonkman et al. 2009, NREL/TP-500-38060, table 9-1, 1st blade flap modes of the turbine).
  EXPECT_NEAR(std::stod(rows[1][4]), 0.67, 0.02);
  EXPECT_THAT(rows[1][7], HasSubstr("BF"));
}

}  // namespace
}  // namespace ase
