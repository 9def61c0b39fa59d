#pragma once
/// @file
/// The options every tool spells the same way (docs/tools.md, "Common options") and the one
/// path by which a tool writes its result tables: `-o/--output FILE`, `--format
/// table|csv|json` (default from the extension of -o, else the tool's default), `-q/--quiet`
/// and `--threads N` (0 = all cores).

#include <CLI/CLI.hpp>
#include <string>

#include "asekit/io/result_writer.hpp"

namespace ase::tool {

struct OutputOptions {
  std::string output;  ///< empty: stdout
  std::string format;  ///< empty: from the extension of `output`, else the tool's default
  bool quiet = false;
  int threads = 0;  ///< 0: all cores
};

/// Adds -o/--output, --format and -q/--quiet. `what` completes "-o: write ... to this file".
void add_output_options(CLI::App& app, OutputOptions& o, const std::string& what);
/// Adds -q/--quiet alone (tools whose -o is a model file, not a result table).
void add_quiet_option(CLI::App& app, bool& quiet);
/// Adds --threads.
void add_threads_option(CLI::App& app, OutputOptions& o);

/// Writes the document as the options say (io/result_writer.hpp), atomically to -o.
void write_output(const OutputOptions& o, const ResultDocument& doc, OutputFormat fallback);

}  // namespace ase::tool
