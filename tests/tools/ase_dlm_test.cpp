// ase-dlm as a tool: the GAF file and the OUTPUT4 matrices it writes hold what the library
// calls (panel/nastran_aero_model.hpp, panel/dlm_gaf.hpp) give on the same deck, digit for
// digit after the file round trip; bad input exits 2 with the file and the value named.
#include <gtest/gtest.h>

#include "asekit/aero/gaf_file.hpp"
#include "asekit/io/mode_shapes.hpp"
#include "asekit/io/op4.hpp"
#include "asekit/panel/dlm_gaf.hpp"
#include "asekit/panel/nastran_aero_model.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

namespace fs = std::filesystem;

/// The test wing of tests/support (a flap over every box, a gust card, plunge and pitch modes)
/// with six (Mach, k) pairs.
fs::path wing_deck(const fs::path& dir) {
  return test::write_rectangular_wing(dir, "MKAERO1,0.,0.5,,,,,,,+M\n+M,0.,0.2,1.,,,,,\n");
}

TEST(AseDlm, GafFileHoldsTheLibraryForcesOfTheDeckPairs) {
  const fs::path dir = test::temp_dir();
  const fs::path deck = wing_deck(dir);
  const auto r =
      test::run_tool("ase-dlm", deck.string() + " --modes " + (dir / "modes.csv").string() +
                                    " --threads 1 -o " + (dir / "gaf.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("32 boxes, 2 modes, 1 control surfaces, 1 gust columns, 6 (Mach, k)"),
            std::string::npos)
      << r.out;
  const NastranAeroModel aero = read_nastran_aero_model(deck);
  const DlmModel model = nastran_dlm_model(aero, read_mode_shapes(dir / "modes.csv"), true);
  DlmOptions o;
  o.threads = 1;
  const GafSet want = dlm_gaf_set(model, aero.mach_k, o, {});
  const GafSet got = read_gaf_source(dir / "gaf.yaml");
  ASSERT_EQ(got.tables.size(), want.tables.size());
  for (std::size_t t = 0; t < want.tables.size(); ++t) {
    const GafTable &a = got.tables[t], &b = want.tables[t];
    EXPECT_EQ(a.mach, b.mach);
    ASSERT_EQ(a.k, b.k);
    EXPECT_EQ(a.control_names, std::vector<std::string>{"flap"});
    for (std::size_t i = 0; i < b.k.size(); ++i) {
      EXPECT_EQ(a.qhh[i], b.qhh[i]) << "Mach " << b.mach << ", k " << b.k[i];
      EXPECT_EQ(a.qhc[i], b.qhc[i]);
      EXPECT_EQ(a.qhg[i], b.qhg[i]);
    }
  }
}

TEST(AseDlm, Op4OutputIsQhhInThePairsOrder) {
  const fs::path dir = test::temp_dir();
  const fs::path deck = wing_deck(dir);
  const auto r =
      test::run_tool("ase-dlm", deck.string() + " --modes " + (dir / "modes.csv").string() +
                                    " --mach 0.3 --k 0.1,0.4 --no-gust --threads 1 -q -o " +
                                    (dir / "qhh.op4").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;  // -q: no summary
  const auto m = read_op4(dir / "qhh.op4");
  ASSERT_EQ(m.size(), 2u);
  const DlmModel model =
      nastran_dlm_model(read_nastran_aero_model(deck), read_mode_shapes(dir / "modes.csv"), false);
  DlmOptions o;
  o.threads = 1;
  const auto q = dlm_generalized_forces(model, mkaero_pairs({0.3}, {0.1, 0.4}), o, {});
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(m[i].values.rows(), 2);
    // The text OUTPUT4 format carries 16 significant digits (E23.16), not the shortest
    // round-trip text: 1e-12 relative.
    EXPECT_LT((m[i].values - q[i].leftCols(2)).norm(), 1e-12 * q[i].norm()) << i;
  }
}

TEST(AseDlm, SupersonicMachAndMissingPairsExitTwo) {
  const fs::path dir = test::temp_dir();
  const fs::path deck = wing_deck(dir);
  const std::string modes = " --modes " + (dir / "modes.csv").string();
  auto r = test::run_tool(
      "ase-dlm", deck.string() + modes + " --mach 1.2 --k 0.1 -o " + (dir / "g.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("1.2"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "g.yaml"));
  r = test::run_tool("ase-dlm", deck.string() + modes + " --k 0.1 -o " + (dir / "g.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--mach and --k go together"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ase
