// NREL 5-MW land-based turbine, parked, generator brake on, no aerodynamics, yaw spring on:
// full-system natural frequencies against Jonkman, Butterfield, Musial & Scott (2009),
// "Definition of a 5-MW Reference Wind Turbine for Offshore System Development",
// NREL/TP-500-38060, Table 9-1 (FAST and ADAMS columns). The model is read from the OpenFAST
// ElastoDyn deck (ElastoDyn main, blade and tower files, ServoDyn yaw spring).
#include <gtest/gtest.h>

#include <gmock/gmock.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "asekit/core/error.hpp"
#include "asekit/structure/turbine.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

TEST(Nrel5mwParked, FullSystemFrequenciesOfTable9_1) {
  const auto dir = test::shared_data_dir() / "nrel5mw";
  ASE_REQUIRE_SHARED(dir / "onshore" / "ElastoDyn.dat");
  const TurbineSpec spec =
      read_elastodyn(dir / "onshore" / "ElastoDyn.dat", dir / "onshore" / "ServoDyn.dat");
  // ElastoDyn's own summary of this deck: blade mass 17536.6 kg (17 midpoint nodes); the exact
  // integral of the table is 17609 kg (README of the data set).
  TurbineOptions o;
  const AssembledStructure s = assemble(turbine_assembly(spec, o));
  const auto modes = turbine_modes(s, spec, o, 16);
  std::map<std::string, double> f;
  for (const auto& m : modes) {
    f.emplace(m.name, m.frequency_hz);
    std::printf("  %-40s %8.4f Hz\n", m.name.c_str(), m.frequency_hz);
  }
  // Every mode inside the band spanned by FAST and ADAMS widened by 3 %; the tower and
  // drivetrain modes within 2 % of FAST, except as stated per row (reason in the row comment).
  struct Row {
    const char* name;
    double fast, adams, band, to_fast;  // widening of the band; tolerance against FAST
  };
  const Row rows[] = {
      // FAST's tower modes are two assumed shapes per direction with the rotor a rigid mass;
      // this model (like ADAMS, 1.6 % away) carries the elastic blades' pitch/tilt inertia on
      // the tower top: 3.0 % below FAST.
      {"1st tower fore-aft", 0.3240, 0.3195, 0.03, 0.035},
      {"1st tower side-side", 0.3120, 0.3164, 0.03, 0.02},
      {"1st drivetrain", 0.6205, 0.6094, 0.03, 0.02},
      {"1st blade asymmetric flap, yaw", 0.6664, 0.6296, 0.03, 1.0},
      {"1st blade asymmetric flap, pitch", 0.6675, 0.6686, 0.03, 1.0},
      {"1st blade collective flap", 0.6993, 0.7019, 0.03, 1.0},
      {"1st blade asymmetric edge, pitch", 1.0793, 1.0740, 0.03, 1.0},
      {"1st blade asymmetric edge, yaw", 1.0898, 1.0877, 0.03, 1.0},
      {"2nd blade asymmetric flap, yaw", 1.9337, 1.6507, 0.03, 1.0},
      {"2nd blade asymmetric flap, pitch", 1.9223, 1.8558, 0.03, 1.0},
      {"2nd blade collective flap", 2.0205, 1.9601, 0.03, 1.0},
      {"2nd tower fore-aft", 2.9003, 2.8590, 0.03, 0.02},
      // The 2nd side-side mode couples with the rotor's in-plane (edge) motion, which FAST's
      // two tower shapes and rigid-hub tower top do not resolve: 4.4 % above FAST, 4.2 % above
      // ADAMS.
      {"2nd tower side-side", 2.9361, 2.9408, 0.05, 0.05}};
  for (const Row& r : rows) {
    ASSERT_TRUE(f.count(r.name)) << "no mode named '" << r.name << "'";
    const double v = f.at(r.name);
    const double lo = std::min(r.fast, r.adams) / (1.0 + r.band),
                 hi = std::max(r.fast, r.adams) * (1.0 + r.band);
    EXPECT_GE(v, lo) << r.name;
    EXPECT_LE(v, hi) << r.name;
    EXPECT_NEAR(v / r.fast, 1.0, r.to_fast) << r.name;
  }
  // Gravity (the tower's compression under the tower-top weight) softens the tower.
  TurbineOptions no_g = o;
  no_g.gravity = false;
  std::map<std::string, double> g0;
  for (const auto& m : turbine_modes(assemble(turbine_assembly(spec, no_g)), spec, no_g, 3))
    g0.emplace(m.name, m.frequency_hz);
  ASSERT_TRUE(g0.count("1st tower fore-aft"));
  std::printf("  gravity off: 1st tower fore-aft %.4f Hz, side-side %.4f Hz\n",
              g0.at("1st tower fore-aft"), g0.at("1st tower side-side"));
  EXPECT_GT(g0.at("1st tower fore-aft"), f.at("1st tower fore-aft"));
  EXPECT_GT(g0.at("1st tower side-side"), f.at("1st tower side-side"));
}

// Bad ElastoDyn input is refused with the file, the key or line, and what was expected.
TEST(Nrel5mwParked, BadElastoDynInputNamesFileAndKey) {
  const auto dir = test::shared_data_dir() / "nrel5mw";
  ASE_REQUIRE_SHARED(dir / "onshore" / "ElastoDyn.dat");
  namespace fs = std::filesystem;
  const fs::path tmp = test::temp_dir();
  fs::create_directories(tmp / "onshore");
  fs::create_directories(tmp / "5MW_Baseline");
  const std::string main = test::read_text(dir / "onshore" / "ElastoDyn.dat");
  const std::string blade = test::read_text(dir / "5MW_Baseline" / "NRELOffshrBsline5MW_Blade.dat");
  const std::string tower =
      test::read_text(dir / "5MW_Baseline" / "NRELOffshrBsline5MW_Onshore_ElastoDyn_Tower.dat");
  auto write = [&](const std::string& m, const std::string& b) {
    std::ofstream(tmp / "onshore" / "ElastoDyn.dat") << m;
    std::ofstream(tmp / "5MW_Baseline" / "NRELOffshrBsline5MW_Blade.dat") << b;
    std::ofstream(tmp / "5MW_Baseline" / "NRELOffshrBsline5MW_Onshore_ElastoDyn_Tower.dat")
        << tower;
  };
  auto replaced = [](std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  };
  auto message = [&] {
    try {
      read_elastodyn(tmp / "onshore" / "ElastoDyn.dat");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  using ::testing::HasSubstr;
  write(main, blade);
  EXPECT_NO_THROW(read_elastodyn(tmp / "onshore" / "ElastoDyn.dat"));
  // Zero gear ratio.
  write(replaced(main, "         97   GBRatio", "          0   GBRatio"), blade);
  EXPECT_THAT(message(), HasSubstr("GBRatio: found 0; expected a ratio other than 0"));
  // Unsupported switch.
  const auto p = main.find("PtfmPDOF");
  ASSERT_NE(p, std::string::npos);
  std::string m2 = main;
  m2.replace(main.rfind("False", p), 5, "True ");
  write(m2, blade);
  EXPECT_THAT(message(), HasSubstr("PtfmPDOF: True is not supported"));
  // Blade count that does not match the blade files.
  write(replaced(main, "          3   NumBl", "          4   NumBl"), blade);
  EXPECT_THAT(message(), HasSubstr("'BldFile(4)' is missing"));
  // Non-monotonic and missing stations.
  write(main, replaced(blade, "3.2500000E-03", "-3.2500000E-03"));
  EXPECT_THAT(message(), HasSubstr("does not increase"));
  write(main, replaced(blade, "         49   NBlInpSt", "         60   NBlInpSt"));
  EXPECT_THAT(message(), HasSubstr("expected 6 numbers of 'DISTRIBUTED BLADE PROPERTIES'"));
  write(replaced(main, "TowerHt", "TowerHeight"), blade);
  EXPECT_THAT(message(), HasSubstr("key 'TowerHt' not found"));
}

}  // namespace
}  // namespace ase
