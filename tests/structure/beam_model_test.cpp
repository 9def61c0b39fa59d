// Unit tests of lib/structure: assembly properties, dense and sparse paths, modal model, fan
// plot tracking, model files and error messages. Reference values are analytic.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "asekit/analysis/mode_tracking.hpp"
#include "asekit/core/error.hpp"
#include "asekit/io/matrix_market.hpp"
#include "asekit/structure/beam_file.hpp"
#include "asekit/structure/external_model.hpp"
#include "asekit/structure/fan_plot.hpp"
#include "asekit/core/sweep_range.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

using ::testing::HasSubstr;

BeamModel cantilever(int elements) {
  BeamModel b;
  b.name = "cantilever";
  b.length = std::sqrt(1000.0);
  b.elements = elements;
  b.properties.mass = PropertyTable::uniform(100.0);
  b.properties.ei_flap = PropertyTable::uniform(1e8);
  b.properties.ei_lag = PropertyTable::uniform(1e9);
  b.properties.gj = PropertyTable::uniform(1e5);
  b.properties.ea = PropertyTable::uniform(1e9);
  b.properties.mass_radius_y = PropertyTable::uniform(0.1);
  b.properties.mass_radius_z = PropertyTable::uniform(1e-3);
  return b;
}

TEST(BeamAssembly, TotalMassAndSymmetry) {
  const BeamMatrices bm = assemble(cantilever(8));
  // Rigid translation along w of the free DOFs excludes the root; check M symmetric and
  // positive definite, K0 symmetric, G1 skew.
  const Matrix M(bm.M), K(bm.K0), G(bm.G1);
  EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm());
  EXPECT_LT((K - K.transpose()).norm(), 1e-12 * K.norm());
  EXPECT_LT((G + G.transpose()).norm(), 1e-12 * std::max(1.0, G.norm()));
  EXPECT_EQ(Eigen::LLT<Matrix>(M).info(), Eigen::Success);
}

TEST(BeamAssembly, PointMassAddsRigidBodyInertia) {
  // A free-free beam with a point mass: the rigid translation w = 1 has kinetic energy
  // (m L + M_tip) / 2 per unit speed squared.
  BeamModel b = cantilever(4);
  b.root = Boundary::free;
  b.masses.push_back({"tip", b.length, 500.0, {0, 0, 0}, {1, 1, 1, 0, 0, 0}});
  const BeamMatrices bm = assemble(b);
  Vector q = Vector::Zero(bm.size());
  for (int i = 0; i < bm.size(); ++i)
    if (bm.dofs[static_cast<std::size_t>(i)].kind == DofKind::flap) q(i) = 1.0;
  EXPECT_NEAR(q.dot(bm.M * q), 100.0 * b.length + 500.0, 1e-8 * 3662.3);
  // and six rigid-body modes are flagged with a warning naming the beam.
  ModeOptions o;
  o.count = 8;
  const BeamModalResult r = compute_modes(bm, 0.0, o);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_THAT(r.warnings[0], HasSubstr("cantilever"));
  EXPECT_THAT(r.warnings[0], HasSubstr("rigid-body"));
  EXPECT_EQ(r.modes[0].type, "rigid");
}

TEST(EigenPaths, SparseAndDenseGiveTheSameModes) {
  const BeamMatrices bm = assemble(cantilever(30));
  ModeOptions dense, sparse;
  dense.count = sparse.count = 12;
  dense.method = EigenMethod::dense;
  sparse.method = EigenMethod::sparse;
  dense.gyroscopic = sparse.gyroscopic = false;
  const BeamModalResult a = compute_modes(bm, 5.0, dense), b = compute_modes(bm, 5.0, sparse);
  ASSERT_EQ(a.modes.size(), 12u);
  ASSERT_EQ(b.modes.size(), 12u);
  EXPECT_EQ(b.method, "sparse-lanczos-cholmod");
  for (int i = 0; i < 12; ++i) {
    EXPECT_NEAR(a.modes[i].frequency / b.modes[i].frequency, 1.0, 1e-9) << i;
    EXPECT_GT(mac(a.modes[i].shape, b.modes[i].shape), 0.999999) << i;
    EXPECT_EQ(a.modes[i].type, b.modes[i].type) << i;
  }
  // With G: full quadratic (dense) against the quadratic problem projected on 24 symmetric
  // modes (sparse path): the axial modes that Coriolis couples to lag lie outside the basis,
  // so agreement is to the projection error.
  dense.gyroscopic = sparse.gyroscopic = true;
  dense.count = sparse.count = 4;
  const BeamModalResult c = compute_modes(bm, 5.0, dense), d = compute_modes(bm, 5.0, sparse);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(c.modes[i].frequency / d.modes[i].frequency, 1.0, 1e-4);
}

TEST(ModalModel, GeneralizedMatricesAndShapes) {
  const BeamMatrices bm = assemble(cantilever(10));
  BeamModeSelection sel;
  sel.count = 3;
  sel.types = {"flap"};
  sel.damping = {0.02};
  const ModalModel mm = make_modal_model(bm, 0.0, sel);
  ASSERT_EQ(mm.num_modes(), 3);
  EXPECT_NEAR(mm.frequencies(0), 3.5160, 1e-3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(mm.types[static_cast<std::size_t>(i)], "flap");
    EXPECT_NEAR(mm.generalized_stiffness(i) / mm.generalized_mass(i),
                mm.frequencies(i) * mm.frequencies(i), 1e-8 * mm.frequencies(i) * mm.frequencies(i));
    EXPECT_NEAR(mm.model.Cd(i, i), 2 * 0.02 * mm.frequencies(i) * mm.generalized_mass(i), 1e-9);
    // Largest translation is 1: the tip for a cantilever's first mode.
    EXPECT_NEAR(mm.node_shapes.col(i).cwiseAbs().maxCoeff(), 1.0, 1e-12);
  }
  // First mode: tip w = 1; a uniform cantilever's generalized mass is m L / 4.
  EXPECT_NEAR(mm.shapes_at(bm.node_x.back())(2, 0), 1.0, 1e-12);
  EXPECT_NEAR(mm.generalized_mass(0), 100.0 * std::sqrt(1000.0) / 4.0, 1e-3 * 790.6);
  // Interpolated shape between nodes agrees with the node values at nodes.
  EXPECT_NEAR(mm.shapes_at(bm.node_x[3])(2, 1), mm.node_shapes(6 * 3 + 2, 1), 1e-12);
  EXPECT_EQ(mm.model.dofs[0].name, "mode1");
  BeamModeSelection none;
  none.types = {"axial"};
  none.max_frequency = 1.0;
  EXPECT_THROW(make_modal_model(bm, 0.0, none), InputError);
}

TEST(FanPlot, BranchesKeepTheirNumberThroughACrossing) {
  // Flap 3rd mode (~62 rad/s at rest, rising with Omega) crosses torsion 2nd (~47 + slow rise)?
  // Use lag 1 (11.1 -> 19.3) and flap 2 / torsion 1 (15.7 -> 52.4): torsion 1 crosses lag 1
  // and flap modes; MAC tracking keeps each branch's type along the sweep.
  BeamModel b = cantilever(10);
  b.active.axial = false;
  const BeamMatrices bm = assemble(b);
  ModeOptions o;
  o.count = 6;
  const FanPlot fp =
      fan_plot(bm, parse_sweep_range("rotor_speed=0:5:50", false, "--sweep").values(), o, 2);
  ASSERT_EQ(fp.speeds.size(), 11u);
  std::map<int, std::string> type_of;
  for (const auto& p : fp.points) {
    if (p.mode > 4) continue;  // the top candidates may change set at the edge
    if (!type_of.count(p.mode)) type_of[p.mode] = p.type;
    EXPECT_EQ(p.type, type_of[p.mode]) << "branch " << p.mode << " at " << p.rotor_speed;
  }
}

TEST(BeamFile, ReadsBundledModelAndReportsErrorsWithLine) {
  const auto dir = test::temp_dir();
  const auto p = dir / "bad.yaml";
  {
    std::ofstream f(p);
    f << "structure:\n  name: b\n  length: 10\n  root: clamped\n  properties:\n"
         "    mass: [[0, 1], [0.5, 1], [0.4, 1], [1, 1]]\n    ei_flap: 1\n    ei_lag: 1\n"
         "    gj: 1\n    ea: 1\n    mass_radius_y: 0.1\n";
  }
  try {
    read_beam_file(p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("mass"));
    EXPECT_THAT(e.what(), HasSubstr("not increasing"));
  }
  {
    std::ofstream f(p);
    f << "structure:\n  length: 10\n  root: clamped\n  properties:\n    mass: 1\n"
         "    ei_flap: -5\n    ei_lag: 1\n    gj: 1\n    ea: 1\n    mass_radius_y: 0.1\n";
  }
  EXPECT_THROW(
      {
        try {
          read_beam_file(p);
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr("ei_flap"));
          EXPECT_THAT(e.what(), HasSubstr("-5"));
          throw;
        }
      },
      InputError);
  {
    std::ofstream f(p);
    f << "structure:\n  length: 10\n  root: clamped\n  properties:\n    mass: 1\n    gj: 1\n";
  }
  EXPECT_THROW(
      {
        try {
          read_beam_file(p);
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr("ei_flap"));
          EXPECT_THAT(e.what(), HasSubstr("missing"));
          throw;
        }
      },
      InputError);
  {
    std::ofstream f(p);
    f << "structure:\n  length: 10\n  properties:\n    mass: 1\n";
  }
  EXPECT_THROW(
      {
        try {
          read_beam_file(p);
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr("root"));
          EXPECT_THAT(e.what(), HasSubstr("bad.yaml:2:3: key '/structure/root': found nothing"));
          throw;
        }
      },
      InputError);
  {
    std::ofstream f(p);
    f << "structure:\n  length: ten\n  root: clamped\n";
  }
  EXPECT_THROW(
      {
        try {
          read_beam_file(p);
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr("bad.yaml:2:11: key '/structure/length'"));
          EXPECT_THAT(e.what(), HasSubstr("found 'ten', expected a number"));
          throw;
        }
      },
      InputError);
  EXPECT_TRUE(is_structure_file(test::source_dir() / "models/uniform_blade/uniform_blade.yaml"));
}

// Every mapping of a beam file rejects an unknown key, naming the file, line, key and the
// allowed keys (io/document.hpp message format).
TEST(BeamFile, MisspelledKeyIsAnErrorListingTheAllowedKeys) {
  const auto dir = test::temp_dir();
  const auto p = dir / "typo.yaml";
  const auto message = [&](const std::string& text) {
    std::ofstream(p) << text;
    try {
      read_beam_file(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string base =
      "structure:\n  length: 10\n  root: clamped\n  properties:\n    mass: 1\n"
      "    ei_flap: 1\n    ei_lag: 1\n    gj: 1\n    ea: 1\n    mass_radius_y: 0.1\n";
  EXPECT_EQ(message(base), "no error");
  std::string m = message(base + "  elemnts: 20\n");
  EXPECT_THAT(m, HasSubstr("typo.yaml:11:3: key '/structure/elemnts'"));
  EXPECT_THAT(m, HasSubstr("expected one of"));
  EXPECT_THAT(m, HasSubstr("elements"));
  EXPECT_THAT(m, HasSubstr("point_masses"));
  m = message(base + "  rotation: {speed: 10, hub_raduis: 1}\n");
  EXPECT_THAT(m, HasSubstr("typo.yaml:11:"));
  EXPECT_THAT(m, HasSubstr("key '/structure/rotation/hub_raduis'"));
  EXPECT_THAT(m, HasSubstr("hub_radius"));
  m = message(base + "  point_masses:\n    - {x: 5, mas: 2}\n");
  EXPECT_THAT(m, HasSubstr("typo.yaml:12:"));
  EXPECT_THAT(m, HasSubstr("key '/structure/point_masses/0/mas'"));
  EXPECT_THAT(m, HasSubstr("inertia"));
  m = message("strucure:\n  length: 10\n");
  EXPECT_THAT(m, HasSubstr("typo.yaml:1:1: key '/strucure'"));
  EXPECT_THAT(m, HasSubstr("kind or structure"));
}

TEST(ExternalMatrices, MatrixMarketModalReduction) {
  // Export a beam's M and K, import them as external matrices: same frequencies.
  const BeamMatrices bm = assemble(cantilever(6));
  const auto dir = test::temp_dir();
  write_matrix_market(bm.M, dir / "M.mtx", true);
  write_matrix_market(bm.K0, dir / "K.mtx", true);
  BeamModeSelection sel;
  sel.count = 5;
  const ModalModel ext = modal_model_from_matrix_market(dir / "M.mtx", dir / "K.mtx", sel);
  const ModalModel own = make_modal_model(bm, 0.0, sel);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(ext.frequencies(i) / own.frequencies(i), 1.0, 1e-10);
  EXPECT_THROW(modal_model_from_matrix_market(dir / "M.mtx", dir / "missing.mtx", sel), InputError);
}

}  // namespace
}  // namespace ase
