#pragma once
/// @file
/// Shared behaviour of every ase-* tool: --version, --limit (core/limits.hpp), exit code 0 on
/// success, 2 on bad input and 1 on a numerical failure or an incomplete run,
/// one-line error messages on stderr prefixed with the tool name, progress only on a terminal.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace ase::tool {

/// Adds --version (and the footer with an example) to a CLI11 app.
void setup_app(CLI::App& app, const std::string& example);

/// Runs `body` with the parsed app. Parse errors and ase::InputError exit 2; other ase::Error
/// exit 1 (numerical failures); the message says what was wrong. The files `body` writes form
/// one io OutputTransaction: renamed into place when `body` returns, none left when it throws.
int run(CLI::App& app, int argc, char** argv, const std::function<void()>& body);

/// Checks of an option's number, for `->check(...)`: "--steps: value 0 is not a positive
/// number". (CLI11's PositiveNumber and NonNegativeNumber print their bounds with
/// std::to_string, DBL_MAX as a 309-digit number.)
CLI::Validator positive_number();
CLI::Validator non_negative_number();

/// Called after the outputs are written, for a run whose outputs record its own failure (a
/// tuning that stopped at its best point, a trim that did not converge, with its residuals):
/// records `message`; run() then commits the outputs as usual (the output transaction would
/// otherwise remove them), prints the message as an error and exits 1, so that a script notices
/// while the outputs stay. Several calls join their messages with "; ".
void fail_keeping_outputs(const std::string& message);

/// fail_keeping_outputs("N of M WHAT failed (WHERE)") when `failed` of `total` cases or points
/// failed, each recorded in the output ("N WHAT failed" when total is 0, unknown).
void require_complete(std::size_t failed, std::size_t total, const std::string& what,
                      const std::string& where);

/// True when stderr is a terminal and progress output is allowed.
bool progress_enabled(bool quiet);

/// A progress bar on stderr, `TOOL: [####    ] done/total WHAT`, redrawn on one line and ended
/// with a newline at done == total (for DlmProgress and other done/total callbacks; give it
/// only when progress_enabled).
std::function<void(int done, int total)> progress_bar(const std::string& tool,
                                                      const std::string& what);

}  // namespace ase::tool
