// An aeroelastic model file whose aerodynamics come from a Nastran deck by the doublet lattice
// (`aero: {dlm: deck, modes: f06, mach}`, docs/panel.md) and whose modal structure comes from the
// same modes file: the BAH wing of ../shared/data/nastran (deck bah_plane_qhh.bdf, the modes of
// bah_plane_modes/BAH_Plane.f06), against the f06's generalized masses and frequencies and
// MSC Nastran's QHH (bah_plane_qhh.op4) at Mach 0.2.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <numbers>

#include "asekit/aero/gaf_file.hpp"
#include "asekit/aeroelastic/aeroelastic_file.hpp"
#include "asekit/aeroelastic/pk_flutter.hpp"
#include "asekit/core/error.hpp"
#include "asekit/io/mode_shapes.hpp"
#include "asekit/io/op4.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

namespace fs = std::filesystem;

TEST(DlmSource, BahModelFileFromDeckAndModes) {
  const fs::path d = test::shared_data_dir() / "nastran";
  ASE_REQUIRE_SHARED(d / "bah_plane_qhh.op4");
  const fs::path f06 = d / "bah_plane_modes" / "BAH_Plane.f06";
  const fs::path file = test::temp_dir() / "bah.yaml";
  std::ofstream(file) << "kind: aeroelastic\ndensity: 1.1\naero:\n  dlm: "
                      << fs::absolute(d / "bah_plane_qhh.bdf").string()
                      << "\n  modes: " << fs::absolute(f06).string() << "\n  mach: 0.2\n";
  const AeroelasticSetup s = read_aeroelastic_file(file);
  const ModeShapes modes = read_mode_shapes(f06);
  ASSERT_EQ(s.structure.num_modes(), 10);
  for (int i = 0; i < 10; ++i) {
    const auto& m = modes.modes[static_cast<std::size_t>(i)];
    EXPECT_EQ(s.structure.M(i, i), m.generalized_mass);
    const double w = 2.0 * std::numbers::pi * m.frequency_hz;
    EXPECT_NEAR(s.structure.K(i, i), m.generalized_mass * w * w,
                1e-12 * (1.0 + s.structure.K(i, i)));
  }
  EXPECT_EQ(s.gaf.mach, 0.2);
  ASSERT_EQ(s.gaf.k.size(), 15u);  // the deck's MKAERO k at Mach 0.2
  EXPECT_EQ(s.gaf.gust_names.size(), 1u);
  // Elastic modes 3-8 against Nastran's QHH at k = 0.1 (the default quartic kernel differs from
  // the parabolic one of that run by 0.36 % there: tests/validation/panel/bah_qhh_test.cpp).
  const std::vector<MachK> pairs = read_nastran_aero_cards(d / "bah_plane_qhh.bdf").pairs;
  const std::vector<Op4Matrix> qhh = read_op4(d / "bah_plane_qhh.op4");
  std::size_t at = pairs.size();
  for (std::size_t i = 0; i < pairs.size(); ++i)
    if (pairs[i].mach == 0.2 && pairs[i].k == 0.1) at = i;
  ASSERT_LT(at, pairs.size());
  std::size_t kk = 0;
  while (s.gaf.k[kk] != 0.1) ++kk;
  const ComplexMatrix a = s.gaf.qhh[kk].block(2, 2, 6, 6), n = qhh[at].values.block(2, 2, 6, 6);
  EXPECT_LT((a - n).norm(), 5e-3 * n.norm());
}

// p-k flutter of the same model against MSC Nastran's PK result for this deck at Mach 0.2,
// density 1.225 kg/m^3 (bah_plane_qhh.f06, FLUTTER 502, velocities 30 to 450 m/s): the mode-4
// branch crosses zero damping at 394.0 m/s, 3.178 Hz (interpolated between the printed 392.1
// and 406.6 m/s). Nastran's run has residual vectors for its modes 9-10 where this model has the
// modal run's modes 9-10.
TEST(DlmSource, BahFlutterAgainstNastranPk) {
  const fs::path d = test::shared_data_dir() / "nastran";
  ASE_REQUIRE_SHARED(d / "bah_plane_qhh.f06");
  const fs::path f06 = d / "bah_plane_modes" / "BAH_Plane.f06";
  const fs::path file = test::temp_dir() / "bah.yaml";
  std::ofstream(file) << "kind: aeroelastic\ndensity: 1.225\naero:\n  dlm: "
                      << fs::absolute(d / "bah_plane_qhh.bdf").string()
                      << "\n  modes: " << fs::absolute(f06).string() << "\n  mach: 0.2\n";
  const AeroelasticSetup s = read_aeroelastic_file(file);
  std::vector<double> v;
  for (double x = 30.0; x <= 450.0; x += 5.0) v.push_back(x);
  const FlutterSweep r = pk_flutter(s.structure, s.gaf, 1.225, v);
  const FlutterCrossing* flutter = nullptr;
  for (const FlutterCrossing& c : r.crossings) {
    std::printf("%s at %.2f m/s, %.3f Hz (branch %d, direction %d)\n", c.kind.c_str(), c.value,
                c.frequency_hz(), c.branch + 1, c.direction);
    if (c.kind == "flutter" && c.direction > 0 && !flutter) flutter = &c;
  }
  ASSERT_NE(flutter, nullptr);
  EXPECT_NEAR(flutter->value, 394.0, 0.02 * 394.0);
  EXPECT_NEAR(flutter->frequency_hz(), 3.178, 0.02 * 3.178);
}

TEST(DlmSource, MissingModesFileKey) {
  const fs::path file = test::temp_dir() / "bad.yaml";
  std::ofstream(file) << "kind: aeroelastic\naero:\n  dlm: wing.bdf\n";
  try {
    read_aeroelastic_file(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/aero/modes"), std::string::npos) << e.what();
  }
}

// The panels, box divisions and mode shapes at points given in the model file (`aero: panels:`,
// as ISAC's DLAT input gives them) instead of a deck: the YAML form of the test wing of
// tests/support (CAERO1 of 8 spanwise by 4 chordwise boxes, SPLINE1 through five grids, GUST X0 =
// 0.3, plunge and pitch modes in modes.csv) gives the deck's modal and gust GAFs and its structure.
std::string panel_yaml(const std::string& surface_extra, const std::string& points) {
  return "kind: aeroelastic\n"
         "aero:\n"
         "  mach: 0.5\n"
         "  k: [0, 0.05, 0.1, 0.2, 0.4, 0.7, 1.0, 1.5]\n"
         "  panels:\n"
         "    reference_chord: 1.0\n"
         "    symmetry: symmetric\n"
         "    gust_x0: 0.3\n"
         "    controls:\n"
         "      - {name: flap, hinge_point: [0.25, 0, 0], hinge_axis: [0, 1, 0], boxes: [[1, "
         "32]]}\n"
         "    surfaces:\n"
         "      - {name: wing, root_leading_edge: [0, 0, 0], tip_leading_edge: [0, 4, 0],\n"
         "         root_chord: 1, tip_chord: 1, chord_boxes: 4" +
         surface_extra +
         "}\n"
         "  modes:\n"
         "    points: " +
         points +
         "\n"
         "    shapes:\n"
         "      - {name: plunge, frequency_hz: 1, generalized_mass: 1, z: [1, 1, 1, 1, 1]}\n"
         "      - {name: pitch, frequency_hz: 2, generalized_mass: 1,\n"
         "         z: [0.25, -0.75, 0.25, -0.75, -0.25]}\n";
}

const char* kWingPoints = "[[0, 0, 0], [1, 0, 0], [0, 4, 0], [1, 4, 0], [0.5, 2, 0]]";

TEST(DlmSource, PanelsInYamlGiveTheDecksForces) {
  const fs::path dir = test::temp_dir();
  test::write_rectangular_wing(dir);
  test::write_text(dir / "deck.yaml",
                   "kind: aeroelastic\naero:\n  dlm: wing.bdf\n  modes: modes.csv\n  mach: 0.5\n"
                   "  k: [0, 0.05, 0.1, 0.2, 0.4, 0.7, 1.0, 1.5]\n");
  test::write_text(dir / "panels.yaml", panel_yaml(", span_boxes: 8", kWingPoints));
  const AeroelasticSetup deck = read_aeroelastic_file(dir / "deck.yaml");
  const AeroelasticSetup yaml = read_aeroelastic_file(dir / "panels.yaml");
  EXPECT_EQ(yaml.structure.M, deck.structure.M);
  EXPECT_EQ(yaml.structure.K, deck.structure.K);
  EXPECT_EQ(yaml.gaf.mode_names, (std::vector<std::string>{"plunge", "pitch"}));
  ASSERT_EQ(yaml.gaf.num_gusts(), 1);
  EXPECT_EQ(yaml.gaf.control_names, deck.gaf.control_names);  // the AESURF flap
  EXPECT_EQ(yaml.gaf.reference_length, deck.gaf.reference_length);
  EXPECT_EQ(yaml.gaf.gust_reference_x, 0.3);
  ASSERT_EQ(yaml.gaf.k, deck.gaf.k);
  for (int i = 0; i < yaml.gaf.num_k(); ++i) {
    const auto ii = static_cast<std::size_t>(i);
    EXPECT_LT((yaml.gaf.qhh[ii] - deck.gaf.qhh[ii]).norm(), 1e-12 * deck.gaf.qhh[ii].norm()) << i;
    EXPECT_LT((yaml.gaf.qhg[ii] - deck.gaf.qhg[ii]).norm(), 1e-12 * deck.gaf.qhg[ii].norm()) << i;
    EXPECT_LT((yaml.gaf.qhc[ii] - deck.gaf.qhc[ii]).norm(), 1e-12 * deck.gaf.qhc[ii].norm()) << i;
  }
  EXPECT_GT(deck.gaf.qhh.back().norm(), 1.0);  // not a vacuous comparison
}

TEST(DlmSource, PanelsInYamlBadInput) {
  const fs::path dir = test::temp_dir();
  auto error = [&](const std::string& text) {
    test::write_text(dir / "bad.yaml", text);
    try {
      read_aeroelastic_file(dir / "bad.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Neither span_boxes nor span_divisions.
  std::string e = error(panel_yaml("", kWingPoints));
  EXPECT_NE(e.find("/aero/panels/surfaces/0"), std::string::npos) << e;
  EXPECT_NE(e.find("span_boxes or span_divisions"), std::string::npos) << e;
  // Collinear points leave the spline's tilt undetermined.
  e = error(
      panel_yaml(", span_boxes: 8", "[[0, 0, 0], [0, 1, 0], [0, 2, 0], [0, 3, 0], [0, 4, 0]]"));
  EXPECT_NE(e.find("/aero/panels"), std::string::npos) << e;
  EXPECT_NE(e.find("wing"), std::string::npos) << e;
  // A misspelled key.
  e = error(panel_yaml(", span_boxes: 8, span_boxs: 3", kWingPoints));
  EXPECT_NE(e.find("span_boxs"), std::string::npos) << e;
  // A control surface's box beyond the lattice (boxes 1 to 32).
  std::string text = panel_yaml(", span_boxes: 8", kWingPoints);
  text.replace(text.find("[[1, 32]]"), 9, "[[1, 33]]");
  e = error(text);
  EXPECT_NE(e.find("/aero/panels/controls/0/boxes"), std::string::npos) << e;
}

}  // namespace
}  // namespace ase
