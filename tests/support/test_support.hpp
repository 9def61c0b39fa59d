#pragma once
/// @file
/// Helpers shared by the test suites: where the data are, temporary folders, running tools.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace ase::test {

/// The project's source folder (this build's source; the environment variable ASE_SOURCE_DIR
/// overrides).
std::filesystem::path source_dir();
/// ../shared/data (ASE_SHARED_DIR/data). A test that needs it starts with ASE_REQUIRE_SHARED.
std::filesystem::path shared_data_dir();
/// True when the environment says the tests run in CI (`CI=true`, as CI services and .ci/run
/// set it): missing shared data are then a failure, so a CI without them cannot stay green.
bool running_in_ci();
/// This build's bin folder (environment ASE_BIN_DIR overrides).
std::filesystem::path bin_dir();
/// A fresh, empty temporary folder unique to the calling test.
std::filesystem::path temp_dir();

/// Result of running a command through the shell.
struct CommandResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};
/// Runs a tool from build/bin with the given argument string (already quoted as needed).
CommandResult run_tool(const std::string& tool, const std::string& args);

std::string read_text(const std::filesystem::path& p);
/// Writes `text` to `p` (replacing it); throws when the file cannot be written.
void write_text(const std::filesystem::path& p, const std::string& text);

/// Writes the doublet-lattice test wing into `dir` and returns the deck's path: a rectangular
/// wing (semispan 4, chord 1, x-z symmetry: aspect ratio 8) of 8 x 4 boxes (CAERO1 100), a
/// SPLINE1 on five grids, an AESURF `flap` whose AELIST holds every box and whose hinge (the y
/// axis of CORD2R 5) is at x = 0.25, a GUST card (X0 = 0.3), then `extra_cards` (MKAERO1, ...);
/// and `modes.csv` beside it: plunge (T3 = 1) and nose-up pitch about x = 0.25 (T3 =
/// -(x - 0.25), R2 = 1).
std::filesystem::path write_rectangular_wing(const std::filesystem::path& dir,
                                             const std::string& extra_cards = "");

}  // namespace ase::test

/// First statement of a test that reads `required_path` (a file or folder under ../shared/data):
/// when it is missing the test fails under CI=true and is skipped, with the path, elsewhere.
#define ASE_REQUIRE_SHARED(required_path)                                                     \
  do {                                                                                        \
    const std::filesystem::path ase_required_path_ = (required_path);                         \
    if (!std::filesystem::exists(ase_required_path_)) {                                       \
      if (::ase::test::running_in_ci())                                                       \
        FAIL() << "CI=true and the shared data are missing: " << ase_required_path_.string(); \
      GTEST_SKIP() << "shared data not found: " << ase_required_path_.string();               \
    }                                                                                         \
  } while (0)
