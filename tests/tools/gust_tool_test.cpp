// ase-gust end to end: JSON fields, CSV columns, discrete gusts, study files and the error
// paths (exit status 2 with a message naming the problem).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace ase::test {
namespace {

const std::string kModel =
    "'" + (source_dir() / "models/two_dof_oscillator/two_dof_oscillator.yaml").string() + "'";

TEST(GustTool, JsonHasPerOutputStatistics) {
  const auto cov = temp_dir() / "cov.csv";
  const auto r = run_tool("ase-gust", kModel +
                                          " --velocity 100 --scale-length 50 --spectrum dryden "
                                          "--format json --covariance '" +
                                          cov.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["tool"], "ase-gust");
  EXPECT_EQ(j["metadata"]["spectrum"], "dryden");
  const auto& rows = j["tables"]["rms"]["rows"];
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& o : rows) {
    for (const char* k : {"output", "rms", "abar", "n0", "method"}) EXPECT_TRUE(o.contains(k)) << k;
    EXPECT_EQ(o["method"], "lyapunov");
    EXPECT_LT(o["rms_rel_diff"].get<double>(), 1e-6);
  }
  // --covariance: covariance rows then correlation rows, one column per output.
  const std::string text = read_text(cov);
  EXPECT_EQ(text.substr(0, text.find('\n')), "kind,output,disp1,vel2,acc2");
  int lines = 0;
  for (char c : text) lines += c == '\n';
  EXPECT_EQ(lines, 1 + 2 * 3);
  EXPECT_NE(text.find("\ncorrelation,vel2,"), std::string::npos) << text;
}

TEST(GustTool, CsvColumnsAndDiscreteGusts) {
  auto r = run_tool("ase-gust", kModel + " --velocity 100 --outputs disp1 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')),
            "output,unit,rms,abar,n0,rate_rms,method,rms_lyapunov,rms_frequency,rms_rel_diff");
  r = run_tool("ase-gust",
               kModel + " --velocity 100 --discrete --gradients 9,50,107 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["tables"]["cases"]["rows"].size(), 3u * 3u);  // outputs x gradient lengths
  EXPECT_EQ(j["tables"]["peaks"]["rows"].size(), 3u);
  EXPECT_EQ(j["metadata"]["u_ref"], "17.07");
}

TEST(GustTool, BadInputExitsTwoWithAMessage) {
  auto r = run_tool("ase-gust", kModel + " --scale-length 50");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("velocity"), std::string::npos) << r.err;
  r = run_tool("ase-gust", kModel + " --velocity 100 --outputs disp9");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("disp1"), std::string::npos) << r.err;  // close match listed
  r = run_tool("ase-gust", kModel + " --velocity 100 --gust-input force3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("closest: 'force1', 'force2'"), std::string::npos) << r.err;
  // An unstable plant (eigenvalues 0.02 +- 1.9999i) is refused by both methods, naming them.
  const auto unstable = temp_dir() / "unstable.json";
  {
    std::ofstream f(unstable);
    f << R"({"asekit": 1, "kind": "state_space", "matrices": {"A": [[0, 1], [-4, 0.04]],)"
      << R"( "B": [[0], [1]], "G": [[0], [1]], "C": [[1, 0]], "D": [[0]], "H": [[0]]}})";
  }
  for (const std::string method : {"lyapunov", "frequency", "both"}) {
    r = run_tool("ase-gust", unstable.string() + " --velocity 100 --method " + method);
    EXPECT_EQ(r.exit_code, 2) << method;
    EXPECT_NE(r.err.find("not asymptotically stable"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("0.02+1.9999j"), std::string::npos) << r.err;
    // A fluttering plant is not told to remove rigid-body states (the former advice).
    EXPECT_NE(r.err.find("unstable at this condition (flutter"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("RMS response is undefined"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("--exclude-states"), std::string::npos) << r.err;
  }
}

TEST(GustTool, StudyTableAndFileErrors) {
  const auto dir = temp_dir();
  {
    std::ofstream f(dir / "study.yaml");
    f << "plants: ["
      << (source_dir() / "models/two_dof_oscillator/two_dof_oscillator.yaml").string()
      << "]\nspectra: [dryden, vonkarman]\nscale_lengths: [50, 762]\nvelocities: [80, 120]\n"
         "outputs: disp1\n";
  }
  auto r =
      run_tool("ase-gust", "--study '" + (dir / "study.yaml").string() + "' --quiet --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int lines = 0;
  for (char c : r.out) lines += c == '\n';
  EXPECT_EQ(lines, 1 + 2 * 2 * 2);
  EXPECT_EQ(r.out.substr(0, r.out.find(',', 0)), "case");
  {
    std::ofstream f(dir / "bad.yaml");
    f << "plants: [x.yaml]\nscale_lengths: [50, -3]\n";
  }
  r = run_tool("ase-gust", "--study '" + (dir / "bad.yaml").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:2:21: key '/scale_lengths/1': found -3, expected a positive "
                       "number"),
            std::string::npos)
      << r.err;
  {
    std::ofstream f(dir / "typo.yaml");
    f << "plants: [x.yaml]\nscale_length: 50\nvelocitys: [1]\n";
  }
  r = run_tool("ase-gust", "--study '" + (dir / "typo.yaml").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("typo.yaml:3:1: key '/velocitys': found an unknown key, expected one of"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("velocities"), std::string::npos) << r.err;
}

// A first-order plant x' = -2 x + wg + 0.25 wg', y = x, at V = 100 m/s. Its gust-rate column
// folds into the gust velocity: z = x - 0.25 wg gives z' = -2 z + 0.5 wg, y = z + 0.25 wg.
std::string write_plant(const std::filesystem::path& dir, const std::string& name,
                        const std::string& disturbances, const std::string& G,
                        const std::string& H) {
  const auto path = dir / name;
  std::ofstream f(path);
  f << R"({"asekit": 1, "kind": "state_space", "operating_point": {"parameters": {"V": 100}},)"
    << R"( "disturbances": )" << disturbances << R"(, "outputs": ["y"],)"
    << R"( "matrices": {"A": [[-2]], "G": )" << G << R"(, "C": [[1]], "H": )" << H << "}}";
  return "'" + path.string() + "'";
}

double rms_of(const std::string& out) {
  const auto j = nlohmann::json::parse(out);
  return j["tables"]["rms"]["rows"][0]["rms"].get<double>();
}

TEST(GustTool, GustRateColumnIsPartOfTheGust) {
  // Before: --gust-input wg dropped the wg_rate column silently (rms of x' = -2 x + wg).
  const auto dir = temp_dir();
  const std::string with_rate =
      write_plant(dir, "rate.json", R"(["wg", "wg_rate"])", "[[1, 0.25]]", "[[0, 0]]");
  const std::string folded = write_plant(dir, "folded.json", R"(["wg"])", "[[0.5]]", "[[0.25]]");
  const std::string opts = " --spectrum dryden --scale-length 50 --method lyapunov --format json";
  for (const std::string input : {"", " --gust-input wg"}) {
    const auto a = run_tool("ase-gust", with_rate + opts + input);
    ASSERT_EQ(a.exit_code, 0) << a.err;
    const auto b = run_tool("ase-gust", folded + opts);
    ASSERT_EQ(b.exit_code, 0) << b.err;
    EXPECT_NEAR(rms_of(a.out), rms_of(b.out), 1e-12 * rms_of(b.out)) << input;
    EXPECT_EQ(nlohmann::json::parse(a.out)["metadata"]["gust_derivatives"], "wg_rate");
  }
}

TEST(GustTool, TurbulenceSpeedOtherThanPlantVIsANote) {
  // Before: --velocity 150 on a plant linearized at V = 100 passed without a word.
  const auto dir = temp_dir();
  const std::string plant = write_plant(dir, "v100.json", R"(["wg"])", "[[1]]", "[[0]]");
  auto r = run_tool("ase-gust", plant + " --velocity 150 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("note: " + dir.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("V = 150 m/s differs from the plant's operating-point airspeed V = 100"),
            std::string::npos)
      << r.err;
  EXPECT_NE(nlohmann::json::parse(r.out)["metadata"]["note"].get<std::string>().find("differs"),
            std::string::npos);
  r = run_tool("ase-gust", plant + " --velocity 150 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  r = run_tool("ase-gust", plant + " --velocity 100");  // the plant's own V: no note
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("note"), std::string::npos) << r.err;
}

TEST(GustTool, StudyLinearizesModelFilesAtItsOperatingPoints) {
  // Before: a study could not list operating points (at:) for a model-file plant.
  const auto dir = temp_dir();
  const std::string model = (source_dir() / "models/typical_section/aeroelastic.yaml").string();
  {
    std::ofstream f(dir / "points.yaml");
    f << "plants: [" << model << "]\nat: [\"V=60\", \"V=80,altitude=2000\", \"V=120\"]\n"
      << "spectrum: dryden\nscale_length: 50\ngust_input: gust\noutputs: trailing_edge_disp\n";
  }
  auto r =
      run_tool("ase-gust", "--study '" + (dir / "points.yaml").string() + "' --format json -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = nlohmann::json::parse(r.out)["tables"]["cases"]["rows"];
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1]["at"], "V=80,altitude=2000");
  // Above the flutter speed the row says so (formerly: "Remove rigid-body states with
  // --exclude-states").
  const std::string error = rows[2]["error"].get<std::string>();
  EXPECT_NE(error.find("unstable at this condition (flutter"), std::string::npos) << error;
  EXPECT_EQ(error.find("--exclude-states"), std::string::npos) << error;
  EXPECT_EQ(rows[1]["velocity"], 80.0);  // the turbulence speed is the operating point's V
  // Each row is the single run at that operating point.
  const std::string single =
      " --spectrum dryden --scale-length 50 --gust-input gust "
      "--outputs trailing_edge_disp --format json -q --at ";
  for (std::size_t k = 0; k < 2; ++k) {
    const auto one =
        run_tool("ase-gust", "'" + model + "'" + single + rows[k]["at"].get<std::string>());
    ASSERT_EQ(one.exit_code, 0) << one.err;
    EXPECT_EQ(rms_of(one.out), rows[k]["rms"].get<double>()) << k;
  }
}

}  // namespace
}  // namespace ase::test
