// ase-study: runs a study file (docs/studies.md) with the lib/study engine: threads, MPI ranks
// (mpirun -n N ase-study ...), shards K/N and --merge; resumable tables. Case kind: gust_rms.
#include <algorithm>
#include <cmath>
#include <iostream>

#include "asekit/analysis/gust_plant.hpp"
#include "asekit/analysis/gust_rms.hpp"
#include "asekit/core/error.hpp"
#include "asekit/io/document.hpp"
#include "asekit/io/model_file.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/study/case_file.hpp"
#include "asekit/study/executor.hpp"
#include "support/tool_main.hpp"

namespace {
using namespace ase;

std::string num(double v) {
  return std::isfinite(v) ? format_double(v) : std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
}

}  // namespace

int main(int argc, char** argv) {
  StudyMpi mpi(argc, argv);
  CLI::App app{
      "Runs a study file: one tidy row per case, CSV and JSON lines (docs/studies.md).\n"
      "Case kinds: gust_rms (lib/analysis gust_response on a model at operating points).\n"};
  app.name("ase-study");
  tool::setup_app(app,
                  "ase-study study.yaml -o loads.csv --threads 4   |   mpirun -n 8 ase-study "
                  "study.yaml -o loads.csv");
  std::string study, output, jsonl, shard;
  std::vector<std::string> merge;
  StudyRunOptions o;
  bool quiet = false;
  app.add_option("STUDY", study, "study file (YAML)");
  app.add_option("-o,--output", output, "CSV table to write (required)")->required();
  app.add_option("--jsonl", jsonl, "also write the table as JSON lines");
  app.add_option("--threads", o.threads, "worker threads (0: all cores; default 1)")
      ->check(CLI::Range(0, 1024));
  app.add_option("--shard", shard, "run every N-th case: K/N (K = 1..N)");
  app.add_option("--merge", merge, "join these shard tables in case order into -o (no STUDY)");
  app.add_flag("--resume", o.resume, "keep the finished cases of the tables and run the rest");
  app.add_flag("--fail-fast", o.fail_fast, "stop at the first failed case");
  app.add_flag("--sync", o.sync, "fdatasync every row (survives node loss)");
  app.add_flag("--quiet", quiet, "no progress on stderr");
  return tool::run(app, argc, argv, [&] {
    if (!merge.empty()) {
      if (!study.empty()) throw InputError("give either STUDY or --merge, not both");
      merge_study_tables({merge.begin(), merge.end()}, output);
      return;
    }
    if (study.empty()) throw InputError("no STUDY file given (or --merge TABLES)");
    if (!shard.empty() && std::sscanf(shard.c_str(), "%d/%d", &o.shard, &o.shards) != 2)
      throw InputError("--shard '" + shard + "': expected K/N, e.g. 2/8");
    const std::filesystem::path file = study;
    const Node top = Document::load(file).root();
    if (!top.is_mapping()) top.fail_expected("a mapping of study keys (docs/studies.md)");
    top.keys(
        {"asekit", "kind", "model", "outputs", "gust_input", "exclude_states", "method", "cases"});
    if (top.has("asekit")) top["asekit"].integer(1, 1);  // the schema version
    const std::string kind = top["kind"].text_or("gust_rms");
    if (kind != "gust_rms")
      top["kind"].fail("unknown case kind '" + kind +
                       "' (expected gust_rms; other kinds are not done yet)");
    if (!top.has("model")) top["model"].fail_expected("the model file of the study");
    const CaseTable cases = read_study_cases(top["cases"]);
    const std::vector<std::string> known{"spectrum", "scale_length", "sigma", "velocity"};
    for (const auto& n : cases.names)
      if (std::find(known.begin(), known.end(), n) == known.end())
        top["cases"].fail("parameter '" + n +
                          "' is not one of gust_rms (spectrum, scale_length, sigma, velocity)");
    const StateSpace sys = read_state_space(top["model"].path());
    GustPlantOptions po;
    po.outputs = top["outputs"].text_or("");
    po.gust_input = top["gust_input"].text_or("");
    po.exclude_states = top["exclude_states"].text_or("");
    const GustPlant plant = extract_gust_plant(sys, po);
    GustOptions go;
    go.method = method_from_string(top["method"].text_or("lyapunov"));
    const auto v0 = sys.operating_point().get(op::velocity);
    for (const auto& out : plant.output_names)
      for (const char* q : {"rms_", "abar_", "n0_"}) o.result_columns.push_back(q + out);
    auto number = [&](std::size_t k, const std::string& name, double fallback) {
      if (!cases.has(name)) return fallback;
      double v = 0;
      if (!parse_double(cases.value(k, name), v))
        throw InputError(name + " '" + cases.value(k, name) + "' is not a number");
      return v;
    };
    const StudyCaseFunction run_case = [&](std::size_t k) {
      Turbulence t{
          spectrum_from_string(cases.has("spectrum") ? cases.value(k, "spectrum") : "vonkarman"),
          number(k, "scale_length", 762.0), number(k, "sigma", 1.0),
          number(k, "velocity", v0 ? *v0 : 0.0)};
      const GustResult r = gust_response(plant, t, go);
      std::vector<std::string> row;
      for (const auto& p : r.primary().outputs)
        for (double v : {p.rms, p.abar, p.n0}) row.push_back(num(v));
      return row;
    };
    o.csv = output;
    o.jsonl = jsonl;
    const bool show = mpi.rank() == 0 && tool::progress_enabled(quiet);
    o.progress = [&](const StudyProgress& p) {
      if (show)
        std::cerr << "\rase-study: " << p.done << "/" << p.total << " done, " << p.failed
                  << " failed, " << p.running << " running, ~" << static_cast<long>(p.remaining_s)
                  << " s left " << std::flush;
    };
    const StudySummary s = run_study_mpi(mpi, cases, run_case, o);
    if (show) std::cerr << "\n";
    tool::require_complete(s.failed, s.cases, "cases",
                           "see the error column of " + output);
  });
}
