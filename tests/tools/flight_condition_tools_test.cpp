// One operating-point table (aeroelastic/flight_parameters.hpp) behind every tool that takes a
// flight condition: the same --at gives the very same plant (bit for bit) from ase-linearize
// (by name or alias), from the re-linearizer of ase-rlocus and ase-tune, and the same
// eigenvalues from ase-rlocus and ase-flutter; plus the defects the table replaced, and
// freq_hz with one definition in ase-flutter and ase-rlocus.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <nlohmann/json.hpp>

#include "asekit/analysis/eigen_decomposition.hpp"
#include "asekit/core/frequency_damping.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/kinds/model_kinds.hpp"
#include "support/test_support.hpp"

namespace ase::test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using cd = std::complex<double>;

std::string typical_section() {
  return (source_dir() / "models/typical_section/aeroelastic.yaml").string();
}

void expect_same_matrices(const StateSpace& a, const StateSpace& b, const std::string& what) {
  EXPECT_EQ(a.A(), b.A()) << what;
  EXPECT_EQ(a.B(), b.B()) << what;
  EXPECT_EQ(a.G(), b.G()) << what;
  EXPECT_EQ(a.C(), b.C()) << what;
  EXPECT_EQ(a.D(), b.D()) << what;
  EXPECT_EQ(a.H(), b.H()) << what;
}

std::vector<cd> sorted(std::vector<cd> v) {
  std::sort(v.begin(), v.end(), [](cd x, cd y) {
    return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
  });
  return v;
}

/// The eigenvalues as the sweep engine computes them (dgebal, dgehrd, dhseqr).
std::vector<cd> engine_eigenvalues(const Matrix& A) {
  const ComplexVector v = HessenbergEigenvalues(A).values();
  return sorted({v.data(), v.data() + v.size()});
}

StateSpace linearized(const std::string& at, const std::string& extra = "") {
  const auto out = temp_dir() / "plant.mat";
  const auto r =
      run_tool("ase-linearize", typical_section() + " --at " + at + extra + " -o " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return read_state_space(out);
}

TEST(FlightConditionTools, SameAtSamePlantInEveryTool) {
  // ase-linearize used to fail on V with altitude ("Mach = 0") and knew only V, not velocity.
  const StateSpace plant = linearized("V=80,altitude=2000");
  ASSERT_GT(plant.num_states(), 0);
  EXPECT_NEAR(*plant.operating_point().get("rho"), 1.00649, 1e-5);  // ISO 2533 at 2 km
  expect_same_matrices(linearized("velocity=80,altitude=2000"), plant, "alias");
  // The re-linearizer behind ase-rlocus and ase-tune (operating_points: [{velocity: 80, ...}]).
  const auto model = open_relinearizable(typical_section(), "V");
  OperatingPoint at;
  at.set("velocity", 80.0);
  at.set("altitude", 2000.0);
  expect_same_matrices(model->linearize(sweep_point(*model, "V", at, 80.0)), plant, "relinearizer");

  // ase-rlocus at one sweep point: the eigenvalues of that same A, bit for bit.
  const auto rl = run_tool("ase-rlocus", typical_section() +
                                             " --sweep velocity=80:1:80 --at altitude=2000 "
                                             "--dominant 0 --threads 1 --format json -q");
  ASSERT_EQ(rl.exit_code, 0) << rl.err;
  std::vector<cd> rlocus;
  const auto rl_json = nlohmann::json::parse(rl.out);  // (a temporary would dangle in the loop)
  for (const auto& e : rl_json.at("tables").at("branches").at("rows"))
    rlocus.emplace_back(e.at("real").get<double>(), e.at("imag").get<double>());
  EXPECT_EQ(sorted(rlocus), engine_eigenvalues(plant.A()));

  // ase-flutter's state-space sweep uses the aeroelastic state matrix without the actuators:
  // the direct-deflection, open-loop plant of the same condition.
  const StateSpace direct = linearized("V=80,altitude=2000", " --direct-deflection --open-loop");
  const auto fl = run_tool("ase-flutter", typical_section() +
                                              " --method ss --sweep velocity=80:1:80 --at "
                                              "altitude=2000 --format json -q");
  ASSERT_EQ(fl.exit_code, 0) << fl.err;
  std::vector<cd> flutter;
  const auto fl_json = nlohmann::json::parse(fl.out);
  for (const auto& p : fl_json.at("tables").at("points").at("rows"))
    flutter.emplace_back(p.at("real").get<double>(), p.at("imag").get<double>());
  EXPECT_EQ(sorted(flutter), engine_eigenvalues(direct.A()));
}

// ase-gust linearizes a model file at --at by the same table: the gust response of
// `ase-gust MODEL --at ...` is that of the plant file ase-linearize writes for the same values.
TEST(FlightConditionTools, GustAtModelFileIsTheLinearizedPlant) {
  const auto plant = temp_dir() / "gust_plant.mat";
  const auto lin = run_tool("ase-linearize",
                            typical_section() + " --at V=80,altitude=2000 -o " + plant.string());
  ASSERT_EQ(lin.exit_code, 0) << lin.err;
  const std::string common =
      " --gust-input gust --scale-length 50 --spectrum dryden --format json --quiet";
  const auto from_file = run_tool("ase-gust", plant.string() + common);
  ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
  const auto from_model =
      run_tool("ase-gust", typical_section() + " --at velocity=80,altitude=2000" + common);
  ASSERT_EQ(from_model.exit_code, 0) << from_model.err;
  const auto a = nlohmann::json::parse(from_file.out), b = nlohmann::json::parse(from_model.out);
  const auto& rows = a.at("tables").at("rms").at("rows");
  ASSERT_GT(rows.size(), 0u);
  EXPECT_EQ(rows, b.at("tables").at("rms").at("rows"));
  // --at on a plain state-space file is an error, not ignored.
  const auto bad = run_tool("ase-gust", plant.string() + " --at V=90" + common);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--at applies to model files"));
}

TEST(FlightConditionTools, DefectsOfTheFormerParsers) {
  // A Mach with V and altitude no longer replaces V silently: it is an error naming them.
  const auto out = temp_dir() / "plant.mat";
  auto r = run_tool("ase-linearize",
                    typical_section() + " --at V=80,mach=0.3,altitude=2000 -o " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, AllOf(HasSubstr("V = 80"), HasSubstr("mach = 0.3"),
                           HasSubstr("altitude = 2000"), HasSubstr("over-determine")));
  EXPECT_FALSE(std::filesystem::exists(out));
  // Mach with altitude is the matched point V = Mach a(h) in every tool.
  const StateSpace matched = linearized("Mach=0.25,altitude=2000");
  const double a = std::sqrt(1.4 * 287.05287 * (288.15 - 0.0065 * 2000.0));
  EXPECT_NEAR(*matched.operating_point().get("V"), 0.25 * a, 1e-12);
  // The default Mach is the fit's in every path (strip theory: 0), and V alone takes the
  // file's density.
  const StateSpace plain = linearized("V=80");
  EXPECT_EQ(*plain.operating_point().get("Mach"), 0.0);
  EXPECT_EQ(*plain.operating_point().get("rho"), 1.225);
  // Dynamic pressure is a parameter of the table (and "q" its alias) in ase-rlocus too.
  r = run_tool("ase-rlocus",
               typical_section() + " --sweep q=3000:1000:4000 --dominant 0 --format json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto q_json = nlohmann::json::parse(r.out);
  EXPECT_EQ(q_json.at("metadata").at("parameter"), "q");
  const auto& q_rows = q_json.at("tables").at("branches").at("rows");
  EXPECT_EQ(q_rows.front().at("q"), 3000.0);
  EXPECT_EQ(q_rows.back().at("q"), 4000.0);
  r = run_tool("ase-flutter", typical_section() + " --sweep velocity=60:10:80 --at V=70");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("fixed and swept"));
}

// freq_hz is the undamped natural frequency |lambda|/2pi in ase-flutter as in ase-rlocus
// (ase-flutter wrote |Im lambda|/2pi under that name); freq_damped_hz is |Im lambda|/2pi.
TEST(FlightConditionTools, FreqHzHasOneDefinition) {
  const auto r = run_tool(
      "ase-flutter", typical_section() + " --method ss --sweep velocity=80:1:80 --format json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int damped = 0;
  const auto points = nlohmann::json::parse(r.out);
  for (const auto& p : points.at("tables").at("points").at("rows")) {
    const cd l(p.at("real").get<double>(), p.at("imag").get<double>());
    EXPECT_EQ(p.at("freq_hz").get<double>(), std::abs(l) / (2.0 * M_PI));
    EXPECT_EQ(p.at("freq_damped_hz").get<double>(), std::abs(l.imag()) / (2.0 * M_PI));
    EXPECT_EQ(p.at("damping").get<double>(), damping_ratio(l));
    if (l.imag() != 0.0 && l.real() < -1e-3 * std::abs(l)) ++damped;
  }
  EXPECT_GT(damped, 0);  // the two definitions differ on these rows
  const auto csv =
      run_tool("ase-flutter", typical_section() + " --method ss --sweep velocity=80:1:80 -q");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("velocity,branch,freq_hz,freq_damped_hz,damping,real,imag\n", 0), 0u);
  // ase-rlocus at the same point: the same eigenvalues with the same freq_hz.
  const auto rl = run_tool("ase-rlocus",
                           typical_section() + " --sweep V=80:1:80 --dominant 0 --format json -q");
  ASSERT_EQ(rl.exit_code, 0) << rl.err;
  const auto rl_json = nlohmann::json::parse(rl.out);
  for (const auto& e : rl_json.at("tables").at("branches").at("rows")) {
    const cd l(e.at("real").get<double>(), e.at("imag").get<double>());
    EXPECT_EQ(e.at("freq_hz").get<double>(), natural_frequency_hz(l));
  }
}

// PkOptions::interpolation is reachable: --interpolation linear changes the p-k result a little
// (the table is interpolated linearly between its k), spline is the default.
TEST(FlightConditionTools, PkInterpolationOption) {
  auto crossing = [](const std::string& extra) {
    const auto r = run_tool(
        "ase-flutter", typical_section() + " --sweep velocity=90:5:130 --format json -q" + extra);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const auto& c : j.at("tables").at("crossings").at("rows"))
      if (c.at("kind") == "flutter") return c.at("value").get<double>();
    ADD_FAILURE() << "no flutter crossing" << extra;
    return 0.0;
  };
  const double spline = crossing(""), same = crossing(" --interpolation spline");
  const double linear = crossing(" --interpolation linear");
  EXPECT_EQ(spline, same);
  EXPECT_NE(linear, spline);
  // Hodges & Pierce: U_F = 2.17 b omega_alpha = 108.5 m/s within 1 % by either interpolation.
  EXPECT_NEAR(spline, 108.5, 0.01 * 108.5);
  EXPECT_NEAR(linear, 108.5, 0.01 * 108.5);
  auto r = run_tool("ase-flutter",
                    typical_section() + " --sweep velocity=90:5:130 --interpolation cubic");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("expected linear or spline"));
  r = run_tool("ase-flutter",
               typical_section() + " --method ss --sweep velocity=90:5:130 --interpolation linear");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("applies to --method pk"));
}

}  // namespace
}  // namespace ase::test
