// ase-reduce run as a user runs it: JSON keys, the reduced file keeps the signals, the frequency
// CSV, and clear errors with exit status 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <nlohmann/json.hpp>

#include "../reduce/reduce_test_models.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/io/text_fields.hpp"
#include "asekit/reduce/reduction_run.hpp"
#include "reduce_report.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

fs::path plant_file(const fs::path& dir) {
  const StateSpace s = test::random_stable(12, 2, 2, 21);
  SignalList in = default_signals("aileron", 2), out = default_signals("accel", 2);
  const StateSpace named(s.A(), s.B(), Matrix::Ones(12, 1), s.C(), s.D(), Matrix::Zero(2, 1), {},
                         in, default_signals("gust", 1), out);
  const fs::path p = dir / "plant.yaml";
  write_model(AnyModel(named), p);
  return p;
}

TEST(AseReduce, BalancedJsonHasHsvOrderBoundAndError) {
  const fs::path dir = test::temp_dir(), plant = plant_file(dir), out = dir / "r.yaml",
                 csv = dir / "fr.csv";
  const auto r = test::run_tool("ase-reduce", quoted(plant) + " --method balanced --order 5 -o " +
                                                  quoted(out) + " --format json --freq-csv " +
                                                  quoted(csv) + " --freq-points 50");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = test::flat_reduce_report(nlohmann::json::parse(r.out));
  EXPECT_EQ(j.at("order"), 5);
  EXPECT_EQ(j.at("hsv").size(), 12u);
  const double bound = j.at("bound"), err = j.at("error_hinf");
  EXPECT_LE(err, bound * (1 + 1e-9));
  EXPECT_GE(err, j.at("hsv")[5].get<double>() * (1 - 1e-9));
  const StateSpace red = read_state_space(out);
  EXPECT_EQ(red.num_states(), 5);
  EXPECT_EQ(red.inputs()[1].name, "aileron2");
  EXPECT_EQ(red.disturbances()[0].name, "gust1");
  EXPECT_EQ(red.states()[0].name, "hsv1");
  const std::string text = test::read_text(csv);
  EXPECT_THAT(text, HasSubstr("freq_hz,sigma_max_full,sigma_max_reduced,sigma_max_error\n"));
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 51);
}

TEST(AseReduce, SpaTableAndModalJson) {
  const fs::path dir = test::temp_dir(), plant = plant_file(dir), out = dir / "r.yaml";
  auto r =
      test::run_tool("ase-reduce", quoted(plant) + " --method spa --tol 1e-3 -o " + quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("hsv:"));
  EXPECT_THAT(r.out, HasSubstr("error_hinf"));
  r = test::run_tool("ase-reduce", quoted(plant) + " --method modal --order 2 -o " + quoted(out) +
                                       " --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = test::flat_reduce_report(nlohmann::json::parse(r.out));
  EXPECT_TRUE(j.at("bound").is_null());
  EXPECT_TRUE(j.at("error_hinf").is_number());
  int kept = 0;
  for (const auto& m : j.at("modes")) kept += m.at("kept").get<bool>();
  EXPECT_EQ(kept, 2);
}

TEST(AseReduce, ClearErrors) {
  const fs::path dir = test::temp_dir(), plant = plant_file(dir), out = dir / "r.yaml";
  auto r = test::run_tool("ase-reduce", quoted(plant) + " --order 13 -o " + quoted(out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("outside 0..12"));
  r = test::run_tool("ase-reduce", quoted(plant) + " --tol 0 -o " + quoted(out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("must be positive"));
  r = test::run_tool("ase-reduce", quoted(plant) + " --tol -1 -o " + quoted(out));
  EXPECT_EQ(r.exit_code, 2);
  r = test::run_tool("ase-reduce", quoted(plant) + " -o " + quoted(out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("either an order or a tolerance"));
  r = test::run_tool("ase-reduce",
                     quoted(plant) + " --order 3 --outputs 'nosuch' -o " + quoted(out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("no output matches 'nosuch'"));
  EXPECT_FALSE(fs::exists(out));
  // A bundled model without inputs (an OpenFAST .lin file linearized without controls).
  r = test::run_tool("ase-reduce",
                     quoted(test::source_dir() / "models/nrel5mw_parked/nrel5mw_parked.lin") +
                         " --order 4 -o " + quoted(out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("no inputs or disturbances selected"));
  // A model without outputs.
  const StateSpace s = test::random_stable(4, 1, 1, 5);
  const fs::path no_out = dir / "no_outputs.yaml";
  write_model(AnyModel(StateSpace::without_disturbances(s.A(), s.B(), Matrix(0, 4), Matrix(0, 1))),
              no_out);
  r = test::run_tool("ase-reduce", quoted(no_out) + " --order 2 -o " + quoted(out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("no outputs selected"));
  EXPECT_FALSE(fs::exists(out));
}

// --band with balanced truncation: frequency-limited Gramians, no a-priori bound.
TEST(AseReduce, FrequencyLimitedBalancing) {
  const fs::path dir = test::temp_dir(), plant = plant_file(dir), out = dir / "r.yaml";
  auto r =
      test::run_tool("ase-reduce", quoted(plant) + " --method balanced --band 0.1,2 --order 4 -o " +
                                       quoted(out) + " --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = test::flat_reduce_report(nlohmann::json::parse(r.out));
  EXPECT_EQ(j.at("method"), "balanced-band");
  EXPECT_TRUE(j.at("bound").is_null());
  EXPECT_EQ(j.at("band_low_hz"), 0.1);
  EXPECT_EQ(j.at("band_high_hz"), 2.0);
  EXPECT_EQ(j.at("hsv").size(), 12u);
  EXPECT_TRUE(j.at("error_hinf").is_number());
  r = test::run_tool("ase-reduce", quoted(plant) + " --band 0.1,2 --order 4 -o " + quoted(out));
  EXPECT_THAT(r.out, HasSubstr("balanced-band"));
  r = test::run_tool("ase-reduce",
                     quoted(plant) + " --method spa --band 0.1,2 --order 4 -o " + quoted(out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("not to SPA"));
  r = test::run_tool("ase-reduce", quoted(plant) + " --band 2,1 --order 4 -o " + quoted(out));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("expected 0 <= w1 < w2"));
}

// --common-basis: one -o per PLANT, the CSV gets a plant column, and the misuses are refused.
TEST(AseReduce, CommonBasisOutputsAndErrors) {
  const fs::path dir = test::temp_dir(), plant = plant_file(dir), csv = dir / "fr.csv";
  const fs::path a = dir / "a.yaml", b = dir / "b.yaml";
  auto r = test::run_tool("ase-reduce", quoted(plant) + " " + quoted(plant) +
                                            " --common-basis --order 4 -o " + quoted(a) + " -o " +
                                            quoted(b) + " --freq-csv " + quoted(csv) +
                                            " --freq-points 10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("balanced-common"));
  EXPECT_THAT(r.out, HasSubstr("hsv:"));
  EXPECT_EQ(read_state_space(a).num_states(), 4);
  EXPECT_EQ(read_state_space(b).states()[3].name, "common4");
  const std::string text = test::read_text(csv);
  EXPECT_THAT(text, HasSubstr("plant,freq_hz,sigma_max_full,sigma_max_reduced,sigma_max_error\n"));
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 21);
  // Two plants need --common-basis; the number of outputs must match; balanced only.
  r = test::run_tool("ase-reduce", quoted(plant) + " " + quoted(plant) + " --order 4 -o " +
                                       quoted(a) + " -o " + quoted(b));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--common-basis"));
  r = test::run_tool("ase-reduce", quoted(plant) + " " + quoted(plant) +
                                       " --common-basis --order 4 -o " + quoted(dir / "c.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("one -o per PLANT (found 2 plants and 1 outputs)"));
  r = test::run_tool("ase-reduce", quoted(plant) + " --common-basis --method spa --order 4 -o " +
                                       quoted(dir / "c.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("balanced truncation only"));
  EXPECT_FALSE(fs::exists(dir / "c.yaml"));
}

// The report is reduce/reduction_run.hpp's document: --report FILE.csv writes the summary to
// FILE.csv and the further tables beside it, columns and values those of the library call.
TEST(AseReduce, CsvReportIsTheLibraryDocument) {
  const fs::path dir = test::temp_dir(), plant = plant_file(dir);
  ReductionRequest q;
  q.plants = {plant};
  q.outputs = {dir / "lib.yaml"};
  q.method = "modal";
  q.order = 2;
  const ReductionRun lib = run_reduction(q);
  const auto r = test::run_tool("ase-reduce", quoted(plant) + " --method modal --order 2 -o " +
                                                  quoted(dir / "r.yaml") + " --report " +
                                                  quoted(dir / "rep.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  for (const char* name : {"summary", "modes"}) {
    const ResultTable& t = lib.document.table(name);
    const fs::path file = std::string(name) == "summary" ? dir / "rep.csv" : dir / "rep.modes.csv";
    std::istringstream in(test::read_text(file));
    std::string line;
    ASSERT_TRUE(std::getline(in, line)) << file;
    std::vector<std::string> header, cells;
    ASSERT_TRUE(split_csv_line(line, header));
    ASSERT_EQ(header.size(), t.columns.size()) << name;
    for (std::size_t c = 0; c < header.size(); ++c) EXPECT_EQ(header[c], t.columns[c].name);
    std::size_t rows = 0;
    for (; std::getline(in, line); ++rows) {
      ASSERT_LT(rows, t.rows.size());
      ASSERT_TRUE(split_csv_line(line, cells));
      ASSERT_EQ(cells.size(), t.columns.size());
      for (const char* c : {"error_hinf", "freq_hz", "damping"}) {
        const auto k = std::find_if(t.columns.begin(), t.columns.end(),
                                    [&](const TableColumn& col) { return col.name == c; });
        if (k == t.columns.end()) continue;
        const auto i = static_cast<std::size_t>(k - t.columns.begin());
        EXPECT_EQ(std::stod(cells[i]), std::get<double>(t.rows[rows][i])) << name << " " << c;
      }
    }
    EXPECT_EQ(rows, t.rows.size()) << name;
  }
  // Modal truncation: no a-priori bound, an achieved error, two of the oscillator-like modes kept.
  const ResultTable& s = lib.document.table("summary");
  EXPECT_TRUE(std::holds_alternative<std::monostate>(s.rows[0][s.column("bound")]));
  EXPECT_EQ(std::get<std::string>(s.rows[0][s.column("method")]), "modal");
}

// --dofs on a second-order model: CAMRAD's quasi-static reduction, its row in the summary.
TEST(AseReduce, QuasiStaticSummaryRow) {
  const fs::path dir = test::temp_dir(), out = dir / "qs.yaml";
  const fs::path osc = test::source_dir() / "models/two_dof_oscillator/two_dof_oscillator.yaml";
  const auto r = test::run_tool("ase-reduce", quoted(osc) + " --method residualize --dofs q2 -o " +
                                                  quoted(out) + " --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = test::flat_reduce_report(nlohmann::json::parse(r.out));
  EXPECT_EQ(j.at("method"), "quasi-static");
  EXPECT_EQ(j.at("original_order"), 2);
  EXPECT_EQ(j.at("order"), 1);
  EXPECT_TRUE(j.at("error_hinf").is_null());
  const AnyModel m = read_model(out);
  const auto& so = std::get<SecondOrderModel>(m);
  EXPECT_EQ(so.num_dofs(), 1);
  EXPECT_EQ(so.dofs[0].name, "q1");
}

}  // namespace
}  // namespace ase
