// Bad input to the doublet-lattice model: each case a clear InputError naming what is wrong
// (issue 16's list: zero-area box, inconsistent panel, Mach >= 1, negative k, collinear SPLINE1
// grids, a spline grid missing from the modes, an unknown coordinate system, a missing INCLUDE;
// the truncated f06 and the CSV with a missing component are in tests/io/mode_shapes_test.cpp).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "asekit/core/error.hpp"
#include "asekit/panel/dlm_gaf.hpp"
#include "asekit/panel/nastran_aero_model.hpp"
#include "asekit/panel/point_modes.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

void write(const fs::path& p, const std::string& text) { test::write_text(p, text); }

LiftingPanel wing() {
  LiftingPanel p;
  p.name = "wing";
  p.root_leading_edge = {0.0, 0.0, 0.0};
  p.tip_leading_edge = {0.2, 4.0, 0.0};
  p.root_chord = 1.0;
  p.tip_chord = 0.5;
  p.span_divisions = uniform_divisions(4);
  p.chord_divisions = uniform_divisions(2);
  return p;
}

TEST(DlmBadInput, ZeroAreaBox) {
  LiftingPanel p = wing();
  p.span_divisions = {0.0, 0.5, 0.5, 1.0};
  EXPECT_THAT([&] { build_box_layout({p}); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("wing"), HasSubstr("zero area"))));
}

TEST(DlmBadInput, InconsistentlyOrderedPanel) {
  LiftingPanel p = wing();
  p.root_chord = -1.0;  // trailing edge ahead of the leading edge
  EXPECT_THAT([&] { build_box_layout({p}); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("wing"), HasSubstr("inconsistently"))));
  LiftingPanel q = wing();
  q.tip_leading_edge = {3.0, 0.0, 0.0};  // tip behind the root: no span
  EXPECT_THAT([&] { build_box_layout({q}); }, ThrowsMessage<InputError>(HasSubstr("no span")));
}

TEST(DlmBadInput, SupersonicMachAndNegativeK) {
  const BoxLayout l = build_box_layout({wing()});
  EXPECT_THAT([&] { normalwash_matrix(l, Symmetry::none, 1.0, 0.1); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("Mach 1"), HasSubstr("subsonic"))));
  EXPECT_THAT([&] { normalwash_matrix(l, Symmetry::none, 0.5, -0.1); },
              ThrowsMessage<InputError>(HasSubstr("expected k >= 0")));
  DlmModel m;
  m.layout = l;
  m.reference_chord = 1.0;
  m.mode_names = {"plunge"};
  m.displacement = Eigen::MatrixXd::Ones(l.num_boxes(), 1);
  m.slope = Eigen::MatrixXd::Zero(l.num_boxes(), 1);
  EXPECT_THAT(
      [&] {
        dlm_generalized_forces(m, {{0.3, 0.1}, {1.2, 0.1}});
      },
      ThrowsMessage<InputError>(HasSubstr("Mach 1.2")));
  EXPECT_THAT(
      [&] {
        dlm_generalized_forces(m, {{0.3, -0.5}});
      },
      ThrowsMessage<InputError>(HasSubstr("k = -0.5")));
}

// A small deck: one panel, a SPLINE1 over grids of SET1 7.
std::string deck(const std::string& grids, const std::string& extra = "") {
  return "AERO,0,1.,1.,1.225,1\n"
         "CAERO1,100,1,0,4,2,,,1,+C\n"
         "+C,0.,0.,0.,1.,0.,4.,0.,1.\n"
         "PAERO1,1\n"
         "SPLINE1,200,100,100,107,7\n" +
         grids + extra;
}

TEST(DlmBadInput, CollinearSpline1Grids) {
  const fs::path dir = test::temp_dir();
  write(dir / "a.bdf", deck("GRID,1,,0.5,0.,0.\nGRID,2,,0.5,2.,0.\nGRID,3,,0.5,4.,0.\n"
                            "SET1,7,1,THRU,3\n"));
  EXPECT_THAT([&] { read_nastran_aero_model(dir / "a.bdf"); },
              ThrowsMessage<InputError>(
                  AllOf(HasSubstr("SPLINE1 200"), HasSubstr("a.bdf:5"), HasSubstr("collinear"))));
}

TEST(DlmBadInput, SplineGridMissingFromModes) {
  const fs::path dir = test::temp_dir();
  write(dir / "a.bdf", deck("GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,3,,0.5,4.,0.\n"
                            "SET1,7,1,THRU,3\n"));
  write(dir / "modes.csv",
        "mode,freq_hz,generalized_mass,grid,t1,t2,t3,r1,r2,r3\n"
        "1,1,1,1,0,0,1,0,0,0\n1,1,1,2,0,0,1,0,0,0\n");
  const NastranAeroModel a = read_nastran_aero_model(dir / "a.bdf");
  EXPECT_THAT([&] { nastran_dlm_model(a, read_mode_shapes(dir / "modes.csv")); },
              ThrowsMessage<InputError>(
                  AllOf(HasSubstr("SPLINE1 200"), HasSubstr("grid 3"), HasSubstr("modes.csv"))));
}

TEST(DlmBadInput, UnknownCoordinateSystem) {
  const fs::path dir = test::temp_dir();
  write(dir / "a.bdf", deck("GRID,1,5,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,3,,0.5,4.,0.\n"
                            "SET1,7,1,THRU,3\n"));
  EXPECT_THAT([&] { read_nastran_aero_model(dir / "a.bdf"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("a.bdf:6: GRID 1: field 3 (CP)"),
                                              HasSubstr("found '5'"), HasSubstr("defined: 0"))));
}

TEST(DlmBadInput, MissingIncludeAndUnsupportedValues) {
  const fs::path dir = test::temp_dir();
  write(dir / "a.bdf", "INCLUDE 'geometry.dat'\n");
  EXPECT_THAT([&] { read_nastran_aero_model(dir / "a.bdf"); },
              ThrowsMessage<InputError>(
                  AllOf(HasSubstr("a.bdf:1"), HasSubstr("'geometry.dat' not found"))));
  write(dir / "b.bdf", deck("GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,3,,0.5,4.,0.\n"
                            "SET1,7,1,THRU,3\n",
                            "FLUTTER,1,KE,1,2,3\nFLFACT,1,1.\nFLFACT,2,0.\nFLFACT,3,10.\n"));
  EXPECT_THAT([&] { read_nastran_aero_model(dir / "b.bdf"); },
              ThrowsMessage<InputError>(
                  AllOf(HasSubstr("FLUTTER 1: field 3 (METHOD)"), HasSubstr("found 'KE'"))));
  write(dir / "c.bdf", "AERO,0,1.,1.,1.225,1,1\n");
  EXPECT_THAT([&] { read_nastran_aero_model(dir / "c.bdf"); },
              ThrowsMessage<InputError>(HasSubstr("(SYMXY): found '1'")));
}

TEST(DlmBadInput, UnknownCardsAreListedOnce) {
  const fs::path dir = test::temp_dir();
  write(dir / "a.bdf", deck("GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,3,,0.5,4.,0.\n"
                            "SET1,7,1,THRU,3\n",
                            "CBAR,1,1,1,2\nCBAR,2,1,2,3\nMAT1,1,7e10,,.3\n"));
  const NastranAeroModel a = read_nastran_aero_model(dir / "a.bdf");
  ASSERT_EQ(a.warnings.size(), 1u);
  EXPECT_THAT(a.warnings[0], HasSubstr("CBAR (2), MAT1"));
}

// Mode shapes at points (panel/point_modes.hpp): shapes that do not match the points, a point
// index out of range, collinear points in the panel's plane, no reference chord.
TEST(DlmBadInput, PointModes) {
  PointModes m;
  m.points.resize(4, 3);
  m.points << 0, 0, 0, 1, 0, 0, 0, 4, 0, 1, 4, 0;
  m.names = {"plunge"};
  m.translations = {Eigen::MatrixX3d::Zero(3, 3)};
  const BoxLayout l = build_box_layout({wing()});
  EXPECT_THAT([&] { point_mode_dlm_model(l, Symmetry::symmetric, 1.0, 0.0, m); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("plunge"), HasSubstr("one per point"))));
  m.translations = {Eigen::MatrixX3d::Ones(4, 3)};
  EXPECT_THAT([&] { point_mode_dlm_model(l, Symmetry::symmetric, 0.0, 0.0, m); },
              ThrowsMessage<InputError>(HasSubstr("reference chord")));
  EXPECT_THAT(
      [&] {
        point_mode_dlm_model(l, Symmetry::symmetric, 1.0, 0.0, m, {{0, 1, 7}});
      },
      ThrowsMessage<InputError>(AllOf(HasSubstr("wing"), HasSubstr("point 8"))));
  EXPECT_THAT(
      [&] {
        point_mode_dlm_model(l, Symmetry::symmetric, 1.0, 0.0, m, {{0, 2}});
      },
      ThrowsMessage<InputError>(HasSubstr("wing")));
  // The valid model: a plunge of 1 everywhere.
  const DlmModel d = point_mode_dlm_model(l, Symmetry::symmetric, 1.0, 0.0, m);
  EXPECT_NEAR(d.displacement.minCoeff(), 1.0, 1e-12);
  EXPECT_NEAR(d.displacement.maxCoeff(), 1.0, 1e-12);
  EXPECT_NEAR(d.slope.cwiseAbs().maxCoeff(), 0.0, 1e-12);
}

}  // namespace
}  // namespace ase
