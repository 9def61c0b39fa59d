// The BAH wing's own flutter cases run from its Nastran deck (deck_flutter, the call behind
// `ase-flutter DECK.bdf --modes MODES`) against MSC Nastran's PK result for the same deck
// (../shared/data/nastran/bah_plane_qhh.f06, subcase 2: FLUTTER 502, Mach 0.2, density ratio 1
// of RHOREF 1.225 kg/m^3, 30 velocities from 30 to 450 m/s, IMETH L). Nastran's flutter summary
// (POINT = 4, the mode-4 branch) prints damping -1.4876444E-03 at 392.06897 m/s (3.1817794 Hz)
// and +9.5240911E-03 at 406.55173 m/s (3.1567504 Hz); the zero crossing interpolated linearly
// between them is the reference. Nastran's run has residual vectors as its modes 9-10 where
// the modes file has the modal run's modes 9-10, and the parabolic kernel (docs/panel.md).
#include <gtest/gtest.h>

#include <cstdio>

#include "asekit/aeroelastic/deck_flutter.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

namespace fs = std::filesystem;

TEST(DeckFlutter, BahPkAtMach02AgainstNastran) {
  const fs::path d = test::shared_data_dir() / "nastran";
  ASE_REQUIRE_SHARED(d / "bah_plane_qhh.bdf");
  ASE_REQUIRE_SHARED(d / "bah_plane_modes" / "BAH_Plane.f06");
  const double v1 = 392.06897, g1 = -1.4876444e-3, f1 = 3.1817794;
  const double v2 = 406.55173, g2 = 9.5240911e-3, f2 = 3.1567504;
  const double t = -g1 / (g2 - g1), v_ref = v1 + t * (v2 - v1), f_ref = f1 + t * (f2 - f1);
  for (DlmKernel kernel : {DlmKernel::quartic, DlmKernel::parabolic}) {
    DeckFlutterOptions o;
    o.dlm.kernel = kernel;
    const DeckFlutter r =
        deck_flutter(d / "bah_plane_qhh.bdf", d / "bah_plane_modes" / "BAH_Plane.f06", o);
    ASSERT_EQ(r.cases.size(), 2u);  // FLUTTER 501 (Mach 0) and 502 (Mach 0.2)
    const DeckFlutterCase& c = r.cases[1];
    EXPECT_EQ(c.card.id, 502);
    EXPECT_EQ(c.card.mach, 0.2);
    EXPECT_NEAR(c.card.density, 1.225, 1e-12);
    EXPECT_EQ(c.card.interpolation, GafInterpolation::linear);
    ASSERT_EQ(c.card.velocities.size(), 30u);
    const FlutterCrossing* flutter = nullptr;
    for (const FlutterCrossing& x : c.sweep.crossings)
      if (x.kind == "flutter" && x.direction > 0 && !flutter) flutter = &x;
    ASSERT_NE(flutter, nullptr);
    std::printf("%s kernel: flutter at %.2f m/s, %.3f Hz (branch %d); Nastran %.2f m/s, %.3f Hz\n",
                to_string(kernel).c_str(), flutter->value, flutter->frequency_hz(),
                flutter->branch + 1, v_ref, f_ref);
    EXPECT_EQ(flutter->branch, 3);  // mode 4, as in Nastran
    EXPECT_NEAR(flutter->value, v_ref, 0.02 * v_ref);
    EXPECT_NEAR(flutter->frequency_hz(), f_ref, 0.02 * f_ref);
  }
}

}  // namespace
}  // namespace ase
