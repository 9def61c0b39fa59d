#include "support/tool_main.hpp"

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "ase_version.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/limits.hpp"
#include "asekit/io/atomic_file.hpp"

namespace ase::tool {

namespace {
/// The --limit texts of this process's one app, applied before the tool's body runs.
std::vector<std::string>& limit_specs() {
  static std::vector<std::string> specs;
  return specs;
}
/// "ase-NAME: error: stopped by SIGINT; ..." prepared before any signal can arrive.
char stop_message[2][160];

/// SIGINT/SIGTERM: remove the temporary files of unfinished writes (the targets keep their
/// previous content), say so, then end by the same signal so the caller sees how it ended.
extern "C" void on_stop_signal(int sig) {
  ase::remove_pending_outputs();
  const char* m = stop_message[sig == SIGINT ? 0 : 1];
  ssize_t ignored = ::write(STDERR_FILENO, m, std::strlen(m));
  (void)ignored;
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void install_signal_handlers(const std::string& name) {
  for (int k = 0; k < 2; ++k)
    std::snprintf(stop_message[k], sizeof stop_message[k],
                  "%s: error: stopped by %s; unfinished output files were removed\n", name.c_str(),
                  k == 0 ? "SIGINT" : "SIGTERM");
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  // A file size limit (ulimit -f) then fails the write with EFBIG, reported like a full disk,
  // instead of killing the process with a half-written temporary file.
  ::signal(SIGXFSZ, SIG_IGN);
}
}  // namespace

void setup_app(CLI::App& app, const std::string& example) {
  // The name is read when --version is given: run() sets it from argv[0] when a tool did not.
  app.set_version_flag("--version", std::function<std::string()>([&app] {
                         return std::string(app.get_name()) + " (asekit) " ASE_VERSION_STRING;
                       }));
  app.add_option("--limit", limit_specs(),
                 "raise or lower a size limit: NAME=VALUE[,NAME=VALUE...] with NAME one of "
                 "matrix_dimension, signals, elements, azimuths (counts) or memory (bytes, "
                 "suffix K/M/G/T), e.g. --limit memory=64G (docs/reliability.md; the environment "
                 "variable ASE_LIMITS takes the same text)")
      ->type_name("NAME=VALUE");
  app.footer("Example:\n  " + example +
             "\n\nExit status: 0 on success, 2 on bad input, 1 on a numerical failure.");
}

namespace {
/// What fail_keeping_outputs() recorded during the body of run().
std::string& incomplete_message() {
  static std::string message;
  return message;
}
}  // namespace

int run(CLI::App& app, int argc, char** argv, const std::function<void()>& body) {
  // Messages name the tool, not the path it was started by (CLI11 would take argv[0] as it is).
  if (app.get_name().empty() && argc > 0)
    app.name(std::filesystem::path(argv[0]).filename().string());
  const std::string name = app.get_name();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One message format for every error (docs/tools.md): "NAME: error: MESSAGE".
    std::cerr << name << ": error: " << e.what() << "\n"
              << name << ": Run with --help for more information.\n";
    return 2;
  }
  install_signal_handlers(name);
  try {
    // Reading a limit applies ASE_LIMITS, so a bad variable is an error even when no size is
    // checked later; --limit then overrides it.
    (void)size_limit(SizeLimit::memory);
    for (const auto& spec : limit_specs()) set_size_limits(spec, "--limit");
    // Every file the tool writes is staged and renamed only when the whole command succeeded:
    // a command that fails leaves no new file (io/atomic_file.hpp, docs/reliability.md).
    OutputTransaction outputs;
    body();
    outputs.commit();
    // A run whose outputs record its failure (fail_keeping_outputs): they stay, the exit is 1.
    if (!incomplete_message().empty()) {
      std::cerr << name << ": error: " << incomplete_message() << "\n";
      return 1;
    }
    return 0;
  } catch (const InputError& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const CLI::ParseError& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const Error& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << name << ": internal error: " << e.what() << "\n";
    return 1;
  }
}

namespace {
CLI::Validator number_check(bool (*ok)(double), const std::string& expected,
                            const std::string& name) {
  return CLI::Validator(
      [ok, expected](std::string& input) {
        double v = 0.0;
        if (CLI::detail::lexical_cast(input, v) && std::isfinite(v) && ok(v)) return std::string();
        return "value " + input + " is not " + expected;
      },
      name);
}
}  // namespace

CLI::Validator positive_number() {
  return number_check([](double v) { return v > 0.0; }, "a positive number", "POSITIVE");
}
CLI::Validator non_negative_number() {
  return number_check([](double v) { return v >= 0.0; }, "a number >= 0", "NONNEGATIVE");
}

void fail_keeping_outputs(const std::string& message) {
  std::string& m = incomplete_message();
  m += (m.empty() ? "" : "; ") + message;
}

void require_complete(std::size_t failed, std::size_t total, const std::string& what,
                      const std::string& where) {
  if (failed == 0) return;
  fail_keeping_outputs(std::to_string(failed) +
                       (total > 0 ? " of " + std::to_string(total) : std::string()) + " " + what +
                       " failed (" + where + ")");
}

bool progress_enabled(bool quiet) { return !quiet && isatty(STDERR_FILENO); }

std::function<void(int, int)> progress_bar(const std::string& tool, const std::string& what) {
  return [tool, what](int done, int total) {
    const int width = 40, filled = total > 0 ? width * done / total : width;
    std::cerr << "\r" << tool << ": [" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << done << "/"
              << total << " " << what << (done == total ? "\n" : "") << std::flush;
  };
}

}  // namespace ase::tool
