// ase-rlocus and ase-response end to end: exit codes, error messages, output columns.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "asekit/io/model_file.hpp"
#include "asekit/io/text_fields.hpp"

#include "support/test_support.hpp"

namespace ase::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string model() {
  return (source_dir() / "models/two_dof_oscillator/two_dof_oscillator.yaml").string();
}

TEST(RlocusTool, CsvColumnsAndCrossingSummary) {
  const auto dir = temp_dir();
  const auto out = dir / "locus.csv";
  const auto r =
      run_tool("ase-rlocus",
               model() + " --sweep gain=0:0.05:1 --feedback 'vel2->force2' -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = read_text(out);
  EXPECT_THAT(text,
              StartsWith("gain,point,branch,real,imag,freq_hz,damping,dominant_states\n0,grid,1,"));
  EXPECT_TRUE(std::filesystem::exists(dir / "locus.crossings.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "locus.zeros.csv"));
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

// ---- operating-point sweeps of a re-linearizable (aeroelastic) model ------------------------

namespace ase::test {
namespace {

std::string goland() { return (source_dir() / "models/goland_wing/aeroelastic.yaml").string(); }

/// Eigenvalues of the state matrix of a model file written by ase-linearize.
std::vector<std::complex<double>> file_eigenvalues(const std::filesystem::path& file) {
  const StateSpace sys = read_state_space(file);
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Matrix>(sys.A()).eigenvalues();
  return {ev.data(), ev.data() + ev.size()};
}

/// Eigenvalues of the grid rows of ase-rlocus's branches table (CSV on stdout: up to the first
/// blank line) whose parameter equals `param` (within 1e-9).
std::vector<std::complex<double>> csv_eigenvalues(const std::string& text, double param) {
  std::vector<std::complex<double>> out;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::string> f;
  while (std::getline(in, line) && !line.empty()) {
    EXPECT_TRUE(split_csv_line(line, f));
    if (f.size() < 5 || f[1] != "grid") continue;
    if (std::abs(std::stod(f[0]) - param) < 1e-9)
      out.emplace_back(std::stod(f[3]), std::stod(f[4]));
  }
  return out;
}

/// Every eigenvalue of `a` has a distinct partner in `b` within `tol` relative (greedy match).
void expect_same_spectrum(std::vector<std::complex<double>> a, std::vector<std::complex<double>> b,
                          double tol) {
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  for (const auto& z : a) {
    auto best = b.begin();
    for (auto it = b.begin(); it != b.end(); ++it)
      if (std::abs(*it - z) < std::abs(*best - z)) best = it;
    EXPECT_LE(std::abs(*best - z), tol * std::max(1.0, std::abs(z))) << z;
    b.erase(best);
  }
}

TEST(RlocusOperatingSweep, VelocitySweepEqualsDirectLinearization) {
  const auto dir = temp_dir();
  const auto r = run_tool("ase-rlocus", goland() + " --sweep V=100:20:140 -q --dominant 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const double V : {100.0, 120.0, 140.0}) {
    const auto plant = dir / ("plant_" + std::to_string(static_cast<int>(V)) + ".yaml");
    const auto l = run_tool("ase-linearize",
                            goland() + " --at V=" + std::to_string(V) + " -o " + plant.string());
    ASSERT_EQ(l.exit_code, 0) << l.err;
    expect_same_spectrum(csv_eigenvalues(r.out, V), file_eigenvalues(plant), 1e-9);
  }
}

TEST(RlocusOperatingSweep, AltitudeSetsIsaDensity) {
  // ISA at 3000 m (ISO 2533): T = 268.65 K, p = 101325 (T/288.15)^(g0/(0.0065 R)), rho = p/(R T).
  const double R = 287.05287, T = 288.15 - 0.0065 * 3000.0;
  const double rho = 101325.0 * std::pow(T / 288.15, 9.80665 / (0.0065 * R)) / (R * T);
  EXPECT_NEAR(rho, 0.909, 0.001);  // tabulated ISA density at 3 km
  const auto dir = temp_dir();
  const auto r =
      run_tool("ase-rlocus", goland() + " --sweep altitude=0:3000:3000 --at V=130 -q --dominant 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plant = dir / "plant.yaml";
  std::ostringstream at;
  at.precision(17);
  at << "V=130,rho=" << rho;
  const auto l =
      run_tool("ase-linearize", goland() + " --at " + at.str() + " -o " + plant.string());
  ASSERT_EQ(l.exit_code, 0) << l.err;
  expect_same_spectrum(csv_eigenvalues(r.out, 3000.0), file_eigenvalues(plant), 1e-8);
}

/// `key` of the first crossing in a JSON document of ase-rlocus (tables.crossings) or ase-flutter
/// (crossings): the one crossing schema, core/axis_crossing.hpp.
double first_crossing(const std::string& json_text, const char* key) {
  const auto j = nlohmann::json::parse(json_text);
  const auto& c = j.contains("tables") ? j["tables"]["crossings"]["rows"] : j.at("crossings");
  EXPECT_GE(c.size(), 1u);
  return c.empty() ? 0.0 : c[0].at(key).get<double>();
}

TEST(RlocusOperatingSweep, GolandFlutterSpeedEqualsAseFlutter) {
  const auto dir = temp_dir();
  const auto r = run_tool("ase-rlocus", goland() + " --sweep V=100:5:160 --format json -o " +
                                            (dir / "rl.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("becomes unstable"));
  const auto f = run_tool("ase-flutter", goland() +
                                             " --sweep velocity=100:5:160 --method ss "
                                             "--format json -q -o " +
                                             (dir / "fl.json").string());
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const double v_rlocus = first_crossing(read_text(dir / "rl.json"), "value");
  const double v_flutter = first_crossing(read_text(dir / "fl.json"), "value");
  // Same engine and state matrix: equal within the crossing tolerance (1e-10 relative).
  EXPECT_NEAR(v_rlocus, v_flutter, 1e-6 * v_flutter);
  // docs/aeroelastic.md: Roger state-space flutter 136.90 m/s, 70.01 rad/s (published 137.2).
  EXPECT_NEAR(v_rlocus, 136.90, 0.02);
  EXPECT_NEAR(first_crossing(read_text(dir / "rl.json"), "omega"), 70.01, 0.05);
}

TEST(RlocusOperatingSweep, ClearErrors) {
  auto r = run_tool("ase-rlocus", goland() + " --sweep altitude=0:1000:2000");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("needs the airspeed V"));
  r = run_tool("ase-rlocus", goland() + " --sweep V=100:10:120 --at foo=1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("'foo': the model exposes V, rho, altitude, Mach"));
  // (q is the dynamic pressure of the operating-point table now: a parameter of the model.)
  r = run_tool("ase-rlocus", goland() + " --sweep thrust=1:1:2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("cannot sweep 'thrust'"));
  r = run_tool("ase-rlocus", goland() + " --sweep altitude=0:1000:2000 --at V=150,rho=1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("give one of them"));
  r = run_tool("ase-rlocus", goland() + " --sweep V=160:5:100");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("points away from STOP"));
}

}  // namespace
}  // namespace ase::test

// ---- ase-rlocus --study ---------------------------------------------------------------------

namespace ase::test {
namespace {

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(RlocusStudy, GridOfFlightConditionsOneTidyTable) {
  const auto dir = temp_dir();
  {
    std::ofstream f(dir / "study.yaml");
    f << "models: [" << goland() << "]\nsweep: V=100:5:200\nat:\n  altitude: [0, 3000, 30000]\n";
  }
  const auto r = run_tool("ase-rlocus", "--study " + (dir / "study.yaml").string() +
                                            " --jobs 2 -o " + (dir / "table.csv").string());
  ASSERT_EQ(r.exit_code, 1) << r.err;  // a failed case: the table is written, the exit is 1
  EXPECT_THAT(r.err, HasSubstr("3 cases"));
  EXPECT_THAT(r.err, HasSubstr("1 of 3 cases failed"));
  const auto rows = csv_rows(read_text(dir / "table.csv"));
  ASSERT_GE(rows.size(), 4u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"case", "model", "altitude", "parameter", "row",
                                               "branch", "value", "real", "imag", "freq_hz",
                                               "damping", "direction", "error"}));
  double v0 = 0, v3000 = 0;
  int least = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& w = rows[i];
    ASSERT_EQ(w.size(), rows[0].size()) << i;
    EXPECT_EQ(w[3], "V");
    if (w[4] == "crossing" && w[11] == "to_unstable") (w[2] == "0" ? v0 : v3000) = std::stod(w[6]);
    if (w[4] == "least_damped") ++least;
    if (w[2] == "30000") {  // outside the ISA range of lib/aeroelastic/atmosphere (0..20 km)
      EXPECT_EQ(w[4], "error");
      EXPECT_THAT(w[12], HasSubstr("30000"));
    }
  }
  EXPECT_EQ(least, 2);
  // Sea-level ISA density is the file's 1.225: the Roger SS flutter speed 136.90 m/s.
  EXPECT_NEAR(v0, 136.90, 0.02);
  // At 3000 m (rho = 0.909) the same dynamic pressure needs a higher true airspeed.
  EXPECT_GT(v3000, v0 * 1.05);
  // The 3000 m case equals a single run at that altitude.
  const auto one = run_tool("ase-rlocus", goland() +
                                              " --sweep V=100:5:200 --at altitude=3000 "
                                              "--format json -q --dominant 0");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_NEAR(first_crossing(one.out, "value"), v3000, 1e-9 * v3000);
}

TEST(RlocusStudy, GainStudyJsonAndErrors) {
  const auto dir = temp_dir();
  {
    std::ofstream f(dir / "study.yaml");
    f << "models: " << model() << "\nsweep: gain=0:0.05:1\nfeedback: ['vel2->force2', "
      << "'disp1->force2', 'vel1->force1']\n";
  }
  auto r = run_tool("ase-rlocus", "--study " + (dir / "study.yaml").string() + " --format json -q");
  // Before: exit 0 although a case failed. The table is written, and the exit status is 1 like
  // ase-study's, so that a script notices.
  ASSERT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("1 of 3 cases failed"));
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["metadata"].at("cases"), "3");
  EXPECT_EQ(j["metadata"].at("failed"), "1");
  EXPECT_EQ(j["metadata"].at("parameter"), "gain");
  const auto& rows = j["tables"]["cases"]["rows"];
  for (const auto& row : rows) {
    EXPECT_TRUE(row.contains("feedback"));
    if (row.at("case") == 3) {  // unknown output: the row names the close matches
      EXPECT_EQ(row.at("row"), "error");
      EXPECT_THAT(row.at("error").get<std::string>(), HasSubstr("closest: 'vel2'"));
    } else {
      EXPECT_TRUE(row.contains("damping"));
    }
  }
  // The crossing of the first case equals the single run's.
  const auto one = run_tool("ase-rlocus", model() +
                                              " --sweep gain=0:0.05:1 --feedback "
                                              "'vel2->force2' --format json -q");
  ASSERT_EQ(one.exit_code, 0);
  bool found = false;
  for (const auto& row : rows)
    if (row["case"] == 1 && row["row"] == "crossing") {
      EXPECT_NEAR(row["value"].get<double>(), first_crossing(one.out, "value"), 1e-12);
      found = true;
      break;
    }
  EXPECT_TRUE(found);
  {
    std::ofstream f(dir / "typo.yaml");
    f << "models: " << model() << "\nsweep: gain=0:0.05:1\nfedback: x\n";
  }
  r = run_tool("ase-rlocus", "--study " + (dir / "typo.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("typo.yaml:3:1: key '/fedback': found an unknown key, expected "
                               "one of asekit, kind, models"));
  EXPECT_THAT(r.err, HasSubstr("feedback"));
  {
    std::ofstream f(dir / "zero.yaml");
    f << "models: " << model() << "\nsweep: gain=0:0:1\n";
  }
  r = run_tool("ase-rlocus", "--study " + (dir / "zero.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("STEP is zero"));
  r = run_tool("ase-rlocus", model() + " --study " + (dir / "study.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace ase::test
