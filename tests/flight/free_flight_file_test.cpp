// Free-flight model files (kind: free_flight): the bundled model reads, and the bad inputs of
// issue 22 name the file, line and key.
#include <gtest/gtest.h>

#include <fstream>

#include "asekit/core/error.hpp"
#include "asekit/flight/free_flight_file.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

const std::filesystem::path kBundled = "models/helicopter_free_flight/helicopter.yaml";

TEST(FreeFlightFile, BundledModelReads) {
  const auto path = test::source_dir() / kBundled;
  ASSERT_TRUE(is_free_flight_file(path));
  EXPECT_FALSE(is_free_flight_file(test::source_dir() / "models/rotor_flap_hover/rotor.yaml"));
  const FreeFlightSpec s = read_free_flight_spec(path);
  EXPECT_EQ(s.name, "helicopter_free_flight");
  ASSERT_EQ(s.vehicle.rotors.size(), 2u);
  EXPECT_EQ(s.vehicle.rotors[0].rotor.num_blades, 4);  // from main_rotor.yaml
  EXPECT_EQ(s.vehicle.rotors[1].rotor.rotor_speed, 200.0);
  EXPECT_EQ(s.vehicle.airframe.inertia(0, 2), -600.0);
  EXPECT_EQ(s.vehicle.mixing.gains.rows(), 6);
  EXPECT_EQ(s.trim.pilot_start(3), 0.1);
}

// Writes the bundled model with `from` replaced by `to` beside its rotor files' copies.
std::filesystem::path variant(const std::string& from, const std::string& to) {
  const auto src = test::source_dir() / "models/helicopter_free_flight";
  const auto dir = test::temp_dir();
  for (const char* f : {"main_rotor.yaml", "tail_rotor.yaml"})
    std::filesystem::copy_file(src / f, dir / f);
  std::string text = test::read_text(src / "helicopter.yaml");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  test::write_text(dir / "helicopter.yaml", text);
  return dir / "helicopter.yaml";
}

void expect_error(const std::filesystem::path& p, const std::vector<std::string>& fragments) {
  try {
    read_free_flight_spec(p);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    for (const auto& f : fragments)
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
  }
}

TEST(FreeFlightFile, BadInputsNameTheKey) {
  expect_error(variant("direction: 1                      # counter", "direction: -2 #"),
               {"helicopter.yaml:", "/rotors/0/direction", "found -2", "+1"});
  expect_error(variant("    - [0, 0, 0, 0]\n  offsets", "  offsets"),
               {"helicopter.yaml:", "/mixing/gains", "6"});
  expect_error(variant("[[1800.0, 0.0, -600.0]", "[[50.0, 0.0, -600.0]"),
               {"helicopter.yaml:", "inertia", "positive definite"});
  expect_error(variant("start: {collective: 0.15, pedal: 0.1}",
                       "variables: [collective]\n  targets: [Z, M]"),
               {"helicopter.yaml:", "/trim", "2 targets but 1 variables"});
  expect_error(variant("speed: 0.0", "sped: 0.0"), {"helicopter.yaml:", "sped"});
  expect_error(variant("speed: 0.0", "speed: 0.0\n  turn_rate: 0.1"),
               {"helicopter.yaml:", "/condition/turn_rate", "found 0.1", "needs a speed"});
}

}  // namespace
}  // namespace ase
