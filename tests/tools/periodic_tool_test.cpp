// ase-periodic end to end: OpenFAST .lin sets and asekit periodic models.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../validation/periodic/isotropic_rotor.hpp"
#include "asekit/io/model_file.hpp"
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
  std::vector<double> avg, flo;
  for (const auto& row : j) {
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
