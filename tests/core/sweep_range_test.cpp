// The shared range and operating-point parsers of the tools (core/sweep_range.hpp,
// core/operating_point.hpp): START:STEP:STOP, START:STOP:N and name=value lists.
#include "asekit/core/sweep_range.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "asekit/core/error.hpp"
#include "asekit/core/operating_point.hpp"

namespace ase {
namespace {

using ::testing::HasSubstr;

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(SweepRange, LinearEndsExactlyOnStop) {
  const auto v = parse_sweep_range("gain=0:0.1:1", false, "--sweep").values();
  ASSERT_EQ(v.size(), 11u);
  EXPECT_EQ(v.front(), 0.0);
  EXPECT_EQ(v.back(), 1.0);
  EXPECT_NEAR(v[3], 0.3, 1e-15);
  const auto down = parse_sweep_range("k=0:-0.5:-2", false, "--sweep");
  EXPECT_EQ(down.name, "k");
  EXPECT_EQ(down.values().size(), 5u);
}

// Found when tried: 0:0.05:1 gave 0.15000000000000002 (0 + 3 * 0.05) in the locus CSV.
TEST(SweepRange, DecimalGridValuesAreExact) {
  const auto v = parse_sweep_range("gain=0:0.05:1", false, "--sweep").values();
  ASSERT_EQ(v.size(), 21u);
  for (std::size_t i = 0; i < v.size(); ++i) {
    // The decimal text of value i (hundredths i * 5), read as a double: the nearest double.
    const std::string text = std::to_string(i * 5 / 100) + "." + std::to_string(i * 5 % 100 / 10) +
                             std::to_string(i * 5 % 10);
    EXPECT_EQ(v[i], std::stod(text)) << text;
  }
  EXPECT_EQ(v[3], 0.15);
  const auto w = parse_sweep_range("V=100.5:-0.1:99", false, "--sweep").values();
  EXPECT_EQ(w[3], 100.2);
  EXPECT_EQ(w.back(), 99.0);
  EXPECT_EQ(parse_sweep_range("gain=0:-0.05:-5", false, "--sweep").values()[7], -0.35);
  // Exponent syntax keeps the floating-point rule.
  EXPECT_EQ(parse_sweep_range("gain=0:5e-2:1", false, "--sweep").decimals, -1);
}

TEST(SweepRange, LogarithmicUsesRatio) {
  const auto v = parse_sweep_range("gain=1:10:1000", true, "--sweep").values();
  ASSERT_EQ(v.size(), 4u);
  EXPECT_NEAR(v[2], 100.0, 1e-12);
  EXPECT_EQ(v.back(), 1000.0);
}

TEST(SweepRange, ClearErrors) {
  EXPECT_THAT(error_of([] { parse_sweep_range("gain=0:0:1", false, "--sweep"); }),
              HasSubstr("STEP is zero"));
  EXPECT_THAT(error_of([] { parse_sweep_range("gain=0:-0.1:1", false, "--sweep"); }),
              HasSubstr("points away from STOP (expected a positive step)"));
  EXPECT_THAT(error_of([] { parse_sweep_range("gain=1:0.5:100", true, "--sweep"); }),
              HasSubstr("expected a ratio > 1"));
  EXPECT_THAT(error_of([] { parse_sweep_range("gain=0:2:100", true, "--sweep"); }),
              HasSubstr("non-zero and of the same sign"));
  EXPECT_THAT(error_of([] { parse_sweep_range("gain=0:x:1", false, "--sweep"); }),
              HasSubstr("STEP 'x' is not a finite number"));
  EXPECT_THAT(error_of([] { parse_sweep_range("gain=0:1", false, "--sweep"); }),
              HasSubstr("found 2 field(s)"));
  EXPECT_THAT(error_of([] { parse_point_count_range("1:100:1", true, "--freq"); }),
              HasSubstr("N must be an integer >= 2"));
}
TEST(SweepRange, PointLimitNamesTheCount) {
  // The fan plot's limit (structure/structural_report): 100000 values.
  EXPECT_THAT(
      error_of([] { parse_sweep_range("rotor_speed=0:1e-3:1000", false, "--sweep", "", 100000); }),
      HasSubstr("more than the limit of 100000"));
  EXPECT_EQ(parse_sweep_range("rotor_speed=0:5:50", false, "--sweep", "", 100000).values().size(),
            11u);
}

TEST(OperatingPointText, NamesAndValuesInOrder) {
  const OperatingPoint p = parse_operating_point("V=120, rho = 1.225,altitude=+3e3");
  ASSERT_EQ(p.parameters.size(), 3u);
  EXPECT_EQ(p.parameters[0].name, "V");
  EXPECT_EQ(p.parameters[0].value, 120.0);
  EXPECT_EQ(p.parameters[1].name, "rho");
  EXPECT_EQ(p.parameters[1].value, 1.225);
  EXPECT_EQ(p.parameters[2].name, "altitude");
  EXPECT_EQ(p.parameters[2].value, 3000.0);
  EXPECT_TRUE(parse_operating_point("").parameters.empty());
}

TEST(OperatingPointText, ClearErrors) {
  EXPECT_THAT(error_of([] { parse_operating_point("V=120,rho"); }),
              HasSubstr("--at: 'rho' is not of the form name=number"));
  EXPECT_THAT(error_of([] { parse_operating_point("V=fast", "--fd-steps"); }),
              HasSubstr("--fd-steps: 'V=fast' is not of the form name=number"));
  EXPECT_THAT(error_of([] { parse_operating_point("=3"); }), HasSubstr("not of the form"));
  EXPECT_THAT(error_of([] { parse_operating_point("V=inf"); }), HasSubstr("not of the form"));
  EXPECT_THAT(error_of([] { parse_operating_point("V=100,V=120"); }),
              HasSubstr("'V' is given twice"));
}

}  // namespace
}  // namespace ase
