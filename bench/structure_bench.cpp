// Structural eigen benchmarks (not tests; docs/structure.md "Benchmark").
//   ase_bench_structure                      Google Benchmark: assembly and 50 modes, 1e4 DOFs
//   ase_bench_structure --export DIR N       writes M.mtx, K.mtx of an N-DOF cantilever beam
//   ase_bench_structure --solve DIR NEV      lowest NEV modes of DIR/{M,K}.mtx by shift-invert
//                                            Lanczos on CHOLMOD; prints one JSON line (time of
//                                            factor + iteration, peak RSS, first/last frequency)
// bench/structure_vs_scipy.sh runs the last two beside SciPy's eigsh and prints the ratio.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "asekit/io/matrix_market.hpp"
#include "asekit/structure/modal_analysis.hpp"
#include "asekit/structure/symmetric_eigen.hpp"

namespace {

using namespace ase;

// A clamped cantilever with every field active and cubic axial/torsion elements: 10 DOFs per
// element, so about dofs/10 elements.
BeamModel beam_of_size(int dofs) {
  BeamModel b;
  b.name = "bench_beam";
  b.length = 100.0;
  b.elements = std::max(1, dofs / 10);
  auto& p = b.properties;
  p.mass = PropertyTable::uniform(100.0);
  p.ei_flap = PropertyTable::uniform(1e8);
  p.ei_lag = PropertyTable::uniform(1e9);
  p.gj = PropertyTable::uniform(1e5);
  p.ea = PropertyTable::uniform(1e10);
  p.mass_radius_y = PropertyTable::uniform(0.1);
  p.mass_radius_z = PropertyTable::uniform(0.01);
  return b;
}

// The beam is clamped (K positive definite): shift 0, the same in both codes.
double shift_of(const ase::SparseMatrix&, const ase::SparseMatrix&) { return 0.0; }

void BM_Assemble(benchmark::State& st) {
  const BeamModel b = beam_of_size(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(assemble(b));
}
BENCHMARK(BM_Assemble)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_SparseModes50(benchmark::State& st) {
  const BeamMatrices bm = assemble(beam_of_size(static_cast<int>(st.range(0))));
  for (auto _ : st) benchmark::DoNotOptimize(lowest_modes_sparse(bm.M, bm.K0, 50, shift_of(bm.M, bm.K0)));
}
BENCHMARK(BM_SparseModes50)->Arg(10000)->Unit(benchmark::kMillisecond);

int export_matrices(const std::filesystem::path& dir, int dofs) {
  std::filesystem::create_directories(dir);
  const BeamMatrices bm = assemble(beam_of_size(dofs));
  ase::write_matrix_market(bm.M, dir / "M.mtx", true);
  ase::write_matrix_market(bm.K0, dir / "K.mtx", true);
  std::printf("{\"dofs\": %d, \"elements\": %zu}\n", bm.size(), bm.node_x.size() - 1);
  return 0;
}

int solve(const std::filesystem::path& dir, int nev) {
  const ase::SparseMatrix M = ase::read_matrix_market(dir / "M.mtx");
  const ase::SparseMatrix K = ase::read_matrix_market(dir / "K.mtx");
  const auto t0 = std::chrono::steady_clock::now();
  const SymmetricModes s = lowest_modes_sparse(M, K, nev, shift_of(M, K));
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("{\"tool\": \"asekit\", \"dofs\": %ld, \"nev\": %d, \"seconds\": %.6f, "
              "\"peak_rss_mb\": %.1f, \"f_first_rad_s\": %.10g, \"f_last_rad_s\": %.10g}\n",
              static_cast<long>(M.rows()), nev, t, ru.ru_maxrss / 1024.0,
              std::sqrt(std::max(0.0, s.lambda(0))),
              std::sqrt(std::max(0.0, s.lambda(s.lambda.size() - 1))));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc == 4 && std::strcmp(argv[1], "--export") == 0) return export_matrices(argv[2], std::atoi(argv[3]));
    if (argc == 4 && std::strcmp(argv[1], "--solve") == 0) return solve(argv[2], std::atoi(argv[3]));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ase_bench_structure: %s\n", e.what());
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
