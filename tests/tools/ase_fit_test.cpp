// ase-fit end to end on the bundled typical section (docs/aero.md).
#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using ase::test::run_tool;

std::string section() {
  return (ase::test::source_dir() / "models/typical_section/typical_section_gaf.yaml").string();
}

TEST(AseFit, WritesFitReportAndCurves) {
  const fs::path d = ase::test::temp_dir();
  const auto r = run_tool("ase-fit", section() + " --lags 4 -o " + (d / "fit.yaml").string() +
                                         " --report " + (d / "report.csv").string() + " --curves " +
                                         (d / "curves.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("aerodynamic states"), std::string::npos);
  const std::string fit = ase::test::read_text(d / "fit.yaml");
  EXPECT_NE(fit.find("method: roger"), std::string::npos);
  const std::string rep = ase::test::read_text(d / "report.csv");
  EXPECT_EQ(rep.rfind("row,column,max_magnitude,max_error,rms_error,normalized_error", 0), 0u);
  EXPECT_NE(rep.find("overall,all,"), std::string::npos);
  EXPECT_NE(ase::test::read_text(d / "curves.csv").find("k,row,column,tabulated"),
            std::string::npos);
}

TEST(AseFit, MinimumStateWithOptimizedLags) {
  const fs::path d = ase::test::temp_dir();
  const auto r = run_tool("ase-fit", section() + " --method minstate --lags 3 --optimize-lags -o " +
                                         (d / "fit.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("lag optimization"), std::string::npos);
  EXPECT_NE(ase::test::read_text(d / "fit.yaml").find("method: minstate"), std::string::npos);
}

TEST(AseFit, BadInputExitsTwoWithoutOutput) {
  const fs::path d = ase::test::temp_dir();
  auto r = run_tool("ase-fit", section() + " --lag-roots 0.2,-0.1 -o " + (d / "fit.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lag root"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "fit.yaml"));
  r = run_tool("ase-fit", section() + " --lags 40 -o " + (d / "fit.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("singular"), std::string::npos) << r.err;
  r = run_tool("ase-fit", section() + " --mach 0.3 -o " + (d / "fit.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("outside the GAF table range"), std::string::npos) << r.err;
}

}  // namespace
