// ase-flutter end to end on the bundled Goland wing (docs/aeroelastic.md; Goland 1945:
// 137.2 m/s, 70.7 rad/s within 2 %).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "asekit/aeroelastic/deck_flutter.hpp"
#include "asekit/io/number_format.hpp"
#include "support/test_support.hpp"

namespace {

using ase::test::run_tool;

std::string goland() {
  return (ase::test::source_dir() / "models/goland_wing/aeroelastic.yaml").string();
}

TEST(AseFlutter, CsvColumnsAndJsonCrossings) {
  const auto csv = run_tool("ase-flutter", goland() + " --sweep velocity=100:10:160 -q");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  // freq_hz = |s|/2pi as in every tool, freq_damped_hz = |Im s|/2pi (issue 15).
  EXPECT_EQ(csv.out.rfind("velocity,branch,freq_hz,freq_damped_hz,damping,real,imag\n", 0), 0u);
  // The crossings in CSV too, in the schema of ase-rlocus: a sidecar beside -o FILE.csv.
  const auto dir = ase::test::temp_dir();
  const auto side =
      run_tool("ase-flutter", goland() + " --sweep velocity=100:10:160 --method ss -q -o " +
                                  (dir / "vg.csv").string());
  ASSERT_EQ(side.exit_code, 0) << side.err;
  EXPECT_EQ(ase::test::read_text(dir / "vg.csv").rfind("velocity,branch,", 0), 0u);
  const std::string crossings = ase::test::read_text(dir / "vg.crossings.csv");
  EXPECT_EQ(crossings.rfind("parameter,value,branch,branch_name,freq_hz,omega,direction,kind,", 0),
            0u)
      << crossings;
  EXPECT_NE(crossings.find("\nvelocity,136.8"), std::string::npos) << crossings;
  EXPECT_NE(crossings.find(",to_unstable,flutter,"), std::string::npos) << crossings;
  for (const std::string method : {"pk", "ss"}) {
    const std::filesystem::path out = ase::test::temp_dir() / "flutter.json";
    const auto r =
        run_tool("ase-flutter", goland() + " --sweep velocity=100:10:160 --method " + method +
                                    " -o " + out.string());  // JSON by extension
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(ase::test::read_text(out));
    // The document of every tool (docs/tools.md): tool, metadata, tables with units.
    EXPECT_EQ(j.at("tool"), "ase-flutter");
    EXPECT_EQ(j.at("metadata").at("method"), method);
    EXPECT_EQ(j.at("metadata").at("parameter"), "velocity");
    EXPECT_EQ(j.at("tables").at("points").at("columns")[0].at("unit"), "m/s");
    const nlohmann::json& points = j.at("tables").at("points").at("rows");
    ASSERT_FALSE(points.empty());
    EXPECT_EQ(points[0].at("velocity").get<double>(), 100.0);
    EXPECT_EQ(points[0].at("branch").get<int>(), 1);
    const nlohmann::json& crossings = j.at("tables").at("crossings").at("rows");
    ASSERT_GE(crossings.size(), 1u) << method;
    const nlohmann::json& c = crossings[0];
    // The one crossing schema of ase-flutter and ase-rlocus (core/axis_crossing.hpp): the
    // parameter's name under `parameter` (was `param`), direction to_unstable (was unstable).
    EXPECT_EQ(c.at("parameter"), "velocity");
    EXPECT_FALSE(c.contains("param"));
    EXPECT_EQ(c.at("direction"), "to_unstable");
    EXPECT_EQ(c.at("branch").get<int>(), c.at("branch").get<double>());
    EXPECT_EQ(c.at("kind"), "flutter");
    EXPECT_NEAR(c.at("value").get<double>(), 137.2, 0.02 * 137.2) << method;
    EXPECT_NEAR(c.at("freq_hz").get<double>() * 2.0 * 3.141592653589793, 70.7, 0.02 * 70.7);
  }
}

// The typical section (models/typical_section, Hodges & Pierce's case) from file to flutter
// point by both methods (U_F = 2.17 b omega_alpha = 108.5 m/s, 1 %) and to a named plant.
TEST(AseFlutter, TypicalSectionFileToFlutterPointAndPlant) {
  const std::string model =
      (ase::test::source_dir() / "models/typical_section/aeroelastic.yaml").string();
  const std::filesystem::path dir = ase::test::temp_dir();
  for (const std::string method : {"pk", "ss"}) {
    const std::filesystem::path out = dir / ("ts_" + method + ".json");
    const auto r = run_tool("ase-flutter", model + " --sweep velocity=40:4:160 --method " + method +
                                               " --format json -q -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(ase::test::read_text(out));
    bool found = false;
    for (const nlohmann::json& c : j.at("tables").at("crossings").at("rows"))
      if (c.at("kind") == "flutter") {
        found = true;
        EXPECT_NEAR(c.at("value").get<double>(), 108.5, 0.01 * 108.5) << method;
        break;
      }
    EXPECT_TRUE(found) << method;
  }
  const std::filesystem::path plant = dir / "ts_plant.yaml";
  const auto r = run_tool("ase-linearize", model + " --at V=100,rho=1.225 -o " + plant.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = ase::test::read_text(plant);
  for (const char* name : {"flap_cmd", "gust", "plunge", "pitch_dot", "trailing_edge_acc",
                           "pitch_spring_moment", "aero_lag_16", "flap_act"})
    EXPECT_NE(text.find(std::string("name: ") + name), std::string::npos) << name;
}

TEST(AseFlutter, BadSweepExitsTwo) {
  const auto r = run_tool("ase-flutter", goland() + " --sweep velocity=100:-10:160");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--sweep"), std::string::npos);
}

// A deck's own FLUTTER case (`ase-flutter DECK.bdf --modes MODES`): the test wing of tests/support
// with plunge (2 Hz) and pitch about mid-chord (5 Hz) of generalized mass 30, PK at Mach 0 over
// 2 to 80 m/s. The tool's crossings are the library's (deck_flutter) digit for digit.
std::filesystem::path flutter_deck(const std::filesystem::path& dir) {
  const auto deck = ase::test::write_rectangular_wing(
      dir,
      "MKAERO1,0.,,,,,,,,+M\n+M,0.001,0.05,0.1,0.2,0.5,1.,2.\nFLUTTER,30,PK,31,32,33\n"
      "FLFACT,31,1.\nFLFACT,32,0.\nFLFACT,33,2.,THRU,80.,40\n");
  std::string csv = "mode,freq_hz,generalized_mass,grid,t1,t2,t3,r1,r2,r3\n";
  const double x[5] = {0.0, 1.0, 0.0, 1.0, 0.5};
  for (int g = 1; g <= 5; ++g) csv += "1,2,30," + std::to_string(g) + ",0,0,1,0,0,0\n";
  for (int g = 1; g <= 5; ++g)
    csv +=
        "2,5,30," + std::to_string(g) + ",0,0," + ase::format_double(0.5 - x[g - 1]) + ",0,1,0\n";
  ase::test::write_text(dir / "modes.csv", csv);
  return deck;
}

TEST(AseFlutterDeck, RunsTheDecksFlutterCardsAsTheLibrary) {
  const auto dir = ase::test::temp_dir();
  const auto deck = flutter_deck(dir);
  const auto out = dir / "flutter.json";
  const auto r = run_tool("ase-flutter", deck.string() + " --modes " +
                                             (dir / "modes.csv").string() + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("FLUTTER 30 (Mach 0, density 1.225): flutter at velocity"),
            std::string::npos)
      << r.err;
  const ase::DeckFlutter want = ase::deck_flutter(deck, dir / "modes.csv");
  ASSERT_EQ(want.cases.size(), 1u);
  const auto& wc = want.cases[0].sweep.crossings;
  ASSERT_FALSE(wc.empty());
  const nlohmann::json j = nlohmann::json::parse(ase::test::read_text(out));
  EXPECT_EQ(j.at("metadata").at("method"), "pk");
  const nlohmann::json& rows = j.at("tables").at("crossings").at("rows");
  ASSERT_EQ(rows.size(), wc.size());
  for (std::size_t i = 0; i < wc.size(); ++i) {
    EXPECT_EQ(rows[i].at("flutter_id"), 30);
    EXPECT_EQ(rows[i].at("mach"), 0.0);
    EXPECT_EQ(rows[i].at("density"), 1.225);
    EXPECT_EQ(rows[i].at("value").get<double>(), wc[i].value);
    EXPECT_EQ(rows[i].at("freq_hz").get<double>(), wc[i].frequency_hz());
    EXPECT_EQ(rows[i].at("kind"), wc[i].kind);
  }
  const nlohmann::json& points = j.at("tables").at("points").at("rows");
  EXPECT_EQ(points.size(), 40u * 2u);  // 40 velocities x 2 branches
  EXPECT_EQ(points[0].at("velocity"), 2.0);
}

TEST(AseFlutterDeck, BadInputExitsTwo) {
  const auto dir = ase::test::temp_dir();
  const auto deck = flutter_deck(dir);
  const std::string modes = " --modes " + (dir / "modes.csv").string();
  auto r = run_tool("ase-flutter", deck.string() + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--modes"), std::string::npos) << r.err;
  r = run_tool("ase-flutter", deck.string() + modes + " --sweep velocity=1:1:2 -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--sweep"), std::string::npos) << r.err;
  std::filesystem::create_directories(dir / "plain");
  const auto plain = ase::test::write_rectangular_wing(dir / "plain");
  r = run_tool("ase-flutter", plain.string() + modes + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no FLUTTER card"), std::string::npos) << r.err;
}

}  // namespace
