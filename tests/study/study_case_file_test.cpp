// The cases: section of study files (lib/study/case_file.hpp, docs/studies.md).
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "asekit/core/error.hpp"
#include "asekit/io/document.hpp"
#include "asekit/study/case_file.hpp"
#include "asekit/study/executor.hpp"
#include "support/test_support.hpp"

namespace {

using namespace ase;

CaseTable read(const std::string& text) {
  const auto dir = ase::test::temp_dir();
  std::ofstream(dir / "s.yaml") << text;
  std::ofstream(dir / "c.csv") << "mass,cg\nlight,0.2\nheavy,0.3\n";
  return read_study_cases(Document::load(dir / "s.yaml").root()["cases"]);
}

TEST(StudyCaseFile, ParametersInFileOrderEntriesCombined) {
  const CaseTable t = read(
      "cases:\n  grid:\n    velocity: [100, 200]\n    altitude: [0, 5000, 10000]\n"
      "  csv: c.csv\n");
  ASSERT_EQ(t.names, (std::vector<std::string>{"velocity", "altitude", "mass", "cg"}));
  ASSERT_EQ(t.size(), 12u);
  EXPECT_EQ(t.cases[0], (std::vector<std::string>{"100", "0", "light", "0.2"}));
  EXPECT_EQ(t.cases[3], (std::vector<std::string>{"100", "5000", "heavy", "0.3"}));
  EXPECT_EQ(t.cases[11], (std::vector<std::string>{"200", "10000", "heavy", "0.3"}));
  const CaseTable l = read("cases:\n  list:\n    - {z: 1, a: x}\n    - {z: 2, a: y}\n");
  EXPECT_EQ(l.names, (std::vector<std::string>{"z", "a"}));
  EXPECT_EQ(l.cases[1], (std::vector<std::string>{"2", "y"}));
}

TEST(StudyCaseFile, ErrorsNameTheFileAndLine) {
  try {
    read("cases:\n  grid:\n    velocity: []\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:3:5: key '/cases/grid'"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("'velocity' has zero values"), std::string::npos);
  }
  EXPECT_THROW(read("model: x.yaml\n"), InputError);
}

// A misspelled entry of `cases` is an error naming the file, line, column and key and listing
// the allowed entries (io/document.hpp message format).
TEST(StudyCaseFile, MisspelledEntryNamesFileLineKeyAndAllowedEntries) {
  try {
    read("model: x.yaml\ncases:\n  grid: {v: [1, 2]}\n  zpi: {sigma: [1, 2]}\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:4:3: key '/cases/zpi': found an unknown key, "
                                         "expected one of grid, zip, list or csv"),
              std::string::npos)
        << e.what();
  }
  try {
    read("cases:\n  grid: {v: [[1], 2]}\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:2:14: key '/cases/grid/v/0': found a list"),
              std::string::npos)
        << e.what();
  }
}

// Runner overhead: trivial cases per second through the ordered, flushed table (docs/studies.md
// quotes this measurement). The assertion is the table's completeness.
TEST(StudyCaseFile, TrivialCasesThroughTheRunner) {
  std::vector<std::string> v;
  for (int i = 0; i < 20000; ++i) v.push_back(std::to_string(i));
  const CaseTable t = grid_cases({{"i", v}}, "g");
  const auto dir = ase::test::temp_dir();
  StudyRunOptions o;
  o.result_columns = {"y"};
  o.csv = dir / "t.csv";
  o.jsonl = dir / "t.jsonl";
  for (int threads : {1, 2}) {
    o.threads = threads;
    const auto start = std::chrono::steady_clock::now();
    const StudySummary s = run_study(
        t, [&](std::size_t k) { return std::vector<std::string>{t.cases[k][0]}; }, o);
    const double sec =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(s.ran, 20000u);
    RecordProperty("cases_per_second_threads_" + std::to_string(threads),
                   std::to_string(static_cast<long>(20000 / sec)));
    std::printf("trivial cases, %d thread(s): %.0f cases/s\n", threads, 20000 / sec);
  }
  const std::string csv = ase::test::read_text(o.csv);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 20001);
}

}  // namespace
