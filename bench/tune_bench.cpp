// Gain tuning (docs/control.md): evaluations and wall time to converge for Ipopt with exact
// gradients against NLopt COBYLA (derivative-free) on the same problem, and the cost of one
// objective-plus-gradient evaluation against the Lyapunov solve it needs (two per plant: the
// covariance and the adjoint). Problem: a chain of n masses with springs and light damping
// (n/2 lightly damped modes), 2 force inputs, 4 measured velocities/displacements, a 2 x 4
// static gain (8 parameters) plus a lead-lag element (3 parameters), H2 cost of displacement
// plus effort, two plants (stiffness x1 and x1.3), summed. State counters: evaluations, the
// objective reached.
#include <benchmark/benchmark.h>

#include "asekit/control/tuning_solvers.hpp"
#include "asekit/linalg/lyapunov.hpp"

namespace {

using namespace ase;

H2Plant chain(int masses, double stiffness, const std::string& name) {
  const int n = 2 * masses;
  H2Plant p;
  p.name = name;
  p.A = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < masses; ++i) {
    p.A(i, masses + i) = 1;
    const double kl = stiffness * (1 + 0.1 * i), kr = stiffness * (1 + 0.1 * (i + 1));
    p.A(masses + i, i) = -(kl + (i + 1 < masses ? kr : 0));
    if (i > 0) p.A(masses + i, i - 1) = kl;
    if (i + 1 < masses) p.A(masses + i, i + 1) = kr;
    p.A(masses + i, masses + i) = -0.02;
  }
  p.B = Eigen::MatrixXd::Zero(n, 2);
  p.B(masses, 0) = 1;
  p.B(n - 1, 1) = 1;
  p.C = Eigen::MatrixXd::Zero(4, n);
  p.C(0, masses) = p.C(1, n - 1) = 1;  // velocities at both ends
  p.C(2, 0) = p.C(3, masses - 1) = 1;  // displacements at both ends
  p.G = Eigen::MatrixXd::Zero(n, 1);
  p.G(masses + masses / 2, 0) = 1;  // force noise mid-chain
  p.W = Eigen::MatrixXd::Identity(1, 1);
  p.Cz = Eigen::MatrixXd::Zero(3, n);
  p.Cz(0, masses - 1) = 1;
  p.Dz = Eigen::MatrixXd::Zero(3, 2);
  p.Dz(1, 0) = p.Dz(2, 1) = 1;
  p.Wz = Eigen::Vector3d(1, 0.1, 0.1).asDiagonal();
  return p;
}

TuningProblem problem(int masses) {
  TuningProblem pb;
  pb.plants = {chain(masses, 1.0, "nominal"), chain(masses, 1.3, "stiff")};
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2, 4);
  K(0, 0) = K(1, 1) = -0.2;
  pb.gain = StructuredGain::full(K);
  pb.elements.push_back(ControllerElement::siso("lead", ElementKind::lead_lag, 0, 0,
                                                Eigen::Vector3d(-0.1, 0.5, 0.2)));
  pb.elements.back().lower(2) = 0.01;
  return pb;
}

void run(benchmark::State& state, SolverKind kind) {
  const auto pb = problem(static_cast<int>(state.range(0)));
  SolverOptions o;
  o.kind = kind;
  o.tolerance = 1e-8;
  o.max_iterations = kind == SolverKind::ipopt ? 200 : 4000;
  TuningResult r;
  for (auto _ : state) r = solve(pb, o);
  state.counters["evaluations"] = r.evaluations;
  state.counters["objective"] = r.objective;
  state.counters["success"] = r.success ? 1 : 0;
}

void BM_TuneIpopt(benchmark::State& s) { run(s, SolverKind::ipopt); }
void BM_TuneCobyla(benchmark::State& s) { run(s, SolverKind::cobyla); }

void BM_EvaluateWithGradient(benchmark::State& state) {
  auto pb = problem(static_cast<int>(state.range(0)));
  pb.plants.resize(1);
  const Eigen::VectorXd p = pb.parameters();
  for (auto _ : state) benchmark::DoNotOptimize(evaluate(pb, p, true));
}

void BM_LyapunovSolve(benchmark::State& state) {
  auto pb = problem(static_cast<int>(state.range(0)));
  const auto ctrl = pb.controller();
  const H2Plant a = ctrl.augment(pb.plants[0]);
  const Eigen::MatrixXd Acl = a.A + a.B * ctrl.augmented_gain(pb.parameters()) * a.C;
  const Eigen::MatrixXd Q = a.G * a.G.transpose();
  for (auto _ : state) benchmark::DoNotOptimize(ase::solve_lyapunov(Acl, Q));
}

}  // namespace

BENCHMARK(BM_TuneIpopt)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TuneCobyla)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EvaluateWithGradient)->Arg(5)->Arg(20)->Arg(50)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LyapunovSolve)->Arg(5)->Arg(20)->Arg(50)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
