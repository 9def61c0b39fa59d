#pragma once
/// @file
/// Shared behaviour of every ase-* tool: --version, --limit (core/limits.hpp), exit code 0 on
/// success and 2 on bad input,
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

/// True when stderr is a terminal and progress output is allowed.
bool progress_enabled(bool quiet);

}  // namespace ase::tool
