// The built-in model kinds are there for a program that never registers anything: this test
// binary calls no registration function (there is none to call), as a user's program would not.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "asekit/core/error.hpp"
#include "asekit/kinds/model_kinds.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;

TEST(ModelKinds, BuiltInKindsNeedNoRegistration) {
  const std::vector<std::string> names = relinearizer_names();
  EXPECT_THAT(names, Contains("aeroelastic"));
  EXPECT_THAT(names, Contains("rotor"));

  const auto aeroelastic =
      open_relinearizable(test::source_dir() / "models/typical_section/aeroelastic.yaml", "V");
  ASSERT_TRUE(aeroelastic);
  EXPECT_THAT(aeroelastic->parameters(), Contains("V"));
  OperatingPoint at;
  at.set("V", 60.0);
  const StateSpace plant = aeroelastic->linearize(at);
  EXPECT_GT(plant.num_states(), 0);
  EXPECT_EQ(plant.operating_point().get("V"), 60.0);

  const auto rotor =
      open_relinearizable(test::source_dir() / "models/ground_resonance/rotor.yaml", "rotor_speed");
  ASSERT_TRUE(rotor);
  EXPECT_THAT(rotor->parameters(), Contains("rotor_speed"));
}

TEST(ModelKinds, FreeFlightKindSweepsTheFlightCondition) {
  EXPECT_THAT(relinearizer_names(), Contains("free_flight"));
  const auto heli = open_relinearizable(
      test::source_dir() / "models/helicopter_free_flight/helicopter.yaml", "speed");
  ASSERT_TRUE(heli);
  EXPECT_THAT(heli->parameters(), Contains("flight_path_angle"));
  EXPECT_EQ(heli->nominal().get("speed"), 0.0);
  OperatingPoint at;
  at.set("speed", 20.0);
  const StateSpace ss = heli->linearize(at);
  EXPECT_EQ(ss.num_states(), 9);
  EXPECT_EQ(ss.operating_point().get("speed"), 20.0);
  // Trimmed at 20 m/s: the body velocity has that magnitude.
  const double u = *ss.operating_point().get("u"), w = *ss.operating_point().get("w");
  EXPECT_NEAR(std::hypot(u, w), 20.0, 1e-9);
}

TEST(ModelKinds, PlainModelIsNotRelinearizableAndNamesTheKinds) {
  const auto plant = test::source_dir() / "models/two_dof_oscillator/two_dof_oscillator.yaml";
  try {
    open_relinearizable(plant, "V");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot sweep 'V'"));
    EXPECT_THAT(e.what(), HasSubstr("aeroelastic, rotor"));
  }
}

TEST(ModelKinds, ProgramKindsComeAfterTheBuiltInOnes) {
  RelinearizerEntry own{"never_accepts", "test kind",
                        [](const std::filesystem::path&) { return false; }, nullptr};
  register_relinearizer(own);
  const std::vector<std::string> names = relinearizer_names();
  ASSERT_GE(names.size(), 3u);
  EXPECT_EQ(names[0], "aeroelastic");
  EXPECT_EQ(names[1], "rotor");
  EXPECT_THAT(names, Contains("never_accepts"));
  own.name = "rotor";
  EXPECT_THROW(register_relinearizer(own), InputError);
}

}  // namespace
}  // namespace ase
