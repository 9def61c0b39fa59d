// analysis/root_locus.hpp: the tables of a gain locus on a plant whose crossing is known in
// closed form. x'' + (0.2 - k) x' + x = 0 under u = k x' (positive feedback): the pair crosses
// the imaginary axis at k = 0.2 with omega = 1; the open loop x'/u = s / (s^2 + 0.2 s + 1) has
// its zero at s = 0.
#include "asekit/analysis/root_locus.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "asekit/analysis/relinearizable.hpp"
#include "asekit/analysis/sweep.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/sweep_range.hpp"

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

// Issue 15, found when tried: a rotor operating-point sweep whose trim failed at one point
// stopped the whole sweep without naming the point. A model that cannot be linearized at
// rotor_speed = 30 (NumericalError, as trim_rotor's "did not converge" is reported) must give
// the other points, the failed one in the table failed_points with the value and the message.
class FailsAtOnePoint : public RelinearizableModel {
 public:
  std::vector<std::string> parameters() const override { return {"rotor_speed"}; }
  OperatingPoint nominal() const override {
    OperatingPoint op;
    op.set("rotor_speed", 10.0, "rad/s");
    return op;
  }
  StateSpace linearize(const OperatingPoint& op) const override {
    const double w = op.require("rotor_speed");
    if (w == 30.0) throw NumericalError("model.yaml: trim did not converge (CT off by 1e-3)");
    Matrix A(2, 2);  // x'' + 0.1 x' + w^2 x = 0: eigenvalues -0.05 +- j sqrt(w^2 - 0.0025)
    A << 0, 1, -w * w, -0.1;
    return StateSpace::without_disturbances(A, Matrix::Zero(2, 1), Matrix::Zero(1, 2),
                                            Matrix::Zero(1, 1), default_signals("x", 2),
                                            default_signals("u", 1), default_signals("y", 1));
  }
};

TEST(RootLocus, OperatingSweepRecordsAFailedPointAndGoesOn) {
  const auto model = std::make_shared<const FailsAtOnePoint>();
  const SweepRange range = parse_sweep_range("rotor_speed=10:10:50", false, "--sweep");
  RootLocusOptions o;
  o.threads = 1;
  o.refine_depth = 0;
  const RootLocusResult r = operating_root_locus(model, range, {}, o);
  EXPECT_THAT(r.sweep.parameters, ElementsAre(10.0, 20.0, 40.0, 50.0));
  ASSERT_EQ(r.sweep.failed.size(), 1u);
  EXPECT_EQ(r.sweep.failed[0].parameter, 30.0);
  EXPECT_THAT(r.sweep.failed[0].message,
              HasSubstr("at rotor_speed = 30: model.yaml: trim did not converge"));
  for (Eigen::Index k = 0; k < r.sweep.eigenvalues.rows(); ++k) {
    const double w = r.sweep.parameters[static_cast<std::size_t>(k)];
    EXPECT_NEAR(std::abs(r.sweep.eigenvalues(k, 0)), w, 1e-9 * w);
  }
  const ResultTable* failed = nullptr;
  for (const ResultTable& t : r.document.tables)
    if (t.name == "failed_points") failed = &t;
  ASSERT_NE(failed, nullptr);
  EXPECT_THAT(names(*failed), ElementsAre("rotor_speed", "point", "error"));
  ASSERT_EQ(failed->rows.size(), 1u);
  EXPECT_EQ(number(*failed, 0, "rotor_speed"), 30.0);
  EXPECT_EQ(text(*failed, 0, "point"), "grid");
  EXPECT_THAT(text(*failed, 0, "error"), HasSubstr("CT off by 1e-3"));
  EXPECT_THAT(r.summary(), HasSubstr("1 point(s) failed"));
  EXPECT_THAT(r.summary(), HasSubstr("at rotor_speed = 30"));
}

TEST(RootLocus, FailedFirstPointAndAllPointsFailed) {
  const auto model = std::make_shared<const FailsAtOnePoint>();
  RootLocusOptions o;
  o.threads = 2;
  const RootLocusResult r = operating_root_locus(
      model, parse_sweep_range("rotor_speed=30:10:60", false, "--sweep"), {}, o);
  EXPECT_EQ(r.sweep.parameters.front(), 40.0);
  ASSERT_EQ(r.sweep.failed.size(), 1u);
  EXPECT_THAT(
      [&] {
        operating_root_locus(model, parse_sweep_range("rotor_speed=30:10:30", false, "--sweep"), {},
                             o);
      },
      ::testing::ThrowsMessage<NumericalError>(HasSubstr("at rotor_speed = 30")));
  // The sweep engine alone: without skip_failed_points the error propagates as before.
  const auto a_of_p = operating_point_state_matrix(model, "rotor_speed");
  EXPECT_THROW(sweep_eigenvalues(a_of_p, {20.0, 30.0, 40.0}), NumericalError);
  SweepOptions so;
  so.skip_failed_points = true;
  const SweepResult s = sweep_eigenvalues(a_of_p, {40.0, 30.0, 20.0, 10.0}, so);
  EXPECT_THAT(s.parameters, ElementsAre(40.0, 20.0, 10.0));
  ASSERT_EQ(s.failed.size(), 1u);
  EXPECT_FALSE(s.failed[0].refinement);
}

}  // namespace
}  // namespace ase
