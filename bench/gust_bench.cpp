// Continuous-gust RMS: the Lyapunov path (plant + Dryden filter, output covariance in the Schur
// basis) against the LAPACK/SLICOT kernels it calls on the same augmented matrix (BM_SchurKernel:
// DGEES + SB03MY), the full SB03MD solve Octave's lyap calls (BM_LyapunovKernel:
// solve_lyapunov), and the frequency path, on random stable plants of 200 and 1000
// states (lightly damped modes in a random basis). gust_lyapunov / schur_kernel is the overhead
// of asekit's assembly and output statistics.
#include <benchmark/benchmark.h>

#include <memory>
#include <random>

#include "asekit/analysis/gust_rms.hpp"
#include "asekit/linalg/lyapunov.hpp"

extern "C" {
void sb03my_(const char* trana, const int* n, const double* a, const int* lda, double* c,
             const int* ldc, double* scale, int* info, std::size_t);
void dgees_(const char* jobvs, const char* sort, int (*select)(const double*, const double*),
            const int* n, double* a, const int* lda, int* sdim, double* wr, double* wi, double* vs,
            const int* ldvs, double* work, const int* lwork, int* bwork, int* info, std::size_t,
            std::size_t);
}

namespace {

using namespace ase;

GustPlant random_plant(int n, int ny) {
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
  GustPlant p;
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

const Turbulence kDryden{SpectrumKind::dryden, 762.0, 1.0, 200.0};

void BM_GustLyapunov(benchmark::State& state) {
  const auto p = random_plant(static_cast<int>(state.range(0)), 5);
  for (auto _ : state) benchmark::DoNotOptimize(gust_response_lyapunov(p, kDryden, 6));
}

/// The augmented matrix and noise input the gust path builds (n + 2 states with Dryden).
void augmented(int n_plant, Matrix& Aa, Matrix& Ba) {
  const auto p = random_plant(n_plant, 5);
  const auto f = shaping_filter(kDryden, 6);
  const int n = p.num_states(), nf = static_cast<int>(f.A.rows());
  Aa = Matrix::Zero(n + nf, n + nf);
  Ba = Matrix::Zero(n + nf, 1);
  Aa.topLeftCorner(n, n) = p.A;
  Aa.topRightCorner(n, nf) = p.g * f.C;
  Aa.bottomRightCorner(nf, nf) = f.A;
  Ba.bottomRows(nf) = f.B;
}

void BM_LyapunovKernel(benchmark::State& state) {
  Matrix Aa, Ba;
  augmented(static_cast<int>(state.range(0)), Aa, Ba);
  const Matrix Q = Ba * Ba.transpose();
  for (auto _ : state) benchmark::DoNotOptimize(solve_lyapunov(Aa, Q));
}

/// The two library calls of the gust path alone: Schur form of Aa^T with vectors (DGEES) and
/// the triangular Lyapunov solve (SB03MY), including the copies they overwrite.
void BM_SchurKernel(benchmark::State& state) {
  Matrix Aa, Ba;
  augmented(static_cast<int>(state.range(0)), Aa, Ba);
  const int n = static_cast<int>(Aa.rows());
  for (auto _ : state) {
    Matrix S = Aa.transpose(), V(n, n), Y = -(Ba * Ba.transpose());
    Vector wr(n), wi(n);
    int sdim = 0, info = 0, lwork = -1;
    double query = 0.0, scale = 1.0;
    const char v = 'V', no = 'N';
    dgees_(&v, &no, nullptr, &n, S.data(), &n, &sdim, wr.data(), wi.data(), V.data(), &n, &query,
           &lwork, nullptr, &info, 1, 1);
    lwork = static_cast<int>(query);
    const std::unique_ptr<double[]> work(new double[static_cast<std::size_t>(lwork)]);
    dgees_(&v, &no, nullptr, &n, S.data(), &n, &sdim, wr.data(), wi.data(), V.data(), &n,
           work.get(), &lwork, nullptr, &info, 1, 1);
    sb03my_(&no, &n, S.data(), &n, Y.data(), &n, &scale, &info, 1);
    benchmark::DoNotOptimize(Y.data());
  }
}

void BM_GustFrequency(benchmark::State& state) {
  const auto p = random_plant(static_cast<int>(state.range(0)), 5);
  GustOptions o;
  o.relative_tolerance = 1e-6;
  for (auto _ : state) benchmark::DoNotOptimize(gust_response_frequency(p, kDryden, o));
}

BENCHMARK(BM_GustLyapunov)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LyapunovKernel)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SchurKernel)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GustFrequency)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
