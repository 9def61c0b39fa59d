// Behaviour every ase-* tool shares (tools/support/tool_main.hpp, docs/tools.md): the tool's
// name in --version and in every error message, option-parser errors included.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "support/test_support.hpp"

namespace ase {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

std::vector<std::string> all_tools() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(test::bin_dir()))
    if (e.path().filename().string().rfind("ase-", 0) == 0)
      names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// ase-beam, ase-periodic and ase-tune printed " (asekit) 0.1.0" without their name.
TEST(ToolCommon, VersionNamesEveryTool) {
  const auto tools = all_tools();
  ASSERT_FALSE(tools.empty()) << test::bin_dir();
  for (const auto& tool : tools) {
    const auto r = test::run_tool(tool, "--version");
    EXPECT_EQ(r.exit_code, 0) << tool << ": " << r.err;
    EXPECT_THAT(r.out, StartsWith(tool + " (asekit) ")) << tool;
  }
}

// CLI11's parse errors were printed without the "NAME: error: " prefix of every other error.
TEST(ToolCommon, OptionErrorsHaveTheToolPrefix) {
  for (const std::string tool :
       {"ase-periodic", "ase-flutter", "ase-export", "ase-modes", "ase-rlocus"}) {
    const auto r = test::run_tool(tool, "--no-such-option");
    EXPECT_EQ(r.exit_code, 2) << tool;
    EXPECT_THAT(r.err, StartsWith(tool + ": error: ")) << tool << ": " << r.err;
    // (A missing required argument may be reported first.)
    if (tool == "ase-periodic") {
      EXPECT_THAT(r.err, HasSubstr("--no-such-option")) << tool;
    }
    EXPECT_THAT(r.err, HasSubstr("Run with --help")) << tool;
  }
  // A missing required argument too.
  auto r = test::run_tool("ase-flutter", "");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, StartsWith("ase-flutter: error: MODEL is required")) << r.err;
  // A range check of an option's value names the value, not the bound: CLI11's PositiveNumber
  // printed DBL_MAX with 309 digits.
  r = test::run_tool("ase-periodic", "x.yaml --mbc --steps 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, StartsWith("ase-periodic: error: --steps: value 0 is not a positive number"))
      << r.err;
  EXPECT_LT(r.err.size(), 200u) << r.err;
  // A range with more values than a 64-bit integer holds printed -9223372036854775808.
  r = test::run_tool("ase-flutter",
                     (test::source_dir() / "models/goland_wing/aeroelastic.yaml").string() +
                         " --sweep velocity=0:1e-300:1 -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("the range has 1e+300 values, more than the limit of ")) << r.err;
}

// Errors name the tool, not the path it was started by (ase-periodic has no name of its own in
// CLI11 before tool_main sets it; CLI11 used the whole argv[0]).
TEST(ToolCommon, ErrorsNameTheToolNotItsPath) {
  for (const std::string tool : {"ase-periodic", "ase-export"}) {
    const auto r = test::run_tool(tool, "--bogus");
    EXPECT_THAT(r.err, ::testing::Not(HasSubstr(test::bin_dir().string()))) << r.err;
    EXPECT_THAT(r.err, StartsWith(tool + ": ")) << r.err;
  }
}

}  // namespace
}  // namespace ase
