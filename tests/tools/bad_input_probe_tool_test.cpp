// The bad-input probe of issue 21 through the tools (docs/reliability.md, "Bad-input probe"):
// size keys of model files bounded by the size limits (a huge value was a hang or gigabytes),
// reported at their key with the limit and how to raise it; an unordered k list named at its
// entry instead of "k list not strictly increasing" without a file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <regex>

#include "support/test_support.hpp"

namespace ase {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

/// `models/NAME/FILE` copied to a temporary folder with `from` replaced by `to`.
fs::path edited(const std::string& model, const std::string& file, const std::string& from,
                const std::string& to) {
  const fs::path src = test::source_dir() / "models" / model;
  const fs::path dir = test::temp_dir() / model;
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(src))
    if (e.is_regular_file()) fs::copy_file(e.path(), dir / e.path().filename());
  std::string text = test::read_text(src / file);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  fs::remove(dir / file);
  test::write_text(dir / file, text);
  return dir / file;
}

TEST(BadInputProbeTools, StepsPerRevolutionBeyondTheLimitNamesKeyAndLimit) {
  const fs::path f =
      edited("ground_resonance", "rotor.yaml", "steps_per_rev: 144", "steps_per_rev: 1e12");
  const auto r = test::run_tool("ase-trim", "'" + f.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("rotor.yaml:"));
  EXPECT_THAT(r.err, HasSubstr("key '/trim/steps_per_rev': 1000000000000 exceeds the limit "
                               "azimuths = 100000 (raise it with --limit azimuths=N"));
}

TEST(BadInputProbeTools, BeamElementsBeyondTheLimitAreRefusedBeforeAssembly) {
  // 2e6 elements was 20 s and 1 GB before the tool was stopped; the limit refuses it at once.
  const std::string blade =
      test::read_text(test::source_dir() / "models/uniform_blade/uniform_blade.yaml");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(blade, m, std::regex("elements: [0-9]+")));
  const fs::path f = edited("uniform_blade", "uniform_blade.yaml", m.str(), "elements: 2000000");
  const auto r = test::run_tool("ase-beam", "'" + f.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("key '/structure/elements': 2000000 exceeds the limit elements = "));
}

TEST(BadInputProbeTools, UnorderedReducedFrequenciesAreNamedAtTheirEntry) {
  const fs::path f =
      edited("goland_wing", "aeroelastic.yaml", "k: [0, 0.02, 0.05,", "k: [0, 0.05, 0.02,");
  const auto r = test::run_tool(
      "ase-linearize", "'" + f.string() + "' -o '" + (f.parent_path() / "out.yaml").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("aeroelastic.yaml:"));
  EXPECT_THAT(r.err, HasSubstr("key '/aero/k/2': found 0.02, expected a value > 0.05"));
}

}  // namespace
}  // namespace ase
