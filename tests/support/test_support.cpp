#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ase::test {

namespace fs = std::filesystem;

namespace {
fs::path env_path(const char* name, const fs::path& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? fs::path(v) : fallback;
}
}  // namespace

// Defaults compiled in by tests/CMakeLists.txt (this build's folders); the environment overrides.
fs::path source_dir() { return env_path("ASE_SOURCE_DIR", ASE_TEST_SOURCE_DIR); }

fs::path shared_data_dir() { return env_path("ASE_SHARED_DIR", ASE_TEST_SHARED_DIR) / "data"; }

bool running_in_ci() {
  const char* v = std::getenv("CI");
  return v && (std::string(v) == "true" || std::string(v) == "1");
}

fs::path bin_dir() { return env_path("ASE_BIN_DIR", ASE_TEST_BIN_DIR); }

fs::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "ase";
  for (auto& c : name)
    if (c == '/') c = '_';
  fs::path dir = fs::temp_directory_path() / ("asekit-test-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("test: cannot write " + p.string());
}

CommandResult run_tool(const std::string& tool, const std::string& args) {
  // Not temp_dir(): that empties the calling test's folder, which holds the tool's input files.
  const fs::path dir =
      fs::temp_directory_path() / ("asekit-test-" + std::to_string(::getpid())) / "cmd";
  fs::create_directories(dir);
  const fs::path out = dir / "stdout", err = dir / "stderr";
  const std::string cmd = "'" + (bin_dir() / tool).string() + "' " + args + " >'" + out.string() +
                          "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

fs::path write_rectangular_wing(const fs::path& dir, const std::string& extra_cards) {
  write_text(dir / "wing.bdf",
             "AERO,0,1.,1.,1.225,1\n"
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
             "GUST,1,1,1.,0.3,1.\n" +
                 extra_cards);
  std::ostringstream csv;
  csv << "mode,freq_hz,generalized_mass,grid,t1,t2,t3,r1,r2,r3\n";
  const double x[5] = {0.0, 1.0, 0.0, 1.0, 0.5};
  for (int g = 0; g < 5; ++g) csv << "1,1,1," << g + 1 << ",0,0,1,0,0,0\n";
  for (int g = 0; g < 5; ++g) csv << "2,2,1," << g + 1 << ",0,0," << -(x[g] - 0.25) << ",0,1,0\n";
  write_text(dir / "modes.csv", csv.str());
  return dir / "wing.bdf";
}

}  // namespace ase::test
