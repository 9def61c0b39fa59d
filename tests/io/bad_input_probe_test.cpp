// Regression tests for the classes the bad-input probe of issue 21 found that were still open
// (docs/reliability.md, "Bad-input probe"): declared sizes in structured files bounded by the
// size limits, ordered lists checked where the file gives them, text that is not UTF-8 read as
// Latin-1 so that no output holds bytes that are not UTF-8, and a .mat cut at a variable
// boundary refused instead of read without its names.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

#include "asekit/core/error.hpp"
#include "asekit/core/limits.hpp"
#include "asekit/io/document.hpp"
#include "asekit/io/model_file.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

using testing::HasSubstr;
namespace fs = std::filesystem;

Document yaml(const std::string& text) {
  return Document::parse(text, "f.yaml", Document::Syntax::yaml);
}

template <typename E = InputError, typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "no error";
}

TEST(BadInputProbe, DeclaredSizesAreBoundedByTheLimitNotByInt) {
  const Document d = yaml("trim:\n  steps_per_rev: 1e12\n  small: 0\n  ok: 7.2e1\n");
  const Node t = d.root()["trim"];
  // Was: "found 1e12, expected an integer from -2147483648 to 2147483647" (and before that
  // -2147483648 itself).
  const std::string msg =
      error_of<LimitError>([&] { (void)t["steps_per_rev"].count(SizeLimit::azimuths, 8); });
  EXPECT_THAT(msg, HasSubstr("f.yaml:2:18: key '/trim/steps_per_rev': 1000000000000 exceeds the "
                             "limit azimuths = "));
  EXPECT_THAT(msg, HasSubstr("--limit azimuths=N"));
  EXPECT_THAT(error_of([&] { (void)t["small"].count(SizeLimit::azimuths, 8); }),
              HasSubstr("key '/trim/small': found 0, expected an integer >= 8"));
  EXPECT_EQ(t["ok"].count(SizeLimit::azimuths), 72);
  EXPECT_EQ(t["absent"].count_or(36, SizeLimit::azimuths), 36);
  // Raising the limit admits the value (as far as int goes).
  set_size_limit(SizeLimit::azimuths, 2000000000);
  const Document d2 = yaml("n: 1500000000\n");
  EXPECT_EQ(d2.root()["n"].count(SizeLimit::azimuths), 1500000000);
  reset_size_limits();
}

TEST(BadInputProbe, IncreasingListsNameTheEntry) {
  const Document d = yaml("aero:\n  k: [0, 0.05, 0.02, 0.1]\n");
  // Was: "strip theory GAF table: k list not strictly increasing at k = 0.02 after 0.05".
  EXPECT_THAT(error_of([&] { (void)d.root()["aero"]["k"].increasing_numbers(0.0); }),
              HasSubstr("f.yaml:2:16: key '/aero/k/2': found 0.02, expected a value > 0.05 (the "
                        "list must be strictly increasing)"));
  const Document neg = yaml("k: [-1, 0]\n");
  EXPECT_THAT(error_of([&] { (void)neg.root()["k"].increasing_numbers(0.0); }),
              HasSubstr("key '/k/0': found -1, expected a value >= 0"));
  EXPECT_EQ(yaml("k: [0, 0.5, 1]\n").root()["k"].increasing_numbers(0.0),
            (std::vector<double>{0, 0.5, 1}));
}

TEST(BadInputProbe, TextThatIsNotUtf8IsReadAsLatin1) {
  // "\xe9t\xe9" is Latin-1 "été"; valid UTF-8 stays as it is.
  const Document d = yaml("a: vac\xe9t\xe9\nb: \"\xc3\xa9t\xc3\xa9\"\n");
  EXPECT_EQ(d.root()["a"].text(), "vac\xc3\xa9t\xc3\xa9");
  EXPECT_EQ(d.root()["b"].text(), "\xc3\xa9t\xc3\xa9");
}

/// An OpenFAST .lin whose description holds Latin-1 bytes (0xFF 0xE9): exported to JSON, YAML
/// and .mat it was an internal error (JSON), a YAML file other readers refuse and a .mat SciPy
/// could not decode. Now every output reads back with the description as UTF-8.
TEST(BadInputProbe, NonUtf8LinDescriptionRoundTripsAsUtf8) {
  const fs::path lin = test::shared_data_dir() / "openfast" / "nrel5mw_bladeonly.1.lin";
  ASE_REQUIRE_SHARED(lin);
  std::ifstream in(lin, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("in vaccuum");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 10, "in vac\xff\xe9uum");
  const fs::path dir = test::temp_dir();
  test::write_text(dir / "latin1.lin", text);
  const AnyModel m = read_model(dir / "latin1.lin");
  for (const char* ext : {".json", ".yaml", ".mat"}) {
    const fs::path out = dir / (std::string("m") + ext);
    ASSERT_NO_THROW(write_model(m, out)) << ext;
    const StateSpace back = as_state_space(read_model(out), out.string());
    const auto& info = back.operating_point().info;
    bool found = false;
    for (const auto& [k, v] : info)
      if (v.find("in vac\xc3\xbf\xc3\xa9uum") != std::string::npos) found = true;
    EXPECT_TRUE(found) << ext;
  }
}

/// A .mat written by asekit and cut after a complete variable: every byte check passes, but the
/// names and operating point that followed were lost without a word.
TEST(BadInputProbe, MatCutAtAVariableBoundaryIsRefused) {
  const fs::path dir = test::temp_dir();
  const fs::path model = test::source_dir() / "models/two_dof_oscillator/two_dof_oscillator.yaml";
  write_model(read_model(model), dir / "full.mat");
  std::ifstream in(dir / "full.mat", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Walk the top-level elements (128-byte header, then tag type and byte count, padded to 8)
  // and cut after the third.
  std::size_t off = 128;
  for (int k = 0; k < 3; ++k) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + off + 4, 4);
    off = (off + 8 + n + 7) / 8 * 8;
  }
  ASSERT_LT(off, bytes.size());
  test::write_text(dir / "cut.mat", bytes.substr(0, off));
  EXPECT_THAT(error_of([&] { (void)read_model(dir / "cut.mat"); }),
              HasSubstr("cut.mat: found 'asekit_kind' but not 'asekit_version'"));
  EXPECT_NO_THROW((void)read_model(dir / "full.mat"));
}

}  // namespace
}  // namespace ase
