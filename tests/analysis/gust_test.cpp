// Unit tests of the gust plant extraction, the spectra and the study runner.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "asekit/analysis/gust_study.hpp"
#include "asekit/core/error.hpp"
#include "support/gust_plants.hpp"

namespace ase {
namespace {

// Plunge h (rigid: integrates h'), a damped mode q; a disturbance and a control input.
StateSpace rigid_plus_mode() {
  Matrix A = Matrix::Zero(3, 3);
  A(0, 1) = 1.0;   // h' = hdot
  A(1, 1) = -0.5;  // hdot' = -0.5 hdot + ...
  A(2, 2) = -2.0;  // q' = -2 q
  Matrix B(3, 1), G(3, 2), C = Matrix::Identity(3, 3), D = Matrix::Zero(3, 1),
                           H = Matrix::Zero(3, 2);
  B << 0, 1, 0;
  G << 0, 0, 1, 0, 1, 0.5;
  auto named = [](std::initializer_list<const char*> names) {
    SignalList l;
    for (const char* n : names) {
      Signal sig;
      sig.name = n;
      l.push_back(sig);
    }
    return l;
  };
  const SignalList x = named({"h", "hdot", "q"}), u = named({"flap"}), w = named({"wg", "ug"}),
                   y = named({"h_out", "hdot_out", "q_out"});
  return StateSpace(A, B, G, C, D, H, x, u, w, y);
}

TEST(GustPlant, SelectsGustInputAndExcludesStates) {
  const StateSpace s = rigid_plus_mode();
  GustPlantOptions o;
  EXPECT_THROW(extract_gust_plant(s, o), InputError);  // two disturbances: ambiguous
  o.gust_input = "wg";
  GustPlant p = extract_gust_plant(s, o);
  EXPECT_EQ(p.num_states(), 3);
  EXPECT_THROW(require_stable(p), InputError);  // plunge: eigenvalue 0
  try {
    require_stable(p);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--exclude-states"), std::string::npos);
  }
  o.exclude_states = "h";
  o.outputs = "hdot_out,q*";
  p = extract_gust_plant(s, o);
  EXPECT_EQ(p.num_states(), 2);
  EXPECT_EQ(p.output_names, (std::vector<std::string>{"hdot_out", "q_out"}));
  EXPECT_NO_THROW(require_stable(p));
  EXPECT_EQ(p.g(0), 1.0);
  EXPECT_TRUE(p.warnings.empty());  // h drives nothing else
  // A control input can carry the gust.
  o.gust_input = "flap";
  p = extract_gust_plant(s, o);
  EXPECT_EQ(p.gust_input, "flap");
  EXPECT_EQ(p.g(0), 1.0);
  o.gust_input = "wgg";
  EXPECT_THROW(extract_gust_plant(s, o), SignalError);
  o.gust_input = "wg";
  o.outputs = "nothing";
  EXPECT_THROW(extract_gust_plant(s, o), SignalError);
}

using test::mode_with_gust_derivatives;

TEST(GustPlant, FoldsGustRateAndAccelerationColumns) {
  // Before: --gust-input wg dropped wg_rate and wg_accel (their share of the response was lost),
  // and no gust input named was "3 disturbance inputs".
  const StateSpace s = mode_with_gust_derivatives(false);
  for (const std::string name : {"", "wg"}) {
    GustPlantOptions o;
    o.gust_input = name;
    const GustPlant p = extract_gust_plant(s, o);
    EXPECT_EQ(p.gust_input, "wg");
    EXPECT_EQ(p.gust_derivatives, (std::vector<std::string>{"wg_rate", "wg_accel"}));
    EXPECT_EQ(p.rolloff, 0.0);  // exact fold, no roll-off
    EXPECT_EQ(p.num_states(), 2);
    // Same transfer function from w to y as the full plant, (b0 + b1 s + b2 s^2)/(s^2 + c s + k).
    for (double omega : {0.1, 1.0, 3.0, 10.0, 100.0}) {
      const std::complex<double> jw(0.0, omega);
      const std::complex<double> want =
          (2.0 + 0.7 * jw + 0.05 * jw * jw) / (jw * jw + 0.6 * jw + 9.0);
      const Eigen::MatrixXcd resolvent =
          (jw * Eigen::MatrixXcd::Identity(2, 2) - p.A.cast<std::complex<double>>()).inverse();
      const std::complex<double> got =
          (p.C.cast<std::complex<double>>() * resolvent * p.g.cast<std::complex<double>>())(0) +
          p.d(0);
      EXPECT_NEAR(std::abs(got - want), 0.0, 1e-12 * std::abs(want)) << omega;
    }
  }
  // The velocity output feeds through w' (b2 w'' integrated once), which has no finite variance
  // in turbulence: the gust enters through two roll-offs 1/(1 + s/wr) (control/gust_shaping.hpp).
  GustPlantOptions o;
  o.rolloff = 40.0;
  const GustPlant v = extract_gust_plant(mode_with_gust_derivatives(true), o);
  EXPECT_EQ(v.rolloff, 40.0);
  EXPECT_EQ(v.num_states(), 4);
  ASSERT_EQ(v.warnings.size(), 1u);
  EXPECT_NE(v.warnings[0].find("'qdot_out'"), std::string::npos) << v.warnings[0];
  for (double omega : {0.1, 1.0, 3.0, 10.0, 100.0}) {
    const std::complex<double> jw(0.0, omega);
    const std::complex<double> roll = 40.0 / (jw + 40.0);
    const std::complex<double> want =
        jw * (2.0 + 0.7 * jw + 0.05 * jw * jw) / (jw * jw + 0.6 * jw + 9.0) * roll * roll;
    const Eigen::MatrixXcd resolvent =
        (jw * Eigen::MatrixXcd::Identity(4, 4) - v.A.cast<std::complex<double>>()).inverse();
    const std::complex<double> got =
        (v.C.cast<std::complex<double>>() * resolvent * v.g.cast<std::complex<double>>())(0) +
        v.d(0);
    EXPECT_NEAR(std::abs(got - want), 0.0, 1e-12 * std::abs(want)) << omega;
  }
}

TEST(GustPlant, UnstableModeIsNotCalledRigidBody) {
  // Before: every unstable plant was told to use --exclude-states, also a fluttering one.
  ComplexVector flutter(2), divergence(1), rigid(1);
  flutter << std::complex<double>(0.02, 12.0), std::complex<double>(0.02, -12.0);
  divergence << std::complex<double>(0.3, 0.0);
  rigid << std::complex<double>(1e-17, 0.0);
  auto message = [](const ComplexVector& e) {
    try {
      require_stable_eigenvalues(e);
    } catch (const InputError& err) {
      return std::string(err.what());
    }
    return std::string();
  };
  const std::string f = message(flutter), d = message(divergence), r = message(rigid);
  EXPECT_NE(f.find("unstable at this condition (flutter"), std::string::npos) << f;
  EXPECT_NE(f.find("RMS response is undefined"), std::string::npos) << f;
  EXPECT_EQ(f.find("--exclude-states"), std::string::npos) << f;
  EXPECT_NE(d.find("(divergence"), std::string::npos) << d;
  EXPECT_NE(r.find("--exclude-states"), std::string::npos) << r;
}

TEST(GustSpectrum, ShapesAndFilters) {
  EXPECT_NEAR(von_karman_a(), 1.339, 1e-3);
  EXPECT_DOUBLE_EQ(spectrum_shape(SpectrumKind::dryden, 0), 1.0);
  EXPECT_DOUBLE_EQ(spectrum_shape(SpectrumKind::von_karman, 0), 1.0);
  // |H(jw)|^2 = pi Phi(w) for the Dryden filter at any frequency.
  const Turbulence t{SpectrumKind::dryden, 300, 2, 150};
  const ShapingFilter f = shaping_filter(t, 0);
  for (double w : {0.0, 0.1, 0.5, 3.0, 40.0}) {
    const std::complex<double> jw(0, w);
    const Eigen::MatrixXcd M =
        jw * Eigen::MatrixXcd::Identity(2, 2) - f.A.cast<std::complex<double>>();
    const std::complex<double> h =
        (f.C.cast<std::complex<double>>() * M.inverse() * f.B.cast<std::complex<double>>())(0, 0);
    EXPECT_NEAR(std::norm(h) / (std::numbers::pi * temporal_psd(t, w)), 1.0, 1e-12) << w;
  }
  EXPECT_THROW(rational_shape(SpectrumKind::von_karman, 0), InputError);
  EXPECT_THROW(spectrum_from_string("kaimal"), InputError);
  EXPECT_THROW(validate({SpectrumKind::dryden, -1, 1, 100}), InputError);
}

TEST(GustStudy, ParallelEqualsSerialAndRecordsFailures) {
  GustPlantOptions o;
  o.gust_input = "wg";
  o.exclude_states = "h";
  std::vector<GustPlant> plants = {extract_gust_plant(rigid_plus_mode(), o)};
  o.exclude_states = "";
  plants.push_back(extract_gust_plant(rigid_plus_mode(), o));  // unstable: fails
  std::vector<GustStudyCase> cases;
  for (double L : {50.0, 300.0, 762.0})
    for (int k = 0; k < 2; ++k)
      cases.push_back({0, {k ? SpectrumKind::dryden : SpectrumKind::von_karman, L, 1.0, 100.0}});
  cases.push_back({1, {SpectrumKind::dryden, 100, 1, 100}});
  const auto par = run_gust_study(plants, cases, {}, 4);
  const auto ser = run_gust_study(plants, cases, {}, 1);
  ASSERT_EQ(par.size(), cases.size());
  for (std::size_t i = 0; i + 1 < cases.size(); ++i) {
    ASSERT_TRUE(par[i].result) << par[i].error;
    EXPECT_EQ(par[i].result->primary().outputs[0].rms, ser[i].result->primary().outputs[0].rms);
  }
  EXPECT_FALSE(par.back().result);
  EXPECT_NE(par.back().error.find("not asymptotically stable"), std::string::npos);
}

}  // namespace
}  // namespace ase
