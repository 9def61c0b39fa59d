// Goland wing flutter (benchmarks.md "Flutter": Goland 1945, Goland & Luke 1948): V_f = 137.2 m/s,
// omega_f = 70.7 rad/s, tolerance 2 %, by p-k on the tabulated strip-theory GAFs and by the
// eigenvalue sweep of the Roger state-space model; the two methods within 0.5 % of each other.
#include <gtest/gtest.h>

#include <cstdio>

#include "aeroelastic/aeroelastic_file.hpp"
#include "aeroelastic/pk_flutter.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

const FlutterCrossing* first_flutter(const FlutterSweep& s) {
  for (const FlutterCrossing& c : s.crossings)
    if (c.kind == "flutter" && c.direction > 0) return &c;
  return nullptr;
}

std::vector<double> velocities() {
  std::vector<double> v;
  for (double x = 60.0; x <= 200.0 + 1e-9; x += 5.0) v.push_back(x);
  return v;
}

TEST(GolandFlutter, PkAndRogerStateSpaceMatchGoland) {
  const AeroelasticSetup s =
      read_aeroelastic_file(test::source_dir() / "models/goland_wing/aeroelastic.yaml");
  const FlutterSweep pk = pk_flutter(s.structure, s.gaf, s.density, velocities());
  const FlutterSweep ss = ss_flutter(s.structure, s.fit, s.density, velocities());
  const FlutterCrossing* a = first_flutter(pk);
  const FlutterCrossing* b = first_flutter(ss);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_NEAR(a->value, 137.2, 0.02 * 137.2);
  EXPECT_NEAR(a->omega, 70.7, 0.02 * 70.7);
  EXPECT_NEAR(b->value, 137.2, 0.02 * 137.2);
  EXPECT_NEAR(b->omega, 70.7, 0.02 * 70.7);
  EXPECT_NEAR(a->value, b->value, 0.005 * a->value);
  EXPECT_NEAR(a->omega, b->omega, 0.005 * a->omega);
  std::printf("p-k: V = %.3f m/s, omega = %.3f rad/s; Roger SS: V = %.3f, omega = %.3f\n", a->value,
              a->omega, b->value, b->omega);
}

}  // namespace
}  // namespace ase
