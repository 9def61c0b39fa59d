#include "support/tool_output.hpp"

#include <iostream>

#include "support/tool_main.hpp"

namespace ase::tool {

void add_output_options(CLI::App& app, OutputOptions& o, const std::string& what) {
  app.add_option("-o,--output", o.output, "write " + what + " to this file instead of stdout");
  app.add_option("--format", o.format,
                 "table, csv or json (default: from the extension of -o, else the tool's "
                 "default); CSV with several tables writes FILE and FILE_STEM.TABLE.csv")
      ->check(CLI::IsMember({"table", "csv", "json"}));
  add_quiet_option(app, o.quiet);
}

void add_quiet_option(CLI::App& app, bool& quiet) {
  app.add_flag("-q,--quiet", quiet, "no progress or summary on stderr");
}

void add_threads_option(CLI::App& app, OutputOptions& o) {
  app.add_option("--threads", o.threads, "worker threads (0 = all cores, the default)")
      ->check(ase::tool::non_negative_number());
}

void write_output(const OutputOptions& o, const ResultDocument& doc, OutputFormat fallback) {
  write_result(o.output, doc, resolve_output_format(o.format, o.output, fallback), std::cout);
}

}  // namespace ase::tool
