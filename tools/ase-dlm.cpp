// ase-dlm: generalized aerodynamic forces by the doublet-lattice method from a Nastran bulk-data
// deck and mode shapes. parse -> dlm_setup (panel/dlm_run.hpp) -> dlm_gaf_set /
// dlm_generalized_forces -> write_gaf_set or write_op4.
#include <iostream>

#include "asekit/io/op4.hpp"
#include "asekit/panel/dlm_run.hpp"
#include "support/tool_main.hpp"

int main(int argc, char** argv) {
  using namespace ase;
  CLI::App app{
      "Generalized aerodynamic forces by the doublet-lattice method (docs/panel.md):\n"
      "  Q(k, M) = Phi^T S D(k, M)^-1 (W1 + i k W2) Phi, k = omega REFC / (2 V), e^{+i omega t},\n"
      "from the deck's CAERO1/PAERO1/AEFACT/AERO panels, SPLINE1/SPLINE2/SET1 splines, AESURF/\n"
      "AELIST control surfaces and MKAERO1/MKAERO2 pairs, and the mode shapes of MODES (.f06,\n"
      ".pch or the CSV of docs/file-formats.md). Writes an asekit GAF file (YAML + CSV: modal,\n"
      "control and gust columns) or, for an .op4 output, the modal matrices QHH in the pairs'\n"
      "order (as Nastran's OUTPUT4 of QHH, to compare with it).\n"};
  app.name("ase-dlm");
  tool::setup_app(app,
                  "ase-dlm wing.bdf --modes wing.f06 --mach 0,0.7 --k 0.001,0.1,0.5,1 -o gaf.yaml");
  std::string deck, modes_file, output, kernel = "quartic", integrals = "desmarais";
  std::vector<double> machs, ks;
  int threads = 0;
  bool no_gust = false, quiet = false;
  app.add_option("DECK", deck, "Nastran bulk data (.bdf, .dat; INCLUDE files followed)")
      ->required();
  app.add_option("--modes", modes_file, "mode shapes: .f06, .pch or .csv")->required();
  app.add_option("--mach", machs, "Mach numbers (0 <= M < 1), replacing the deck's MKAERO cards")
      ->delimiter(',');
  app.add_option("--k", ks, "reduced frequencies k = omega REFC / (2V) >= 0 (with --mach)")
      ->delimiter(',');
  app.add_option("--kernel", kernel, "quartic (default, Rodden et al. 1998) or parabolic")
      ->check(CLI::IsMember({"quartic", "parabolic"}));
  app.add_option("--integrals", integrals, "desmarais (default, 12 terms) or laschka (11 terms)")
      ->check(CLI::IsMember({"desmarais", "laschka"}));
  app.add_option("--threads", threads, "worker threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
  app.add_flag("--no-gust", no_gust, "no gust column");
  app.add_option("-o,--output", output, "GAF file (.yaml) or QHH matrices (.op4)")->required();
  app.add_flag("-q,--quiet", quiet, "no progress or summary");
  return tool::run(app, argc, argv, [&] {
    const DlmSetup setup =
        dlm_setup({deck, modes_file, machs, ks, kernel, integrals, threads, !no_gust});
    const DlmModel& model = setup.model;
    const std::vector<MachK>& pairs = setup.pairs;
    const DlmOptions& o = setup.options;
    const bool progress = tool::progress_enabled(quiet);
    if (progress)
      for (const std::string& w : model.warnings) std::cerr << "ase-dlm: warning: " << w << "\n";
    const DlmProgress bar = progress ? tool::progress_bar("ase-dlm", "(Mach, k)") : DlmProgress{};
    const bool op4 = output.size() > 4 && output.substr(output.size() - 4) == ".op4";
    if (op4) {
      const std::vector<ComplexMatrix> q = dlm_generalized_forces(model, pairs, o, bar);
      std::vector<Op4Matrix> m;
      for (const ComplexMatrix& qi : q) m.push_back({"QHH", 1, 4, qi.leftCols(model.num_modes())});
      write_op4(m, output);
    } else {
      write_gaf_set(dlm_gaf_set(model, pairs, o, bar), output);
    }
    if (!quiet)
      std::cout << output << ": " << model.layout.num_boxes() << " boxes, " << model.num_modes()
                << " modes, " << model.control_names.size() << " control surfaces, "
                << model.gust_names.size() << " gust columns, " << pairs.size()
                << " (Mach, k) pairs (" << kernel << " kernel, " << integrals << " integrals)\n";
  });
}
