// Individual pitch control of a wind turbine from the command line: models/wind_turbine_rigid
// with `rotor.individual_pitch: true` goes through ase-linearize and ase-periodic --mbc
// --average; the averaged model has the collective and cyclic individual-pitch inputs, and the
// collective one acts exactly as the swashplate collective theta0 (same column of B).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "asekit/io/model_file.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

TEST(IndividualPitch, WindTurbineIpcInputsAfterMbc) {
  const auto dir = test::temp_dir();
  std::string text = test::read_text(test::source_dir() / "models/wind_turbine_rigid/rotor.yaml");
  const auto at = text.find("\nrotor:\n");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 8, "  individual_pitch: true\n");
  const auto model = dir / "ipc.yaml";
  std::ofstream(model) << text;
  const auto periodic = dir / "ipc_periodic.mat", averaged = dir / "ipc_avg.yaml";
  auto r =
      test::run_tool("ase-linearize", model.string() + " --azimuths 12 -o " + periodic.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_tool("ase-periodic",
                     periodic.string() + " --mbc --average --quiet -o " + averaged.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const StateSpace avg = read_state_space(averaged);
  const int theta0 = require_signal(avg.inputs(), "theta0", "input");
  const int collective = require_signal(avg.inputs(), "pitch.collective", "input");
  require_signal(avg.inputs(), "pitch.cos1", "input");
  require_signal(avg.inputs(), "pitch.sin1", "input");
  EXPECT_LT((avg.B().col(collective) - avg.B().col(theta0)).norm(),
            1e-10 * avg.B().col(theta0).norm());
  EXPECT_LT((avg.D().col(collective) - avg.D().col(theta0)).norm(),
            1e-10 * (avg.D().col(theta0).norm() + 1.0));
}

}  // namespace
}  // namespace ase
