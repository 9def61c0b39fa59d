// The one output module (io/result_writer.hpp): the same document as text, CSV and JSON; the
// CSV is plain (one header, no comment lines) and round-trips the numbers exactly; several
// tables go to sidecar files; infinities are refused without writing anything.
#include "asekit/io/result_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "asekit/core/error.hpp"
#include "asekit/io/atomic_file.hpp"
#include "asekit/io/text_fields.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

ResultDocument locus_document() {
  ResultDocument d;
  d.tool = "ase-rlocus";
  d.metadata = {{"plant", "goland, \"wing\".yaml"}};
  ResultTable poles("branches", {{"gain", ""}, {"branch", ""}, {"freq_hz", "Hz"}, {"note", ""}});
  poles.add_row({0.15, 1LL, 0.1 + 0.2, std::string("a, \"b\"")});
  poles.add_row({-5.0, 2LL, std::numeric_limits<double>::quiet_NaN(), std::monostate{}});
  ResultTable crossings("crossings", {{"gain", ""}, {"stable", ""}});
  crossings.add_row({-2.5, true});
  d.tables = {poles, crossings};
  return d;
}

TEST(ResultWriter, CsvIsPlainAndRoundTripsNumbersExactly) {
  std::ostringstream s;
  ResultDocument d = locus_document();
  d.tables.resize(1);
  write_result(s, d, OutputFormat::csv);
  std::istringstream in(s.str());
  std::string header, row1, row2, extra;
  std::getline(in, header);
  std::getline(in, row1);
  std::getline(in, row2);
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_EQ(header, "gain,branch,freq_hz,note");
  std::vector<std::string> f;
  ASSERT_TRUE(split_csv_line(row1, f));
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0], "0.15");
  EXPECT_EQ(std::stod(f[2]), 0.1 + 0.2);  // shortest text that parses back exactly
  EXPECT_EQ(f[3], "a, \"b\"");
  EXPECT_EQ(row2, "-5,2,,");  // NaN and missing are empty fields
}

TEST(ResultWriter, JsonHasToolMetadataUnitsAndNulls) {
  std::ostringstream s;
  write_result(s, locus_document(), OutputFormat::json);
  const auto j = nlohmann::json::parse(s.str());
  EXPECT_EQ(j["tool"], "ase-rlocus");
  EXPECT_EQ(j["metadata"]["plant"], "goland, \"wing\".yaml");
  const auto& b = j["tables"]["branches"];
  EXPECT_EQ(b["columns"][2]["unit"], "Hz");
  EXPECT_EQ(b["rows"][0]["freq_hz"].get<double>(), 0.1 + 0.2);
  EXPECT_EQ(b["rows"][0]["branch"].get<long long>(), 1);
  EXPECT_TRUE(b["rows"][1]["freq_hz"].is_null());
  EXPECT_TRUE(j["tables"]["crossings"]["rows"][0]["stable"].get<bool>());
}

TEST(ResultWriter, TextTableAlignsColumnsAndShowsUnits) {
  std::ostringstream s;
  write_result(s, locus_document(), OutputFormat::text);
  const std::string t = s.str();
  EXPECT_NE(t.find("branches:\ngain  branch  freq_hz"), std::string::npos) << t;
  EXPECT_NE(t.find("[Hz]"), std::string::npos);
  EXPECT_NE(t.find("crossings:"), std::string::npos);
}

TEST(ResultWriter, SeveralCsvTablesGoToSidecarFiles) {
  const auto dir = test::temp_dir();
  write_result(dir / "locus.csv", locus_document(), OutputFormat::csv, std::cout);
  EXPECT_EQ(test::read_text(dir / "locus.crossings.csv"), "gain,stable\n-2.5,true\n");
  EXPECT_EQ(test::read_text(dir / "locus.csv").substr(0, 24), "gain,branch,freq_hz,note");
}

// The main file and its sidecars are one transaction (io/atomic_file.hpp): a sidecar that
// cannot be written (its path is a folder, refused even for root) leaves no new file, and a
// previous main file keeps its content.
TEST(ResultWriter, AnUnwritableSidecarLeavesNoNewFile) {
  const auto dir = test::temp_dir() / "sidecars";
  std::filesystem::create_directories(dir / "locus.crossings.csv");
  { std::ofstream(dir / "locus.csv") << "previous\n"; }
  try {
    write_result(dir / "locus.csv", locus_document(), OutputFormat::csv, std::cout);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("locus.crossings.csv: cannot write (it is a folder)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(test::read_text(dir / "locus.csv"), "previous\n");
  std::size_t entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) (void)e, ++entries;
  EXPECT_EQ(entries, 2u);  // locus.csv and the folder: no temporary left
}

TEST(OutputTransaction, StagesUntilCommitAndRemovesOnDestruction) {
  const auto dir = test::temp_dir() / "transaction";
  std::filesystem::create_directories(dir);
  auto count = [&] {
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) (void)e, ++n;
    return n;
  };
  {
    OutputTransaction t;
    write_text_atomically(dir / "a.txt", [](std::ostream& o) { o << "a1"; });
    write_text_atomically(dir / "a.txt", [](std::ostream& o) { o << "a2"; });  // replaces a1
    {
      OutputTransaction inner;  // joins the outer one
      write_text_atomically(dir / "b.txt", [](std::ostream& o) { o << "b"; });
      inner.commit();
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "a.txt"));
    EXPECT_FALSE(std::filesystem::exists(dir / "b.txt"));
    EXPECT_EQ(count(), 2u);  // the staged temporaries
    t.commit();
  }
  EXPECT_EQ(test::read_text(dir / "a.txt"), "a2");
  EXPECT_EQ(test::read_text(dir / "b.txt"), "b");
  {
    OutputTransaction t;
    write_text_atomically(dir / "c.txt", [](std::ostream& o) { o << "c"; });
  }  // not committed
  EXPECT_FALSE(std::filesystem::exists(dir / "c.txt"));
  EXPECT_EQ(count(), 2u);
  // Without a transaction a write is renamed at once.
  write_text_atomically(dir / "d.txt", [](std::ostream& o) { o << "d"; });
  EXPECT_EQ(test::read_text(dir / "d.txt"), "d");
}

TEST(ResultWriter, InfinityIsRefusedAndNothingIsWritten) {
  ResultDocument d = locus_document();
  d.tables[1].add_row({std::numeric_limits<double>::infinity(), false});
  const auto dir = test::temp_dir();
  try {
    write_result(dir / "locus.csv", d, OutputFormat::csv, std::cout);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("table 'crossings', column 'gain', row 2"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "locus.csv"));
}

TEST(ResultWriter, FormatFromOptionThenExtensionThenDefault) {
  EXPECT_EQ(resolve_output_format("json", "x.csv", OutputFormat::text), OutputFormat::json);
  EXPECT_EQ(resolve_output_format("", "x.CSV", OutputFormat::text), OutputFormat::csv);
  EXPECT_EQ(resolve_output_format("", "x.json", OutputFormat::csv), OutputFormat::json);
  EXPECT_EQ(resolve_output_format("", "", OutputFormat::csv), OutputFormat::csv);
  EXPECT_THROW(resolve_output_format("xml", "", OutputFormat::csv), InputError);
}

TEST(TextFields, CsvQuoteAndSplitRoundTrip) {
  const std::vector<std::string> fields = {"plain", "a,b", "say \"hi\"", ""};
  std::string line;
  for (std::size_t k = 0; k < fields.size(); ++k) line += (k ? "," : "") + csv_quote(fields[k]);
  std::vector<std::string> back;
  ASSERT_TRUE(split_csv_line(line, back));
  EXPECT_EQ(back, fields);
  EXPECT_FALSE(split_csv_line("\"open", back));
  EXPECT_EQ(json_quote("a\"b\\\n"), "\"a\\\"b\\\\\\u000a\"");
}

}  // namespace
}  // namespace ase
