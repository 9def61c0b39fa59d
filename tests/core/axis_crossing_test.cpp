// The crossing record and table shared by ase-rlocus and ase-flutter (core/axis_crossing.hpp).
#include "asekit/core/axis_crossing.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace ase {
namespace {

TEST(AxisCrossing, OneSchemaWithNamedParameterAndDirection) {
  AxisCrossing up{"V", 136.9, 2, "", 70.0, +1, "", 136.0, 137.0};
  AxisCrossing down{"velocity", 150.0, 1, "torsion", 60.0, -1, "flutter"};
  const ResultTable t = crossing_table({up, down}, "m/s");
  EXPECT_EQ(t.name, "crossings");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.columns[t.column("value")].unit, "m/s");
  EXPECT_EQ(std::get<std::string>(t.rows[0][t.column("parameter")]), "V");
  EXPECT_EQ(std::get<double>(t.rows[0][t.column("value")]), 136.9);
  EXPECT_EQ(std::get<long long>(t.rows[0][t.column("branch")]), 2);
  EXPECT_DOUBLE_EQ(std::get<double>(t.rows[0][t.column("freq_hz")]), 70.0 / (2 * std::numbers::pi));
  EXPECT_EQ(std::get<std::string>(t.rows[0][t.column("direction")]), "to_unstable");
  EXPECT_EQ(std::get<std::string>(t.rows[1][t.column("direction")]), "to_stable");
  EXPECT_TRUE(std::holds_alternative<std::monostate>(t.rows[0][t.column("kind")]));
  EXPECT_EQ(std::get<std::string>(t.rows[1][t.column("kind")]), "flutter");
  EXPECT_EQ(std::get<double>(t.rows[0][t.column("bracket_high")]), 137.0);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(t.rows[1][t.column("bracket_low")]));
}

}  // namespace
}  // namespace ase
