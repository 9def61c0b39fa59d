// The control-surface and gust columns of the doublet-lattice GAFs (panel/dlm_gaf.hpp) on a
// rectangular wing (semispan 4, chord 1, x-z symmetry: aspect ratio 8) from a deck with a
// SPLINE1, an AESURF whose AELIST holds every box and whose hinge (the y axis of CORD2R 5) is
// at x = 0.25, and a GUST card (X0 = 0.3); modes from a CSV: plunge (T3 = 1) and nose-up pitch
// about x = 0.25 (T3 = -(x - 0.25), R2 = 1).
// - A rotation of the whole wing about the hinge is the pitch mode: Q_hc = Q_h,pitch at every k
//   (the AESURF sign: positive deflection trailing edge down, right-hand about the hinge's +y).
// - An upward gust of angle w_g / V is, frozen at k = 0, an angle of attack: Q_hg = Q_h,pitch.
// - The frozen gust's phase: moving X0 by d multiplies Q_hg by e^{+i k d / b} (b = REFC / 2).
// - The steady lift slope of the wing against Helmbold's lifting-surface formula
//   CL_alpha = 2 pi A / (2 + sqrt(A^2 + 4)) (Helmbold, Jahrbuch der deutschen Luftfahrtforschung
//   1942; for A = 8, 4.906 per rad), and its sign (nose up lifts the plunge coordinate).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include "asekit/io/mode_shapes.hpp"
#include "asekit/panel/nastran_aero_model.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

namespace fs = std::filesystem;
using cd = std::complex<double>;

DlmModel wing_model() {
  const fs::path deck = test::write_rectangular_wing(test::temp_dir());
  return nastran_dlm_model(read_nastran_aero_model(deck),
                           read_mode_shapes(deck.parent_path() / "modes.csv"));
}

TEST(DlmColumns, ControlSurfaceAndGustColumns) {
  const DlmModel m = wing_model();
  ASSERT_EQ(m.layout.num_boxes(), 32);
  ASSERT_EQ(m.num_modes(), 2);
  ASSERT_EQ(m.control_names, std::vector<std::string>{"flap"});
  ASSERT_EQ(m.gust_names.size(), 1u);
  EXPECT_EQ(m.gust_reference_x, 0.3);
  const std::vector<MachK> pairs{{0.0, 0.0}, {0.5, 0.3}, {0.5, 1.0}};
  const std::vector<ComplexMatrix> q = dlm_generalized_forces(m, pairs);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    ASSERT_EQ(q[i].rows(), 2);
    ASSERT_EQ(q[i].cols(), 4);  // plunge, pitch, flap, gust
    const double scale = q[i].cwiseAbs().maxCoeff();
    EXPECT_LT((q[i].col(2) - q[i].col(1)).norm(), 1e-10 * scale) << "k " << pairs[i].k;
  }
  const double scale0 = q[0].cwiseAbs().maxCoeff();
  EXPECT_LT((q[0].col(3) - q[0].col(1)).norm(), 1e-12 * scale0);

  // Lift per unit pitch on the plunge coordinate: S CL_alpha (half wing, S = 4).
  const double cla = q[0](0, 1).real() / 4.0, aspect = 8.0;
  const double helmbold =
      2.0 * std::numbers::pi * aspect / (2.0 + std::sqrt(aspect * aspect + 4.0));
  std::printf("rectangular wing A = 8, 8 x 4 boxes: CL_alpha %.4f /rad, Helmbold %.4f\n", cla,
              helmbold);
  EXPECT_NEAR(cla, helmbold, 0.04 * helmbold);
  EXPECT_NEAR(q[0](0, 1).imag(), 0.0, 1e-12 * scale0);

  // X0 moved by d = 0.7: the gust column turns by e^{i k d / b}.
  DlmModel moved = m;
  moved.gust_reference_x += 0.7;
  const std::vector<ComplexMatrix> q2 = dlm_generalized_forces(moved, pairs);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const cd turn = std::exp(cd(0.0, pairs[i].k * 0.7 / 0.5));
    EXPECT_LT((q2[i].col(3) - turn * q[i].col(3)).norm(), 1e-10 * q[i].col(3).norm())
        << "k " << pairs[i].k;
    EXPECT_LT((q2[i].leftCols(3) - q[i].leftCols(3)).norm(), 1e-14 * q[i].norm());
  }
}

}  // namespace
}  // namespace ase
