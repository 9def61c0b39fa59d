// ase-dlm as a tool: the GAF file and the OUTPUT4 matrices it writes hold what the library
// calls (panel/nastran_aero_model.hpp, panel/dlm_gaf.hpp) give on the same deck, digit for
// digit after the file round trip; bad input exits 2 with the file and the value named.
#include <gtest/gtest.h>

#include <fstream>

#include "asekit/aero/gaf_file.hpp"
#include "asekit/io/mode_shapes.hpp"
#include "asekit/io/op4.hpp"
#include "asekit/panel/dlm_gaf.hpp"
#include "asekit/panel/nastran_aero_model.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

namespace fs = std::filesystem;

/// A rectangular wing (semispan 4, chord 1, x-z symmetry) of 8 x 4 boxes with a flap over every
/// box, a gust card and two modes (plunge, pitch about the quarter chord).
fs::path wing_deck(const fs::path& dir) {
  std::ofstream(dir / "wing.bdf") << "AERO,0,1.,1.,1.225,1\n"
                                     "CAERO1,100,1,0,8,4,,,1,+C\n"
                                     "+C,0.,0.,0.,1.,0.,4.,0.,1.\n"
                                     "PAERO1,1\n"
                                     "SPLINE1,200,100,100,131,7\n"
                                     "GRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,3,,0.,4.,0.\n"
                                     "GRID,4,,1.,4.,0.\nGRID,5,,0.5,2.,0.\n"
                                     "SET1,7,1,THRU,5\n"
                                     "CORD2R,5,0,0.25,0.,0.,0.25,0.,1.,+R\n"
                                     "+R,1.25,0.,0.\n"
                                     "AESURF,1,flap,5,10\n"
                                     "AELIST,10,100,THRU,131\n"
                                     "GUST,1,1,1.,0.3,1.\n"
                                     "MKAERO1,0.,0.5,,,,,,,+M\n"
                                     "+M,0.,0.2,1.,,,,,\n";
  std::ofstream csv(dir / "modes.csv");
  csv << "mode,freq_hz,generalized_mass,grid,t1,t2,t3,r1,r2,r3\n";
  const double x[5] = {0.0, 1.0, 0.0, 1.0, 0.5};
  for (int g = 0; g < 5; ++g) csv << "1,1,1," << g + 1 << ",0,0,1,0,0,0\n";
  for (int g = 0; g < 5; ++g) csv << "2,2,1," << g + 1 << ",0,0," << -(x[g] - 0.25) << ",0,1,0\n";
  return dir / "wing.bdf";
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
