// ase-periodic end to end: OpenFAST .lin sets and asekit periodic models.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <nlohmann/json.hpp>

#include "../validation/periodic/isotropic_rotor.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/io/text_fields.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

namespace fs = std::filesystem;

fs::path openfast(const std::string& name) { return test::shared_data_dir() / "openfast" / name; }

TEST(PeriodicTool, OpenFastRotatingSetThroughMbcAndAveraging) {
  ASE_REQUIRE_SHARED(openfast("ws03.0.1.lin"));
  const fs::path dir = test::temp_dir();
  const auto r = test::run_tool("ase-periodic", openfast("ws03.0.1.lin").string() + " " +
                                                    openfast("ws03.0.13.lin").string() + " " +
                                                    openfast("ws03.0.34.lin").string() + " --mbc --average -o " +
                                                    (dir / "mbc.yaml").string() + " --modes " +
                                                    (dir / "modes.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = test::read_text(dir / "modes.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "mode,freq_hz,damping,method,dominant_dofs,real,imag");
  EXPECT_NE(csv.find("mbc-average"), std::string::npos);
  const StateSpace m = read_state_space(dir / "mbc.yaml");
  EXPECT_EQ(m.num_states(), 30);
  int collective = 0;
  for (const auto& s : m.states()) {
    EXPECT_EQ(s.frame, Frame::fixed) << s.name;
    collective += s.name.find(".collective") != std::string::npos;
  }
  EXPECT_GT(collective, 0);
}

TEST(PeriodicTool, MixedOperatingPointsAreRejectedNamingTheFiles) {
  ASE_REQUIRE_SHARED(openfast("ws03.0.1.lin"));
  const auto r = test::run_tool("ase-periodic", openfast("ws03.0.1.lin").string() + " " +
                                                    openfast("nrel5mw_rotating.12.lin").string() + " --mbc --average");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nrel5mw_rotating.12.lin"), std::string::npos) << r.err;
}

TEST(PeriodicTool, FloquetAndAverageAgreeForIsotropicRotor) {
  const fs::path dir = test::temp_dir();
  test::RotorParameters p;
  write_model(test::isotropic_rotor_periodic(p, 8), dir / "rotor.yaml");
  const auto r = test::run_tool("ase-periodic", (dir / "rotor.yaml").string() +
                                                    " --mbc --average --floquet --steps 72 --format json --modes " +
                                                    (dir / "modes.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::read_text(dir / "modes.json"));
  EXPECT_EQ(j.at("tool"), "ase-periodic");
  const auto& cols = j.at("tables").at("modes").at("columns");
  ASSERT_EQ(cols.size(), 7u);
  EXPECT_EQ(cols[1].at("name"), "freq_hz");
  EXPECT_EQ(cols[1].at("unit"), "Hz");
  std::vector<double> avg, flo;
  for (const auto& row : j.at("tables").at("modes").at("rows")) {
    // freq_hz = |lambda| / 2 pi and damping = -Re lambda / |lambda| (docs/tools.md).
    const double mag = std::hypot(row.at("real").get<double>(), row.at("imag").get<double>());
    EXPECT_NEAR(row.at("freq_hz").get<double>(), mag / (2.0 * M_PI), 1e-12 * mag);
    EXPECT_NEAR(row.at("damping").get<double>(), -row.at("real").get<double>() / mag, 1e-12);
    (row["method"] == "mbc-average" ? avg : flo).push_back(row["freq_hz"].get<double>());
    if (row["method"] != "mbc-average") {
      EXPECT_EQ(row["method"], "floquet-mbc");
    }
  }
  ASSERT_EQ(avg.size(), 5u);
  ASSERT_EQ(flo.size(), avg.size());
  for (size_t i = 0; i < avg.size(); ++i) EXPECT_NEAR(avg[i], flo[i], 1e-8 * avg[i]);
}

TEST(PeriodicTool, CampbellSpec) {
  const fs::path dir = test::temp_dir();
  std::ofstream spec(dir / "spec.yaml");
  spec << "parameter: rotor_speed\npoints:\n";
  for (double om : {1.0, 1.3}) {
    test::RotorParameters p;
    p.omega = om;
    const std::string name = "rotor" + std::to_string(static_cast<int>(om * 10)) + ".yaml";
    write_model(test::isotropic_rotor_periodic(p, 6), dir / name);
    spec << "  - value: " << om << "\n    files: [" << name << "]\n";
  }
  spec.close();
  const auto r = test::run_tool("ase-periodic", "--campbell " + (dir / "spec.yaml").string() + " -o " +
                                                    (dir / "campbell.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = test::read_text(dir / "campbell.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "track,rotor_speed,method,freq_hz,damping,mac,low_confidence,dominant_dofs,real,imag");
  // The values of both points, low_confidence as true/false (core/result_table.hpp).
  std::set<std::string> speeds, flags;
  std::istringstream lines(csv.substr(csv.find('\n') + 1));
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> f;
    ASSERT_TRUE(split_csv_line(line, f)) << line;
    ASSERT_EQ(f.size(), 10u) << line;
    speeds.insert(f[1]);
    flags.insert(f[6]);
    EXPECT_EQ(f[2], "mbc-average");
  }
  EXPECT_EQ(speeds, (std::set<std::string>{"1", "1.3"}));
  EXPECT_EQ(flags, std::set<std::string>{"false"});
  // The same table as JSON through --format json on stdout.
  const auto j = test::run_tool("ase-periodic", "--campbell " + (dir / "spec.yaml").string() + " --format json -q");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const auto doc = nlohmann::json::parse(j.out);
  const auto& rows = doc.at("tables").at("campbell").at("rows");
  ASSERT_FALSE(rows.empty());
  EXPECT_FALSE(rows[0].at("low_confidence").get<bool>());
  EXPECT_EQ(rows[0].at("rotor_speed").get<double>(), 1.0);
}

// A bad value in the Campbell spec names the file and the key.
TEST(PeriodicTool, CampbellSpecErrorNamesTheKey) {
  const fs::path dir = test::temp_dir();
  std::ofstream(dir / "spec.yaml") << "points:\n  - value: fast\n    files: [a.yaml]\n";
  const auto r = test::run_tool("ase-periodic", "--campbell " + (dir / "spec.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("ase-periodic: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("key '/points/0/value': found 'fast'"), std::string::npos) << r.err;
  // The spec is read by the one structured-file reader: a misspelled key is an error listing
  // the allowed ones.
  std::ofstream(dir / "typo.yaml") << "mac_treshold: 0.8\npoints:\n  - {value: 1, files: [a.yaml]}\n";
  const auto t = test::run_tool("ase-periodic", "--campbell " + (dir / "typo.yaml").string());
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_NE(t.err.find("key '/mac_treshold': found an unknown key, expected one of"),
            std::string::npos)
      << t.err;
}

// The mode table's format follows the extension of --modes (it was CSV whatever the name).
TEST(PeriodicTool, ModeTableFormatFromExtension) {
  const fs::path dir = test::temp_dir();
  test::RotorParameters p;
  write_model(test::isotropic_rotor_periodic(p, 8), dir / "rotor.yaml");
  const auto r = test::run_tool("ase-periodic", (dir / "rotor.yaml").string() + " --mbc --average -q --modes " +
                                                    (dir / "m.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::read_text(dir / "m.json"));
  EXPECT_EQ(j.at("tables").at("modes").at("rows").size(), 5u);
}

// The text table (--format table) of the mode table on stdout.
TEST(PeriodicTool, ModeTableAsText) {
  const fs::path dir = test::temp_dir();
  test::RotorParameters p;
  write_model(test::isotropic_rotor_periodic(p, 8), dir / "rotor.yaml");
  const auto r = test::run_tool("ase-periodic", (dir / "rotor.yaml").string() + " --mbc --average --format table");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("freq_hz"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[Hz]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mbc-average"), std::string::npos) << r.out;
}

TEST(PeriodicTool, NothingToDoIsAnInputError) {
  const fs::path dir = test::temp_dir();
  test::RotorParameters p;
  write_model(test::isotropic_rotor_periodic(p, 4), dir / "rotor.yaml");
  const auto r = test::run_tool("ase-periodic", (dir / "rotor.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nothing to do"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ase
