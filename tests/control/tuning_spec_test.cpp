// control/tuning_spec.hpp as a library user calls it: read a tuning file, build the problem,
// report it, without the tool. Plant names from file stems, name-ordered weights, a model plant
// without an opener, and YAML quoting that the project's reader reads back.
#include "asekit/control/tuning_spec.hpp"

#include <gtest/gtest.h>

#include "asekit/core/error.hpp"
#include "support/test_support.hpp"

namespace {

using namespace ase;

const std::string kPlant =
    (test::source_dir() / "models/two_dof_oscillator/two_dof_oscillator.yaml").string();

TEST(TuningSpec, ReadBuildAndReport) {
  const auto dir = test::temp_dir();
  test::write_text(dir / "t.yaml", "plants:\n  - {file: " + kPlant +
                                       "}\nmeasured: [disp1, vel2]\ninputs: [force2]\n"
                                       "performance: {disp1: 1}\neffort: {force2: 0.1}\n"
                                       "constraints:\n  rms: {force2: 5, disp1: 3}\n");
  const TuningSpec spec = read_tuning_spec(dir / "t.yaml");
  ASSERT_EQ(spec.plants.size(), 1u);
  EXPECT_EQ(spec.plants[0].name, "");
  ASSERT_EQ(spec.rms_limits.size(), 2u);
  EXPECT_EQ(spec.rms_limits[0].name, "disp1");  // name order, as the rows always were
  EXPECT_EQ(spec.rms_limits[0].ref.pointer, "/constraints/rms/disp1");
  const TuningStudy study = build_tuning_study(spec);
  ASSERT_EQ(study.problem.plants.size(), 1u);
  EXPECT_EQ(study.problem.plants[0].name, "two_dof_oscillator");
  EXPECT_EQ(study.z_names, (std::vector<std::string>{"disp1", "force2"}));
  const ResultDocument doc = tuning_report(study, nullptr);
  EXPECT_EQ(doc.table("plants").rows.size(), 1u);
  EXPECT_EQ(doc.table("poles").rows.size(), 4u);
  EXPECT_EQ(doc.table("signals").rows.size(), 4u);  // 2 weighted + 2 limited
}

TEST(TuningSpec, ModelPlantNeedsAnOpener) {
  const auto dir = test::temp_dir();
  test::write_text(dir / "t.yaml",
                   "plants:\n  - {model: wing.yaml, operating_points: [{V: 100}]}\n"
                   "measured: [a]\ninputs: [b]\nperformance: {a: 1}\n");
  const TuningSpec spec = read_tuning_spec(dir / "t.yaml");
  EXPECT_EQ(spec.plants[0].model, dir / "wing.yaml");
  EXPECT_THROW(build_tuning_study(spec), InputError);
}

TEST(TuningSpec, YamlQuoteReadsBack) {
  for (const std::string name : {"plain", "a: b", "q\"uote", "back\\slash", "#hash", "- dash"}) {
    const Document d =
        Document::parse("k: " + yaml_quote(name) + "\n", "q.yaml", Document::Syntax::yaml);
    EXPECT_EQ(d.root()["k"].text(), name);
  }
}

}  // namespace
