// ase-simulate as a tool: its CSV is the library's history (rotor/rotor_simulation.hpp) digit
// for digit; a collective step from the trimmed hover orbit raises the flap response with the
// sign of the step (more pitch, more lift, more coning); bad input exits 2.
#include <gtest/gtest.h>

#include <sstream>

#include "asekit/io/number_format.hpp"
#include "asekit/io/text_fields.hpp"
#include "asekit/rotor/rotor_simulation.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

const std::string kRotor = "models/rotor_flap_hover/rotor.yaml";

TEST(AseSimulate, CsvIsTheLibraryHistory) {
  const auto dir = test::temp_dir();
  const std::string model = (test::source_dir() / kRotor).string();
  const auto r = test::run_tool(
      "ase-simulate", model + " --time 0.3 --input theta0=0.01 -q -o " + (dir / "h.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // -q
  RotorSimulationOptions o;
  o.duration = 0.3;
  o.steps = {{"theta0", 0.01}};
  const RotorSimulation want = simulate_rotor(read_rotor_spec(model), o);
  std::istringstream in(test::read_text(dir / "h.csv"));
  std::string line;
  std::vector<std::string> f;
  ASSERT_TRUE(std::getline(in, line));
  ASSERT_TRUE(split_csv_line(line, f));
  ASSERT_EQ(f.size(), want.history.columns.size());
  EXPECT_EQ(f[0], "time");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ASSERT_LT(rows, want.history.rows.size());
    ASSERT_TRUE(split_csv_line(line, f));
    for (std::size_t j = 0; j < f.size(); ++j)
      EXPECT_EQ(f[j], format_double(std::get<double>(want.history.rows[rows][j])))
          << "row " << rows << ", column " << want.history.columns[j].name;
    ++rows;
  }
  EXPECT_EQ(rows, want.history.rows.size());
  EXPECT_GT(rows, 10u);
}

TEST(AseSimulate, CollectiveStepRaisesTheFlapResponse) {
  const RotorSpec spec = read_rotor_spec(test::source_dir() / kRotor);
  RotorSimulationOptions o;
  o.duration = 1.0;
  const RotorSimulation base = simulate_rotor(spec, o);
  o.steps = {{"theta0", 0.01}};
  const RotorSimulation step = simulate_rotor(spec, o);
  // On the trimmed orbit the unstepped run stays periodic: the first state returns to its start
  // value after whole revolutions; the step moves it, and upward for a collective increase.
  const ResultTable& b = base.history;
  const ResultTable& s = step.history;
  ASSERT_EQ(b.rows.size(), s.rows.size());
  const std::size_t last = b.rows.size() - 1;
  const double b0 = std::get<double>(b.rows[0][1]), bl = std::get<double>(b.rows[last][1]);
  const double sl = std::get<double>(s.rows[last][1]);
  EXPECT_GT(std::abs(sl - bl), 1e-3 * std::max(1e-6, std::abs(b0)));
  EXPECT_GT(sl - bl, 0.0) << b.columns[1].name;
}

TEST(AseSimulate, UnknownStepNameExitsTwoNamingTheSignals) {
  const auto r = test::run_tool(
      "ase-simulate", (test::source_dir() / kRotor).string() + " --time 0.1 --input thetaX=1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'thetaX' is neither an input nor a disturbance"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("theta0"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ase
