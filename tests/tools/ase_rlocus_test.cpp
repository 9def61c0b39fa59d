// ase-rlocus end to end against its library call (analysis/root_locus.hpp): the CSV tables
// (branches, crossings, zeros sidecars) read with split_csv_line, the columns named by the swept
// parameter, the grid values exact, crossings and refinement points marked in the table, and
// the crossing rows equal to gain_root_locus()'s.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "asekit/analysis/root_locus.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/io/text_fields.hpp"
#include "support/test_support.hpp"

namespace ase::test {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return k;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Csv read_csv(const std::filesystem::path& file) {
  Csv c;
  std::istringstream in(read_text(file));
  std::string line;
  std::vector<std::string> f;
  while (std::getline(in, line)) {
    EXPECT_FALSE(line.empty() || line[0] == '#') << file << ": '" << line << "'";
    EXPECT_TRUE(split_csv_line(line, f)) << line;
    if (c.header.empty()) {
      c.header = f;
    } else {
      c.rows.push_back(f);
    }
    EXPECT_EQ(f.size(), c.header.size()) << line;
  }
  return c;
}

std::string two_dof() {
  return (source_dir() / "models/two_dof_oscillator/two_dof_oscillator.yaml").string();
}

TEST(AseRlocus, GainLocusTablesMatchTheLibraryCall) {
  const auto dir = temp_dir();
  const auto r = run_tool("ase-rlocus", two_dof() +
                                            " --sweep gain=0:0.05:1 --feedback 'vel2->force2' "
                                            "-o " +
                                            (dir / "locus.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv b = read_csv(dir / "locus.csv");
  const Csv c = read_csv(dir / "locus.crossings.csv");
  const Csv z = read_csv(dir / "locus.zeros.csv");
  // The parameter column is named by the parameter; points are marked.
  EXPECT_THAT(b.header, ElementsAre("gain", "point", "branch", "real", "imag", "freq_hz", "damping",
                                    "dominant_states"));
  EXPECT_THAT(c.header, ElementsAre("parameter", "value", "branch", "branch_name", "freq_hz",
                                    "omega", "direction", "kind", "bracket_low", "bracket_high"));
  EXPECT_THAT(z.header, ElementsAre("real", "imag", "freq_hz", "damping"));

  // The library call the tool makes.
  const StateSpace plant = read_state_space(two_dof());
  const SweepRange range = parse_sweep_range("gain=0:0.05:1", false, "--sweep");
  const RootLocusResult lib =
      gain_root_locus(plant, parse_feedback("vel2->force2", plant), range, "vel2->force2");
  const auto nb = static_cast<std::size_t>(lib.sweep.eigenvalues.cols());
  ASSERT_GT(nb, 0u);

  // Grid values printed exactly as the decimals of the range: 0, 0.05, 0.1, 0.15, ... 1.
  std::set<std::string> expected_grid;
  expected_grid = {"0", "1"};
  for (int k = 1; k < 20; ++k) {  // 0.05, 0.1, 0.15, ..., 0.95
    std::string t = "0." + std::string(k * 5 < 10 ? "0" : "") + std::to_string(k * 5);
    if (t.back() == '0') t.pop_back();
    expected_grid.insert(t);
  }
  std::set<std::string> grid;
  std::size_t grid_rows = 0, crossing_rows = 0, refined_rows = 0;
  double last = -1.0;
  std::vector<std::vector<std::string>> crossing_lines;
  for (const auto& w : b.rows) {
    const std::string& point = w[b.col("point")];
    ASSERT_TRUE(point == "grid" || point == "refined" || point == "crossing") << point;
    const double g = std::stod(w[0]);
    EXPECT_GE(g, last);  // sweep order, crossings in place
    last = g;
    if (point == "grid") {
      ++grid_rows;
      grid.insert(w[0]);
    }
    if (point == "refined") ++refined_rows;
    if (point == "crossing") {
      ++crossing_rows;
      crossing_lines.push_back(w);
    }
  }
  EXPECT_EQ(grid, expected_grid);
  EXPECT_TRUE(grid.count("0.15"));
  EXPECT_EQ(grid_rows, 21 * nb);
  EXPECT_EQ(refined_rows, (lib.sweep.parameters.size() - 21) * nb);

  // Crossing rows of the branches table and the crossings table equal the library's.
  ASSERT_FALSE(lib.crossings.empty());
  ASSERT_EQ(crossing_rows, lib.crossings.size());
  ASSERT_EQ(c.rows.size(), lib.crossings.size());
  for (std::size_t i = 0; i < lib.crossings.size(); ++i) {
    const AxisCrossing& x = lib.crossings[i];
    EXPECT_EQ(c.rows[i][c.col("parameter")], "gain");
    EXPECT_EQ(std::stod(c.rows[i][c.col("value")]), x.value);
    EXPECT_EQ(std::stoi(c.rows[i][c.col("branch")]), x.branch);
    EXPECT_EQ(std::stod(c.rows[i][c.col("omega")]), x.omega);
    EXPECT_EQ(c.rows[i][c.col("direction")], x.direction > 0 ? "to_unstable" : "to_stable");
    const auto& w = crossing_lines[i];
    EXPECT_EQ(std::stod(w[0]), x.value);
    EXPECT_EQ(std::stoi(w[b.col("branch")]), x.branch);
    EXPECT_EQ(std::stod(w[b.col("real")]), 0.0);
    EXPECT_EQ(std::abs(std::stod(w[b.col("imag")])), x.omega);
    EXPECT_NEAR(std::stod(w[b.col("freq_hz")]), x.omega / (2 * M_PI), 1e-15 * (1 + x.omega));
  }
  EXPECT_THAT(r.err, HasSubstr("becomes unstable"));

  // Zeros: their own table, the library's values.
  const ResultTable& lz = lib.document.table("zeros");
  ASSERT_EQ(z.rows.size(), lz.rows.size());
  for (std::size_t i = 0; i < z.rows.size(); ++i) {
    EXPECT_EQ(std::stod(z.rows[i][0]), std::get<double>(lz.rows[i][0]));
    EXPECT_EQ(std::stod(z.rows[i][1]), std::get<double>(lz.rows[i][1]));
  }
}

TEST(AseRlocus, OperatingSweepColumnIsTheParameterName) {
  // 1 + 7 * 0.1 is 1.7000000000000002 in floating point; the grid value is 1.7.
  const auto r =
      run_tool("ase-rlocus", (source_dir() / "models/typical_section/aeroelastic.yaml").string() +
                                 " --sweep rho=1:0.1:1.8 --at V=80 --dominant 0 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("rho,point,branch,real,imag,", 0), 0u) << r.out.substr(0, 200);
  EXPECT_THAT(r.out, HasSubstr("\n1.7,grid,1,"));
  EXPECT_THAT(r.out, Not(HasSubstr("1.7000000000000002")));
  EXPECT_THAT(r.out, Not(HasSubstr("\n# zeros")));  // no zeros table for an operating point
}

TEST(AseRlocus, OptionsOfTheToolLayer) {
  const auto dir = temp_dir();
  auto r = run_tool("ase-rlocus", two_dof() +
                                      " --sweep gain=0:0.5:1 --feedback 'vel2->force2' --format "
                                      "table -q --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("gain"));
  EXPECT_THAT(r.out, HasSubstr("crossings"));
  r = run_tool("ase-rlocus", two_dof() +
                                 " --sweep gain=0:0.5:1 --feedback 'vel2->force2' --jobs 1 -q -o " +
                                 (dir / "l.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(read_text(dir / "l.json"), HasSubstr("\"tables\""));
  EXPECT_TRUE(r.err.empty()) << r.err;
}

}  // namespace
}  // namespace ase::test
