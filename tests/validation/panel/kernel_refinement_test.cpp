// Which approximation of the doublet-lattice incremental kernel to take by default, the quartic
// of Rodden, Taylor & McIntosh (J. Aircraft 35(5), 1998) or the parabola of Albano & Rodden
// (AIAA J. 7(2), 1969): a refinement study at high reduced frequency (k = omega c / (2 U) = 5
// and 10, Mach 0.5) on a rectangular wing, the question of Rodden, Taylor & McIntosh's paper
// (the parabola's error for boxes wide against the wavelength). Both forms must converge to the
// same limit as the boxes shrink (the interpolation error of the kernel's numerator along the
// doublet line vanishes); the default is the one closer to that limit on coarse lattices. The
// limit is taken conservatively as the PARABOLIC result on the finest lattice (24 x 24), so a
// reference bias would favour the parabola. docs/panel.md has the numbers (and a 40 x 40 run).
#include <gtest/gtest.h>

#include <cstdio>
#include <utility>
#include <vector>

#include "asekit/panel/dlm_gaf.hpp"

namespace ase {
namespace {

// Rectangular wing, chord 1, semispan 3 (aspect ratio 6 with its image), n chordwise by m
// spanwise boxes; modes plunge (h = 1), pitch about the quarter chord (h = -(x - 1/4)) and
// bending (h = (y / 3)^2).
DlmModel wing(int n, int m) {
  LiftingPanel p;
  p.name = "rectangular wing";
  p.tip_leading_edge = {0.0, 3.0, 0.0};
  p.span_divisions = uniform_divisions(m);
  p.chord_divisions = uniform_divisions(n);
  DlmModel d;
  d.layout = build_box_layout({p});
  d.symmetry = Symmetry::symmetric;
  d.reference_chord = 1.0;
  d.mode_names = {"plunge", "pitch", "bending"};
  const int b = d.layout.num_boxes();
  d.displacement.resize(b, 3);
  d.slope.resize(b, 3);
  for (int i = 0; i < b; ++i) {
    const Vector3& c = d.layout.boxes[static_cast<std::size_t>(i)].centroid;
    d.displacement.row(i) << 1.0, -(c.x() - 0.25), (c.y() / 3.0) * (c.y() / 3.0);
    d.slope.row(i) << 0.0, -1.0, 0.0;
  }
  return d;
}

ComplexMatrix gaf(int n, int m, DlmKernel kernel, double k) {
  DlmOptions o;
  o.kernel = kernel;
  return dlm_generalized_forces(wing(n, m), {{0.5, k}}, o)[0];
}

double rel(const ComplexMatrix& a, const ComplexMatrix& ref) {
  return (a - ref).norm() / ref.norm();
}

TEST(KernelRefinement, BothFormsConvergeAndTheQuarticIsCloserOnCoarseLattices) {
  for (double k : {5.0, 10.0}) {
    // Square-ish refinement: the two forms approach each other.
    std::vector<double> gap;
    ComplexMatrix limit;
    for (int n : {8, 16, 24}) {
      const ComplexMatrix q = gaf(n, n, DlmKernel::quartic, k);
      const ComplexMatrix p = gaf(n, n, DlmKernel::parabolic, k);
      gap.push_back(rel(q, p));
      std::printf("k %4.1f %2d x %2d boxes: |Q_quartic - Q_parabolic| / |Q_parabolic| = %.2e\n", k,
                  n, n, gap.back());
      limit = p;
    }
    EXPECT_LT(gap[1], 0.75 * gap[0]) << k;
    EXPECT_LT(gap[2], 0.75 * gap[1]) << k;
    EXPECT_LT(gap[2], 0.07) << k;  // 2.9 % at 40 x 40, k = 10
    // Coarse lattices, from boxes as long as wide to boxes 12 times wider than long (chordwise
    // x spanwise): the quartic is closer to the limit on every one, by far on the wide boxes.
    for (auto [n, m] :
         std::vector<std::pair<int, int>>{{8, 8}, {16, 8}, {8, 4}, {16, 4}, {32, 8}}) {
      const double eq = rel(gaf(n, m, DlmKernel::quartic, k), limit);
      const double ep = rel(gaf(n, m, DlmKernel::parabolic, k), limit);
      std::printf(
          "k %4.1f %2d x %2d boxes (box span / chord %4.1f): quartic %.3f, parabolic %.3f "
          "from the 24 x 24 parabolic result\n",
          k, n, m, 3.0 * n / m, eq, ep);
      EXPECT_LT(eq, ep) << k << " " << n << " x " << m;
      if (3.0 * n / m >= 6.0) {
        EXPECT_LT(eq, 0.6 * ep) << k << " " << n << " x " << m;
      }
    }
  }
}

}  // namespace
}  // namespace ase
