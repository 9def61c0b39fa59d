// Faults while writing (issue 21, "Faults"): an output folder that is not writable, a full disk
// (the file size limit RLIMIT_FSIZE: a write past it fails as on a full disk), SIGINT and SIGTERM
// in the middle of a write. In every case the previous file is intact, no temporary or partial
// file is left, and the exit status and message say what happened (exit 2 naming the file for an
// output the system refused, the signal itself for SIGINT/SIGTERM).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <thread>

#include "asekit/core/periodic_state_space.hpp"
#include "asekit/io/model_file.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }
fs::path oscillator() {
  return test::source_dir() / "models/two_dof_oscillator/two_dof_oscillator.yaml";
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// A periodic model of `samples` azimuths: its CSV export is 1 + 6 * samples files.
fs::path periodic_model(const fs::path& dir, int samples, int n) {
  std::vector<StateSpace> ss;
  std::vector<double> az;
  for (int k = 0; k < samples; ++k) {
    Matrix A = Matrix::Random(n, n) - 3.0 * Matrix::Identity(n, n);
    ss.emplace_back(A, Matrix::Random(n, 2), Matrix::Random(n, 1), Matrix::Random(3, n),
                    Matrix::Zero(3, 2), Matrix::Zero(3, 1));
    az.push_back(2.0 * 3.141592653589793 * k / samples);
  }
  const fs::path p = dir / "periodic.mat";
  write_model(AnyModel(PeriodicStateSpace(std::move(ss), std::move(az), 1.0)), p);
  return p;
}

TEST(OutputFaults, UnwritableFolderExits2AndLeavesNothing) {
  // Root ignores permission bits, so as root the folder is /sys (never writable).
  const bool root = ::geteuid() == 0;
  const fs::path dir = root ? fs::path("/sys") : test::temp_dir() / "readonly";
  if (!root) {
    fs::create_directories(dir);
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  }
  const fs::path out = dir / "asekit-fault-test.yaml";
  const auto r = test::run_tool("ase-export", quoted(oscillator()) + " -o " + quoted(out));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("ase-export: error: " + out.string() + ": cannot write ("));
  EXPECT_THAT(r.err, testing::AnyOf(HasSubstr("Permission denied"), HasSubstr("Read-only")));
  EXPECT_FALSE(fs::exists(out));
  if (!root) {
    EXPECT_TRUE(listing(dir).empty());
    fs::permissions(dir, fs::perms::owner_all);
  }
}

TEST(OutputFaults, FullDiskKeepsThePreviousFileForTextAndMat) {
  const fs::path dir = test::temp_dir();
  const fs::path big = periodic_model(dir, 8, 30);  // ~70 kB as YAML, ~60 kB as .mat
  for (const char* name : {"out.yaml", "out.mat", "out.json"}) {
    const fs::path out = dir / name;
    std::ofstream(out) << "previous content\n";
    // ulimit -f counts KiB: 16 KiB hold the previous file but not the model.
    const fs::path script = dir.parent_path() / "fsize.sh";
    std::ofstream(script) << "ulimit -f 16\nexec " << quoted(test::bin_dir() / "ase-export") << " "
                          << quoted(big) << " -o " << quoted(out) << " 2>"
                          << quoted(dir / "err.txt") << "\n";
    const int status = std::system(("bash " + quoted(script)).c_str());
    ASSERT_TRUE(WIFEXITED(status)) << name;
    EXPECT_EQ(WEXITSTATUS(status), 2) << name << ": " << test::read_text(dir / "err.txt");
    EXPECT_THAT(test::read_text(dir / "err.txt"),
                HasSubstr("ase-export: error: " + out.string() + ": cannot write"))
        << name;
    EXPECT_EQ(test::read_text(out), "previous content\n") << name;
  }
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"err.txt", "out.json", "out.mat", "out.yaml",
                                                    "periodic.mat"}));
}

/// Starts `tool args` with stderr to `err`, waits until a temporary output file appears in `dir`
/// (the write has started), then sends `sig`. Returns the wait status.
int signal_during_write(const std::string& tool, const std::vector<std::string>& args,
                        const fs::path& dir, const fs::path& err, int sig) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    std::vector<std::string> all = {(test::bin_dir() / tool).string()};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  bool seen = false;
  while (!seen && std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename().string().find(".tmp") != std::string::npos) seen = true;
    if (!seen) std::this_thread::sleep_for(std::chrono::microseconds(200));
    int status = 0;
    if (!seen && ::waitpid(pid, &status, WNOHANG) == pid) return status;  // finished too early
  }
  ::kill(pid, sig);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST(OutputFaults, SigintAndSigtermDuringAWriteLeaveThePreviousFile) {
  const fs::path src = test::temp_dir();
  // 200 samples of 40 states: a YAML file of several MB, so the signal lands while it is written.
  const fs::path model = periodic_model(src, 200, 40);
  for (int sig : {SIGINT, SIGTERM}) {
    const fs::path dir = src / ("out" + std::to_string(sig));
    fs::create_directories(dir);
    std::ofstream(dir / "m.yaml") << "previous content\n";
    const fs::path err = src / "err.txt";
    const int status = signal_during_write(
        "ase-export", {model.string(), "-o", (dir / "m.yaml").string()}, dir, err, sig);
    ASSERT_TRUE(WIFSIGNALED(status))
        << "the tool ended before the signal: " << test::read_text(err);
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_THAT(test::read_text(err), HasSubstr(std::string("ase-export: error: stopped by ") +
                                                (sig == SIGINT ? "SIGINT" : "SIGTERM") +
                                                "; unfinished output files were removed"));
    EXPECT_EQ(listing(dir), (std::vector<std::string>{"m.yaml"}));
    EXPECT_EQ(test::read_text(dir / "m.yaml"), "previous content\n");
  }
}

// Commands that write several files (issue 21, "Partial output"): when the last file cannot be
// written (its path is a folder, refused even for root), the command exits 2 naming it and none
// of the files written before it is left; previous files of those names keep their content.
TEST(OutputFaults, ExportToPerMatrixCsvFilesIsAllOrNothing) {
  const fs::path dir = test::temp_dir() / "export";
  fs::create_directories(dir / "m.csv");  // the index, written after every matrix file
  std::ofstream(dir / "m_K.csv") << "previous content\n";
  const auto r =
      test::run_tool("ase-export", quoted(oscillator()) + " -o " + quoted(dir / "m.csv"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr((dir / "m.csv").string() + ": cannot write (it is a folder)"));
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"m.csv", "m_K.csv"}));
  EXPECT_EQ(test::read_text(dir / "m_K.csv"), "previous content\n");
  // The same command to a writable index writes the matrix files and the index.
  fs::remove(dir / "m.csv");
  const auto ok =
      test::run_tool("ase-export", quoted(oscillator()) + " -o " + quoted(dir / "m.csv"));
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_GT(listing(dir).size(), 3u);
  EXPECT_NE(test::read_text(dir / "m_K.csv"), "previous content\n");
}

TEST(OutputFaults, BeamExportIsRemovedWhenTheReportCannotBeWritten) {
  const fs::path dir = test::temp_dir() / "beam";
  fs::create_directories(dir / "report.json");
  const fs::path blade = test::source_dir() / "models/uniform_blade/uniform_blade.yaml";
  const auto r = test::run_tool("ase-beam", quoted(blade) + " --count 3 --export " +
                                                quoted(dir / "modes.mat") + " -o " +
                                                quoted(dir / "report.json"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("report.json: cannot write (it is a folder)"));
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"report.json"}));
}

TEST(OutputFaults, PeriodicModelIsRemovedWhenTheModeTableCannotBeWritten) {
  const fs::path src = test::temp_dir();
  const fs::path model = periodic_model(src, 8, 4);
  const fs::path dir = src / "periodic";
  fs::create_directories(dir / "modes.csv");
  const auto r =
      test::run_tool("ase-periodic", quoted(model) + " --average -o " + quoted(dir / "avg.yaml") +
                                         " --modes " + quoted(dir / "modes.csv"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("modes.csv: cannot write (it is a folder)"));
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"modes.csv"}));
  fs::remove(dir / "modes.csv");
  const auto ok =
      test::run_tool("ase-periodic", quoted(model) + " --average -o " + quoted(dir / "avg.yaml") +
                                         " --modes " + quoted(dir / "modes.csv"));
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"avg.yaml", "modes.csv"}));
}

}  // namespace
}  // namespace ase
