// Continuous-gust RMS: the Lyapunov path (plant + Dryden filter, SB03MD) against the bare
// SB03MD kernel on the same augmented matrix, and the frequency path, on random stable plants
// of 200 and 1000 states (lightly damped modes in a random basis). The ratio
// gust_lyapunov / lyapunov_kernel is the overhead of asekit's assembly and output statistics.
#include <benchmark/benchmark.h>

#include <random>

#include "analysis/gust_rms.hpp"
#include "linalg/lyapunov.hpp"

namespace {

using namespace ase;

gust::GustPlant random_plant(int n, int ny) {
  std::mt19937 rng(1234);
  std::normal_distribution<double> nd;
  Matrix J = Matrix::Zero(n, n);
  for (int k = 0; k + 1 < n; k += 2) {
    const double w = 1.0 + 0.5 * k, s = -0.02 * w;
    J(k, k) = J(k + 1, k + 1) = s;
    J(k, k + 1) = w;
    J(k + 1, k) = -w;
  }
  if (n % 2) J(n - 1, n - 1) = -1.0;
  Matrix T(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) T(i, j) = nd(rng) + (i == j ? 3.0 * std::sqrt(n) : 0.0);
  gust::GustPlant p;
  p.A = T * J * T.inverse();
  p.g.resize(n);
  for (int i = 0; i < n; ++i) p.g(i) = nd(rng);
  p.C.resize(ny, n);
  for (int i = 0; i < ny; ++i)
    for (int j = 0; j < n; ++j) p.C(i, j) = nd(rng);
  p.d = Vector::Zero(ny);
  for (int i = 0; i < ny; ++i) {
    p.output_names.push_back("y" + std::to_string(i + 1));
    p.output_units.push_back("");
  }
  return p;
}

const gust::Turbulence kDryden{gust::SpectrumKind::dryden, 762.0, 1.0, 200.0};

void BM_GustLyapunov(benchmark::State& state) {
  const auto p = random_plant(static_cast<int>(state.range(0)), 5);
  for (auto _ : state) benchmark::DoNotOptimize(gust::gust_response_lyapunov(p, kDryden, 6));
}

void BM_LyapunovKernel(benchmark::State& state) {
  // The same augmented matrix the gust path builds (n + 2 states with Dryden).
  const auto p = random_plant(static_cast<int>(state.range(0)), 5);
  const auto f = gust::shaping_filter(kDryden, 6);
  const int n = p.num_states(), nf = static_cast<int>(f.A.rows());
  Matrix Aa = Matrix::Zero(n + nf, n + nf), Ba = Matrix::Zero(n + nf, 1);
  Aa.topLeftCorner(n, n) = p.A;
  Aa.topRightCorner(n, nf) = p.g * f.C;
  Aa.bottomRightCorner(nf, nf) = f.A;
  Ba.bottomRows(nf) = f.B;
  const Matrix Q = Ba * Ba.transpose();
  for (auto _ : state) benchmark::DoNotOptimize(linalg::solve_lyapunov(Aa, Q));
}

void BM_GustFrequency(benchmark::State& state) {
  const auto p = random_plant(static_cast<int>(state.range(0)), 5);
  gust::GustOptions o;
  o.relative_tolerance = 1e-6;
  for (auto _ : state) benchmark::DoNotOptimize(gust::gust_response_frequency(p, kDryden, o));
}

BENCHMARK(BM_GustLyapunov)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LyapunovKernel)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GustFrequency)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
