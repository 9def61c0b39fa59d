// The doublet lattice per (Mach, k) pair (docs/panel.md, docs/benchmarks.md): assembly of the
// influence matrix D (normalwash_matrix: one kernel line integral per box pair, twice with the
// image of a symmetric wing) on 1 thread and on all cores, and its complex LU solve
// (solve_normalwash: LAPACK zgetrf + zgetrs) for 8 right-hand sides, at 500 and 2000 boxes.
// Run: build/bin/ase_bench_dlm. Peer for the LU: bench/dlm_vs_scipy.sh (scipy lu_factor).
#include <benchmark/benchmark.h>

#include "asekit/panel/aic.hpp"

namespace {

/// A rectangular wing of chord 1 and semispan 5, symmetric, `chord` x `span` boxes.
ase::BoxLayout wing(int chord, int span) {
  ase::LiftingPanel p;
  p.name = "bench wing";
  p.tip_leading_edge = {0.0, 5.0, 0.0};
  p.chord_divisions = ase::uniform_divisions(chord);
  p.span_divisions = ase::uniform_divisions(span);
  return ase::build_box_layout({p});
}

ase::BoxLayout layout_for(long boxes) { return boxes <= 500 ? wing(10, 50) : wing(20, 100); }

void BM_DlmAssembly(benchmark::State& state) {
  const ase::BoxLayout l = layout_for(state.range(0));
  ase::DlmOptions o;
  o.threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    ase::ComplexMatrix D = ase::normalwash_matrix(l, ase::Symmetry::symmetric, 0.5, 1.0, o);
    benchmark::DoNotOptimize(D.data());
  }
  state.counters["boxes"] = l.num_boxes();
}
BENCHMARK(BM_DlmAssembly)
    ->Args({500, 1})
    ->Args({500, 0})
    ->Args({2000, 1})
    ->Args({2000, 0})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_DlmSolve(benchmark::State& state) {
  const ase::BoxLayout l = layout_for(state.range(0));
  const ase::ComplexMatrix D = ase::normalwash_matrix(l, ase::Symmetry::symmetric, 0.5, 1.0);
  const ase::ComplexMatrix W = ase::ComplexMatrix::Ones(l.num_boxes(), 8);
  for (auto _ : state) {
    ase::ComplexMatrix cp = ase::solve_normalwash(D, W);
    benchmark::DoNotOptimize(cp.data());
  }
  state.counters["boxes"] = l.num_boxes();
}
BENCHMARK(BM_DlmSolve)
    ->Arg(500)
    ->Arg(2000)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
