// The bundled elastic-blade rotor (models/rotor_elastic_hover) trims, linearizes and goes through
// ase-periodic from the command line (issue 7, "Done when"). In hover the rotor is isotropic, so
// the averaged MBC model is exact: the cyclic modes are the collective ones shifted by -+Omega,
// the collective lag mode lies at the rotating lag frequency (11.421 rad/s, NREL/TP-500-35328
// Table 7; little aerodynamic damping in lag) and the collective flap mode's |lambda| near the
// rotating first flap mode (7.360 rad/s, Table 6) raised slightly by the aerodynamic stiffness.
#include <gtest/gtest.h>

#include <complex>
#include <nlohmann/json.hpp>

#include "support/result_json.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

TEST(RotorElasticTools, TrimLinearizeAndPeriodic) {
  const auto model = test::source_dir() / "models/rotor_elastic_hover/rotor.yaml";
  const auto dir = test::temp_dir();
  const auto trim = test::run_tool("ase-trim", "--format json " + model.string());
  ASSERT_EQ(trim.exit_code, 0) << trim.err;
  const auto j = nlohmann::json::parse(trim.out);
  ASSERT_EQ(j["metadata"]["converged"], "true");
  EXPECT_NEAR(test::table_row(j, "targets", "output", "CT")["value"].get<double>(), 0.005, 1e-8);
  const double theta0 =
      test::table_row(j, "trim_variables", "variable", "theta0")["value"].get<double>();
  EXPECT_GT(theta0, 0.1);
  EXPECT_LT(theta0, 0.3);
  // thrust bends the blades up
  EXPECT_GT(test::table_row(j, "harmonics", "state", "flap1_1")["mean"].get<double>(), 0.0);

  const auto lin = test::run_tool(
      "ase-linearize", model.string() + " --azimuths 12 -o " + (dir / "p.yaml").string());
  ASSERT_EQ(lin.exit_code, 0) << lin.err;
  const auto per = test::run_tool("ase-periodic", (dir / "p.yaml").string() +
                                                      " --mbc --average --format json --modes " +
                                                      (dir / "modes.json").string());
  ASSERT_EQ(per.exit_code, 0) << per.err;
  const auto doc = nlohmann::json::parse(test::read_text(dir / "modes.json"));
  const auto& modes = doc.at("tables").at("modes").at("rows");
  auto find = [&](const std::string& dofs) {
    for (const auto& m : modes)
      if (m["dominant_dofs"].get<std::string>().rfind(dofs, 0) == 0)
        return std::complex<double>(m["real"].get<double>(), m["imag"].get<double>());
    ADD_FAILURE() << "no mode " << dofs;
    return std::complex<double>();
  };
  const double Om = 6.0;
  const auto lag0 = find("lag1.collective"), lag_r = find("lag1.cyclic1 regressive");
  const auto flap0 = find("flap1.collective"), flap_p = find("flap1.cyclic1 progressive");
  EXPECT_NEAR(lag0.imag(), 11.421, 0.01 * 11.421);
  EXPECT_NEAR(lag_r.imag(), lag0.imag() - Om, 1e-6);
  EXPECT_NEAR(lag_r.real(), lag0.real(), 1e-6);
  EXPECT_NEAR(flap_p.imag(), flap0.imag() + Om, 1e-6);
  EXPECT_NEAR(std::abs(flap0), 7.360, 0.05 * 7.360);
  EXPECT_LT(flap0.real(), -0.3 * std::abs(flap0));  // Lock number about 10: strong flap damping
}

}  // namespace
}  // namespace ase
