// Gust variants of one plant in its modal coordinates (gust_variants.hpp) against the single-case
// paths of gust_rms.hpp: every variant's RMS, rate RMS and covariance within 1e-10 relative of
// the Schur-based Lyapunov path; the frequency path and the PSDs from the modal form against the
// Hessenberg form; the fallback of an ill-conditioned plant; studies.
#include "asekit/analysis/gust_variants.hpp"

#include <gtest/gtest.h>

#include <random>

#include "asekit/analysis/gust_study.hpp"
#include "asekit/core/error.hpp"

namespace ase {
namespace {

/// Stable lightly damped modes in a random basis, a gust column, four outputs (the last with a
/// gust feed-through: its rate is white).
GustPlant random_plant(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Matrix D = Matrix::Zero(n, n);
  for (int k = 0; k + 1 < n; k += 2) {
    const double w = 0.5 + 0.8 * k + 0.2 * g(rng), s = -0.02 * w;
    D(k, k) = D(k + 1, k + 1) = s;
    D(k, k + 1) = w;
    D(k + 1, k) = -w;
  }
  if (n % 2) D(n - 1, n - 1) = -2.0;
  Matrix T(n, n);
  for (int i = 0; i < T.size(); ++i) T(i) = g(rng);
  T += 2.0 * std::sqrt(static_cast<double>(n)) * Matrix::Identity(n, n);
  GustPlant p;
  p.A = T * D * T.inverse();
  p.g = Vector(n);
  for (int i = 0; i < n; ++i) p.g(i) = g(rng);
  p.C = Matrix(4, n);
  for (int i = 0; i < p.C.size(); ++i) p.C(i) = g(rng);
  p.d = Vector::Zero(4);
  p.d(3) = 0.3;
  for (int i = 0; i < 4; ++i) {
    p.output_names.push_back("y" + std::to_string(i + 1));
    p.output_units.push_back("m");
  }
  p.gust_input = "w_g";
  return p;
}

std::vector<Turbulence> variants() {
  std::vector<Turbulence> v;
  for (const SpectrumKind kind : {SpectrumKind::dryden, SpectrumKind::von_karman})
    for (const double L : {30.0, 300.0, 762.0})
      for (const double sigma : {1.0, 2.5})
        for (const double V : {90.0, 240.0}) v.push_back({kind, L, sigma, V});
  return v;
}

/// Largest relative difference of the statistics of two results of the same method.
double difference(const MethodResult& a, const MethodResult& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.outputs.size(); ++i) {
    const auto &x = a.outputs[i], &y = b.outputs[i];
    worst = std::max(worst, std::abs(x.rms - y.rms) / y.rms);
    if (std::isinf(y.rate_rms)) {
      EXPECT_TRUE(std::isinf(x.rate_rms));
    } else {
      worst = std::max(worst, std::abs(x.rate_rms - y.rate_rms) / y.rate_rms);
      worst = std::max(worst, std::abs(x.n0 - y.n0) / y.n0);
    }
    for (std::size_t j = 0; j < a.outputs.size(); ++j)
      worst = std::max(
          worst,
          std::abs(a.covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) -
                   b.covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j))) /
              (y.rms * b.outputs[j].rms));
  }
  return worst;
}

TEST(GustVariants, EveryVariantEqualsTheSingleCaseLyapunovPath) {
  const GustPlant plant = random_plant(61, 3);
  const ModalGustPlant modal(plant);
  EXPECT_LT(modal.basis_condition(), 1e4);
  double worst = 0.0;
  for (const int order : {6, 3})
    for (const Turbulence& t : variants()) {
      const MethodResult single = gust_response_lyapunov(plant, t, order);
      const MethodResult ours = modal.lyapunov(t, order);
      EXPECT_TRUE(std::isinf(ours.outputs[3].rate_rms));  // gust feed-through: white rate
      worst = std::max(worst, difference(ours, single));
    }
  EXPECT_LT(worst, 1e-10);
}

TEST(GustVariants, FrequencyPathAndPsdFromTheModalForm) {
  const GustPlant plant = random_plant(24, 5);
  const ModalGustPlant modal(plant);
  GustOptions o;
  o.relative_tolerance = 1e-11;
  for (const Turbulence& t : {Turbulence{SpectrumKind::von_karman, 300.0, 1.0, 150.0},
                              Turbulence{SpectrumKind::dryden, 50.0, 2.0, 80.0}}) {
    const MethodResult single = gust_response_frequency(plant, t, o);
    const MethodResult ours = modal.frequency(t, o);
    EXPECT_TRUE(ours.converged);
    EXPECT_LT(difference(ours, single), 1e-9);
    const std::vector<double> w = default_psd_grid(plant, t, 50);
    const PsdTable a = modal.psd(t, w), b = output_psd(plant, t, w);
    EXPECT_LT(((a.outputs - b.outputs).array().abs() / b.outputs.array().abs()).maxCoeff(), 1e-10);
  }
}

TEST(GustVariants, VariantsInParallelAndTheFallbackOfAnIllConditionedPlant) {
  const GustPlant plant = random_plant(31, 7);
  const std::vector<Turbulence> v = variants();
  GustOptions o;
  o.method = Method::lyapunov;
  VariantsReport report;
  const std::vector<GustResult> r = gust_response_variants(plant, v, o, 2, &report);
  EXPECT_TRUE(report.modal);
  ASSERT_EQ(r.size(), v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    EXPECT_LT(difference(*r[i].lyapunov, *gust_response(plant, v[i], o).lyapunov), 1e-10);
  // Nearly defective: two modes 1e-9 apart with nearly parallel eigenvectors.
  GustPlant bad = plant;
  bad.A = Matrix::Zero(3, 3);
  bad.A << -1.0, 1.0, 0.0, 0.0, -1.0 - 1e-9, 0.0, 0.0, 0.0, -3.0;
  bad.g = Vector::Ones(3);
  bad.C = Matrix::Ones(4, 3);
  const std::vector<GustResult> rb = gust_response_variants(bad, v, o, 1, &report);
  EXPECT_FALSE(report.modal);
  EXPECT_GT(report.basis_condition, o.max_basis_condition);
  EXPECT_EQ(rb[0].lyapunov->outputs[0].rms, gust_response(bad, v[0], o).lyapunov->outputs[0].rms);
  // Unstable plant: the error names the eigenvalues, before any variant runs.
  GustPlant unstable = plant;
  unstable.A(0, 0) += 100.0;
  EXPECT_THROW(gust_response_variants(unstable, v, o), InputError);
}

TEST(GustVariants, StudyDecomposesEachPlantOnce) {
  const std::vector<GustPlant> plants{random_plant(21, 9), random_plant(15, 10)};
  std::vector<GustStudyCase> cases;
  for (const Turbulence& t : variants()) cases.push_back({0, t});
  cases.push_back({1, variants()[3]});  // a single case: the single-case path
  GustOptions o;
  o.relative_tolerance = 1e-8;
  const auto outcomes = run_gust_study(plants, cases, o, 2);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    ASSERT_TRUE(outcomes[i].result) << outcomes[i].error;
    EXPECT_EQ(outcomes[i].modal, cases[i].plant == 0);
    const GustResult single =
        gust_response(plants[static_cast<std::size_t>(cases[i].plant)], cases[i].turbulence, o);
    EXPECT_LT(difference(*outcomes[i].result->lyapunov, *single.lyapunov), 1e-10);
    EXPECT_EQ(outcomes[i].result->primary().method, single.primary().method);
  }
  GustOptions off = o;
  off.modal_variants = false;
  EXPECT_FALSE(run_gust_study(plants, cases, off, 2)[0].modal);
}

}  // namespace
}  // namespace ase
