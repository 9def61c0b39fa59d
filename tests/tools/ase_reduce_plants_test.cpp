// ase-reduce on the bundled aeroelastic and rotor plants, built as a user builds them
// (ase-linearize, ase-periodic --mbc --average): the Goland wing past flutter (unstable pair kept
// exactly, stable-part error within the bound), the Goland wing at four speeds in one common
// basis, the MBC-averaged ground-resonance rotor, and the same rotor with a free hub
// (rigid-body modes at 0).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "../reduce/reduce_test_models.hpp"
#include "asekit/io/model_file.hpp"
#include "reduce_report.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

fs::path goland() { return test::source_dir() / "models/goland_wing/aeroelastic.yaml"; }

/// Goland plant at V (m/s), sea level; flutter is at 137 m/s (models/goland_wing/README.md).
fs::path goland_plant(const fs::path& dir, int v) {
  const fs::path out = dir / ("goland_" + std::to_string(v) + ".mat");
  const auto r = test::run_tool("ase-linearize", quoted(goland()) + " --at V=" + std::to_string(v) +
                                                     ",rho=1.225 -o " + quoted(out));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

/// MBC-averaged rotor plant from a rotor model file.
fs::path averaged_rotor(const fs::path& model, const fs::path& dir) {
  const fs::path periodic = dir / "periodic.mat", avg = dir / "averaged.yaml";
  auto r = test::run_tool("ase-linearize", quoted(model) + " -o " + quoted(periodic));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = test::run_tool("ase-periodic",
                     quoted(periodic) + " --mbc --average --quiet -o " + quoted(avg));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return avg;
}

std::vector<std::complex<double>> unstable_poles(const Matrix& A) {
  std::vector<std::complex<double>> p;
  const Eigen::EigenSolver<Matrix> es(A, false);
  for (const auto& l : es.eigenvalues())
    if (l.real() > 0) p.push_back(l);
  std::sort(p.begin(), p.end(), [](auto a, auto b) { return a.imag() < b.imag(); });
  return p;
}

nlohmann::json reduce_json(const std::string& args) {
  const auto r = test::run_tool("ase-reduce", args + " --format json --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, testing::Not(HasSubstr("stable"))) << r.err;
  return r.exit_code == 0 ? test::flat_reduce_report(nlohmann::json::parse(r.out))
                          : nlohmann::json::object();
}

// Past the flutter speed the plant has one unstable pair; balanced truncation and SPA keep it
// exactly and the stable part's error stays within 2 sum(discarded HSV).
TEST(AseReducePlants, GolandPastFlutterKeepsTheUnstablePairExactly) {
  const fs::path dir = test::temp_dir(), plant = goland_plant(dir, 150);
  const StateSpace full = read_state_space(plant);
  const auto flutter = unstable_poles(full.A());
  ASSERT_EQ(flutter.size(), 2u);  // about 3.7 +- 68 j 1/s
  for (const std::string method : {"balanced", "spa"}) {
    const fs::path out = dir / ("r_" + method + ".yaml");
    const auto j =
        reduce_json(quoted(plant) + " --method " + method + " --order 10 -o " + quoted(out));
    ASSERT_FALSE(j.empty());
    EXPECT_EQ(j.at("num_unstable"), 2) << method;
    EXPECT_EQ(j.at("original_order"), full.num_states());
    const double err = j.at("error_hinf"), bound = j.at("bound");
    EXPECT_LE(err, bound * (1 + 1e-8)) << method;
    EXPECT_GE(err, j.at("hsv")[8].get<double>() * (1 - 1e-8)) << method;  // sigma_{r+1}
    const StateSpace red = read_state_space(out);
    ASSERT_EQ(red.num_states(), 10);
    EXPECT_EQ(red.inputs(), full.inputs());
    EXPECT_EQ(red.disturbances(), full.disturbances());
    EXPECT_EQ(red.outputs(), full.outputs());
    const auto kept = unstable_poles(red.A());
    ASSERT_EQ(kept.size(), 2u) << method;
    for (size_t k = 0; k < 2; ++k)
      EXPECT_LT(std::abs(kept[k] - flutter[k]), 1e-9 * std::abs(flutter[k])) << method;
    if (method == "spa") {  // the DC gain is exact
      const ComplexMatrix g0 = test::tf_at(full, 0.0), gr0 = test::tf_at(red, 0.0);
      EXPECT_LT((g0 - gr0).norm(), 1e-8 * g0.norm());
    }
  }
}

// Four speeds below flutter in one basis: each reduced plant stable and within the common
// indicator 2 sum(discarded common HSV) (tested on this family; not a theorem), and the basis
// is shared: A and B of the Goland plant are quadratic in V, so the reduced A, B at 110 m/s are
// the quadratic interpolation of those at 100, 120 and 130 m/s.
TEST(AseReducePlants, GolandSpeedsInOneCommonBasis) {
  const fs::path dir = test::temp_dir();
  const std::vector<int> speeds{100, 110, 120, 130};
  std::string args;
  std::vector<fs::path> outs;
  for (int v : speeds) {
    outs.push_back(dir / ("r" + std::to_string(v) + ".yaml"));
    args += quoted(goland_plant(dir, v)) + " -o " + quoted(outs.back()) + " ";
  }
  const auto j = reduce_json(args + "--common-basis --order 14");
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j.at("method"), "balanced-common");
  EXPECT_FALSE(j.at("bound_guaranteed").get<bool>());
  EXPECT_EQ(j.at("order"), 14);
  const double bound = j.at("bound");
  ASSERT_EQ(j.at("plants").size(), 4u);
  for (const auto& p : j.at("plants")) {
    EXPECT_TRUE(p.at("reduced_stable").get<bool>()) << p;
    EXPECT_LE(p.at("error_hinf").get<double>(), bound) << p;
  }
  std::vector<StateSpace> red;
  for (const auto& o : outs) red.push_back(read_state_space(o));
  EXPECT_EQ(red[1].states()[0].name, "common1");
  const Matrix A = red[0].A() / 3 + red[2].A() - red[3].A() / 3;
  const Matrix B = red[0].B() / 3 + red[2].B() - red[3].B() / 3;
  EXPECT_LT((red[1].A() - A).norm(), 1e-9 * A.norm());
  EXPECT_LT((red[1].B() - B).norm(), 1e-9 * B.norm());
  // The flutter-unstable plant cannot join a common basis; the message says which and why.
  const auto r = test::run_tool(
      "ase-reduce", quoted(dir / "goland_100.mat") + " " + quoted(goland_plant(dir, 150)) +
                        " --common-basis --order 12 -o " + quoted(dir / "a.yaml") + " -o " +
                        quoted(dir / "b.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("plant 2 has 2 poles with Re(lambda) >= alpha"));
  EXPECT_FALSE(fs::exists(dir / "a.yaml"));
}

// The MBC-averaged ground-resonance rotor (Coleman's configuration): the controls and gusts
// reach only 6 of its 20 states, so order 6 is exact, order 5 is within the bound, and asking
// for more than the minimal order is a clear error. The hub and root-moment loads are kept (the
// rotor has more outputs, the root forces among them, whose round-off Hankel singular values
// come close to the numerical-rank threshold n eps sigma_1 and would blur "minimal").
TEST(AseReducePlants, MbcAveragedRotor) {
  const fs::path dir = test::temp_dir();
  const fs::path avg =
      averaged_rotor(test::source_dir() / "models/ground_resonance/rotor.yaml", dir);
  const StateSpace full = read_state_space(avg);
  ASSERT_EQ(full.num_states(), 20);
  const std::string loads = " --outputs 'thrust,CT,torque,hub_*,flap_moment.*'";
  auto j = reduce_json(quoted(avg) + loads + " --order 5 -o " + quoted(dir / "r5.yaml"));
  ASSERT_FALSE(j.empty());
  EXPECT_LE(j.at("error_hinf").get<double>(), j.at("bound").get<double>() * (1 + 1e-8));
  EXPECT_GE(j.at("error_hinf").get<double>(), j.at("hsv")[5].get<double>() * (1 - 1e-8));
  const StateSpace red = read_state_space(dir / "r5.yaml");
  EXPECT_EQ(red.inputs(), full.inputs());
  ASSERT_EQ(red.num_outputs(), 11);  // thrust, CT, torque, 4 hub loads, 4 root flap moments
  for (int i = 0; i < red.num_outputs(); ++i)
    EXPECT_GE(find_signal(full.outputs(), red.outputs()[static_cast<size_t>(i)].name), 0);
  j = reduce_json(quoted(avg) + loads + " --order 6 -o " + quoted(dir / "r6.yaml"));
  ASSERT_FALSE(j.empty());
  EXPECT_LT(j.at("error_hinf").get<double>(), 1e-6 * j.at("hsv")[0].get<double>());
  const auto r = test::run_tool("ase-reduce",
                                quoted(avg) + loads + " --order 8 -o " + quoted(dir / "r8.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("larger than the minimal order 6"));
  EXPECT_FALSE(fs::exists(dir / "r8.yaml"));
}

// The same rotor with no hub springs: the hub translations are rigid-body modes (poles at 0).
// They go to the exact part without any instability error, and the rest is reduced.
TEST(AseReducePlants, FreeHubRotorRigidBodyModes) {
  const fs::path dir = test::temp_dir(), model = dir / "free_hub.yaml";
  std::string text = test::read_text(test::source_dir() / "models/ground_resonance/rotor.yaml");
  text = std::regex_replace(text, std::regex("spring_(x|y): 1.5e6"), "spring_$1: 0.0");
  std::ofstream(model) << text;
  const fs::path avg = averaged_rotor(model, dir);
  const auto j = reduce_json(quoted(avg) + " --tol 1e-3 -o " + quoted(dir / "r.yaml"));
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j.at("num_unstable"), 2);  // hub_x and hub_y at 0
  EXPECT_LT(j.at("order").get<int>(), 20);
  EXPECT_LE(j.at("error_hinf").get<double>(), j.at("bound").get<double>() * (1 + 1e-8) + 1e-12);
}

}  // namespace
}  // namespace ase
