// ase-rlocus and ase-response end to end: exit codes, error messages, output columns.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace ase::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string model() {
  return (source_dir() / "models/two_dof_oscillator/two_dof_oscillator.yaml").string();
}

TEST(RlocusTool, CsvColumnsAndCrossingSummary) {
  const auto out = temp_dir() / "locus.csv";
  const auto r =
      run_tool("ase-rlocus",
               model() + " --sweep gain=0:0.05:1 --feedback 'vel2->force2' -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = read_text(out);
  EXPECT_THAT(text, HasSubstr("\nparam,branch,real,imag,freq_hz,damping,dominant_states\n0,1,"));
  EXPECT_THAT(text, StartsWith("# zero,"));
  EXPECT_THAT(r.err, HasSubstr("becomes unstable"));
}

TEST(RlocusTool, BadRangesAndNamesExitTwo) {
  auto r = run_tool("ase-rlocus", model() + " --sweep gain=0:0:1 --feedback 'vel2->force2'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("STEP is zero"));
  r = run_tool("ase-rlocus", model() + " --sweep gain=0:-1:5 --feedback 'vel2->force2'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("points away from STOP"));
  r = run_tool("ase-rlocus", model() + " --sweep gain=0:1:5 --feedback 'vel->force2'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("closest: 'vel2'"));
  r = run_tool("ase-rlocus", model() + " --sweep V=10:1:20");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("cannot be re-linearized"));
}

TEST(ResponseTool, BodeAndStepColumns) {
  auto r = run_tool("ase-response", model() + " --bode --from force2 --to disp1 --freq 0.01:1:4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, StartsWith("freq_hz,omega,magnitude,magnitude_db,phase_deg,real,imag\n0.01,"));
  r = run_tool("ase-response",
               model() + " --time step --from force1 --to disp1 --dt 0.5 --t-end 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, StartsWith("time,force1,disp1\n0,1,0\n0.5,1,"));
  r = run_tool("ase-response", model() + " --bode --from force2 --to disp1 --freq 1:0.1:10");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("STOP must be greater than START"));
}

}  // namespace
}  // namespace ase::test
