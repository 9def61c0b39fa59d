// analysis/root_locus.hpp: the tables of a gain locus on a plant whose crossing is known in
// closed form. x'' + (0.2 - k) x' + x = 0 under u = k x' (positive feedback): the pair crosses
// the imaginary axis at k = 0.2 with omega = 1; the open loop x'/u = s / (s^2 + 0.2 s + 1) has
// its zero at s = 0.
#include "asekit/analysis/root_locus.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "asekit/core/error.hpp"

namespace ase {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

StateSpace oscillator() {
  Matrix A(2, 2), B(2, 1), C(1, 2), D = Matrix::Zero(1, 1);
  A << 0, 1, -1, -0.2;
  B << 0, 1;
  C << 0, 1;
  return StateSpace::without_disturbances(A, B, C, D, default_signals("x", 2),
                                          default_signals("u", 1), default_signals("y", 1));
}

std::vector<std::string> names(const ResultTable& t) {
  std::vector<std::string> n;
  for (const auto& c : t.columns) n.push_back(c.name);
  return n;
}

const std::string& text(const ResultTable& t, std::size_t row, const char* column) {
  return std::get<std::string>(t.rows[row][t.column(column)]);
}
double number(const ResultTable& t, std::size_t row, const char* column) {
  return std::get<double>(t.rows[row][t.column(column)]);
}

TEST(RootLocus, CrossingRowInSweepOrderBothDirections) {
  const StateSpace plant = oscillator();
  for (const char* sweep : {"gain=0:0.15:0.6", "gain=0.6:-0.15:0"}) {
    const bool up = std::string(sweep).rfind("gain=0:", 0) == 0;
    RootLocusOptions o;
    o.dominant = 0;
    o.threads = 1;
    const RootLocusResult r = gain_root_locus(
        plant, default_gain_loop(plant), parse_sweep_range(sweep, false, "--sweep"), "y1->u1", o);
    const ResultTable& b = r.document.table("branches");
    EXPECT_THAT(names(b), ElementsAre("gain", "point", "branch", "real", "imag", "freq_hz",
                                      "damping", "dominant_states"));
    ASSERT_EQ(r.crossings.size(), 1u) << sweep;
    EXPECT_NEAR(r.crossings[0].value, 0.2, 1e-9);
    EXPECT_NEAR(r.crossings[0].omega, 1.0, 1e-9);
    EXPECT_EQ(r.crossings[0].direction, up ? 1 : -1);
    EXPECT_EQ(r.crossings[0].parameter, "gain");
    // Grid rows (5 values x 2 branches, exact decimals) and one crossing row between 0.15 and
    // 0.3 (increasing) or 0.3 and 0.15 (decreasing).
    std::size_t crossing_row = 0, grid = 0;
    for (std::size_t i = 0; i < b.rows.size(); ++i) {
      if (text(b, i, "point") == "crossing") crossing_row = i;
      if (text(b, i, "point") == "grid") ++grid;
    }
    EXPECT_EQ(grid, 10u);
    ASSERT_GT(crossing_row, 0u);
    EXPECT_EQ(number(b, crossing_row - 1, "gain"), up ? 0.15 : 0.3);
    EXPECT_EQ(number(b, crossing_row + 1, "gain"), up ? 0.3 : 0.15);
    EXPECT_EQ(number(b, crossing_row, "gain"), r.crossings[0].value);
    EXPECT_EQ(number(b, crossing_row, "real"), 0.0);
    EXPECT_EQ(number(b, crossing_row, "imag"), r.crossings[0].omega);
    EXPECT_EQ(number(b, crossing_row, "damping"), 0.0);
    // The crossings table (core/axis_crossing.hpp) and the zeros table.
    const ResultTable& c = r.document.table("crossings");
    ASSERT_EQ(c.rows.size(), 1u);
    EXPECT_EQ(text(c, 0, "direction"), up ? "to_unstable" : "to_stable");
    const ResultTable& z = r.document.table("zeros");
    ASSERT_EQ(z.rows.size(), 1u);
    EXPECT_NEAR(number(z, 0, "real"), 0.0, 1e-12);
  }
}

TEST(RootLocus, FeedbackTextAndErrors) {
  const StateSpace plant = oscillator();
  const GainLoop loop = parse_feedback("y1->u1:-2", plant);
  EXPECT_EQ(loop.K(0, 0), -2.0);
  EXPECT_EQ(feedback_label("", default_gain_loop(plant)), "y1->u1");
  try {
    parse_feedback("y2->u1", plant);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("y2"));
  }
  EXPECT_THROW(parse_feedback("y1,u1", plant), InputError);
  RootLocusOptions o;
  o.continuation = true;
  o.track = 1;
  EXPECT_THROW(
      gain_root_locus(plant, loop, parse_sweep_range("gain=0:1:2", false, "--sweep"), "", o),
      InputError);
}

}  // namespace
}  // namespace ase
