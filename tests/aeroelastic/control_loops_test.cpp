// Control-law elements and loops (control_loops.hpp): element transfer functions against their
// formulas, and the closed loop on the Goland plant against P / (1 - K P) (positive feedback).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <fstream>
#include <sstream>

#include "asekit/aeroelastic/aeroelastic_file.hpp"
#include "asekit/control/controller_element.hpp"
#include "asekit/core/error.hpp"
#include "asekit/core/interconnect.hpp"
#include "asekit/io/number_format.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

using cd = std::complex<double>;

cd siso(const StateSpace& m, double w) { return m.frequency_response(w)(0, 0); }


TEST(ControlElements, TransferFunctionsMatchTheirFormulas) {
  // The one controller vocabulary (control/controller_element.hpp), times in s, rad/s.
  const StateSpace n =
      control_element_model(loop_element(ElementKind::notch, {70.0, 0.02, 0.5}, "t"));
  EXPECT_NEAR(std::abs(siso(n, 70.0)), 0.02 / 0.5, 1e-12);
  EXPECT_NEAR(std::abs(siso(n, 0.0) - 1.0), 0.0, 1e-12);
  const StateSpace ll =
      control_element_model(loop_element(ElementKind::lead_lag, {2.0, 0.1, 0.01}, "t"));
  const StateSpace wo = control_element_model(loop_element(ElementKind::washout, {3.0, 0.5}, "t"));
  const StateSpace fo =
      control_element_model(loop_element(ElementKind::first_order, {4.0, 0.02}, "t"));
  for (double w : {0.0, 5.0, 30.0, 1e4}) {
    const cd s(0.0, w);
    EXPECT_LT(std::abs(siso(ll, w) - 2.0 * (0.1 * s + 1.0) / (0.01 * s + 1.0)), 1e-12);
    EXPECT_LT(std::abs(siso(wo, w) - 3.0 * 0.5 * s / (0.5 * s + 1.0)), 1e-12);
    EXPECT_LT(std::abs(siso(fo, w) - 4.0 / (0.02 * s + 1.0)), 1e-12);
  }
  const StateSpace so =
      control_element_model(loop_element(ElementKind::second_order, {1.0, 50.0, 0.3}, "t"));
  EXPECT_NEAR(std::abs(siso(so, 50.0)), 1.0 / 0.6, 1e-12);  // 1 / (2 zeta) at resonance
  const StateSpace t =
      control_element_model(transfer_function_element({2.0, 3.0, 5.0}, {4.0, 1.0, 7.0}, "t"));
  for (double w : {0.0, 1.3, 80.0}) {
    const cd s(0.0, w);
    EXPECT_LT(std::abs(siso(t, w) - (2.0 * s * s + 3.0 * s + 5.0) / (4.0 * s * s + s + 7.0)),
              1e-12);
  }
  const StateSpace ss = control_element_model(
      state_space_element(Matrix::Constant(1, 1, -3.0), Matrix::Constant(1, 1, 2.0),
                          Matrix::Constant(1, 1, 1.5), Matrix::Constant(1, 1, 0.5), "t"));
  EXPECT_LT(std::abs(siso(ss, 2.0) - (0.5 + 3.0 / (cd(0, 2) + 3.0))), 1e-12);
  EXPECT_THROW(transfer_function_element({1, 0, 0}, {1, 1}, "t"), InputError);
  EXPECT_THROW(loop_element(ElementKind::lead_lag, {1.0, -1.0, 1.0}, "t"), InputError);
  EXPECT_THROW(loop_element(ElementKind::lead_lag, {1.0, 1.0}, "t"), InputError);
  EXPECT_THROW(element_kind_from_string("pid"), InputError);
}

TEST(ControlLoops, ClosedLoopEqualsPOverOneMinusKP) {
  // Goland plant from a model file with a control loop (tip trailing-edge acceleration ->
  // notch -> second-order lag -> gain -> flap command).
  const auto dir = test::temp_dir();
  std::ifstream in(test::source_dir() / "models/goland_wing/aeroelastic.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string key = "file: goland_wing.yaml";
  yaml.replace(yaml.find(key), key.size(),
               "file: " + (test::source_dir() / "models/goland_wing/goland_wing.yaml").string());
  yaml +=
      "control_loops:\n"
      "  - name: accel_loop\n"
      "    from: tip_te_acc\n"
      "    to: flap_cmd\n"
      "    elements:\n"
      "      - {kind: notch, omega: 240, zeta_z: 0.05, zeta_p: 0.7}\n"
      "      - {kind: second_order, omega: 300, zeta: 0.7}\n"
      "      - {kind: gain, k: -0.002}\n";
  std::ofstream(dir / "ase.yaml") << yaml;
  const AeroelasticSetup s = read_aeroelastic_file(dir / "ase.yaml");
  ASSERT_EQ(s.loops.size(), 1u);
  const FlightCondition fc = FlightCondition::from_velocity_density(120.0, 1.225);
  const StateSpace open = build_aeroelastic_plant(s, fc, {.loops = false});
  const StateSpace closed = build_aeroelastic_plant(s, fc);
  EXPECT_EQ(closed.num_states(), open.num_states() + 4);
  EXPECT_GE(find_signal(closed.outputs(), "accel_loop"), 0);
  EXPECT_GE(find_signal(closed.states(), "accel_loop_x4"), 0);
  const StateSpace K = control_loop_model(s.loops[0]);
  const int y = find_signal(open.outputs(), "tip_te_acc"),
            u = find_signal(open.inputs(), "flap_cmd");
  const int g = open.num_inputs() + find_signal(open.disturbances(), "gust");
  const int z = find_signal(open.outputs(), "wing_root_bending");
  for (double w : {5.0, 48.0, 70.0, 240.0}) {
    const ComplexMatrix P = open.frequency_response(w), T = closed.frequency_response(w);
    const cd k = siso(K, w), loop = 1.0 - k * P(y, u);
    EXPECT_LT(std::abs(T(y, u) - P(y, u) / loop), 1e-8 * std::abs(P(y, u) / loop)) << w;
    // Gust to root bending: P_zg + P_zu K P_yg / (1 - K P_yu).
    const cd want = P(z, g) + P(z, u) * k * P(y, g) / loop;
    EXPECT_LT(std::abs(T(z, g) - want), 1e-8 * std::abs(want)) << w;
  }
  ControlLoop bad = s.loops[0];
  bad.from = {"no_such_output"};
  EXPECT_THROW(close_control_loops(open, {bad}), SignalError);
}

/// The Goland aeroelastic model file with `extra` appended (control loops).
std::filesystem::path goland_with(const std::string& extra) {
  const auto dir = test::temp_dir();
  std::string yaml = test::read_text(test::source_dir() / "models/goland_wing/aeroelastic.yaml");
  const std::string key = "file: goland_wing.yaml";
  yaml.replace(yaml.find(key), key.size(),
               "file: " + (test::source_dir() / "models/goland_wing/goland_wing.yaml").string());
  test::write_text(dir / "ase.yaml", yaml + extra);
  return dir / "ase.yaml";
}

std::vector<cd> sorted_poles(const StateSpace& m) {
  const Eigen::VectorXcd e = Eigen::EigenSolver<Matrix>(m.A()).eigenvalues();
  std::vector<cd> v(e.data(), e.data() + e.size());
  std::sort(v.begin(), v.end(), [](cd a, cd b) {
    return a.imag() != b.imag() ? a.imag() < b.imag() : a.real() < b.real();
  });
  return v;
}

TEST(ControlLoops, ControllerAsAseTuneWritesItGivesTheTunedClosedLoop) {
  // ase-tune's closed loop is controller_state_space + dynamic_feedback; its result
  // file lists each element as {kind: lead_lag, k: ..., T1: ..., T2: ...}. Pasted into a model
  // file's control loop, the same text must give the same closed loop.
  const FlightCondition fc = FlightCondition::from_velocity_density(120.0, 1.225);
  const StateSpace open =
      build_aeroelastic_plant(read_aeroelastic_file(goland_with("")), fc, {.loops = false});
  ControllerStructure c;
  c.gain = StructuredGain::full(Matrix::Zero(1, 1));
  const int y = find_signal(open.outputs(), "tip_te_acc");
  ASSERT_GE(y, 0);
  Eigen::VectorXd theta(3);
  theta << -0.0021, 0.013, 0.0041;
  c.elements.push_back(
      ControllerElement::siso("lead", ElementKind::lead_lag, 0, 0, theta));
  const StateSpace k =
      controller_state_space(c, c.parameters(), {"tip_te_acc"}, {"flap_cmd"});
  const StateSpace tuned = dynamic_feedback(open, k);
  std::string element = "{kind: lead_lag";
  const auto names = element_parameter_names(ElementKind::lead_lag);
  for (std::size_t j = 0; j < names.size(); ++j)
    element += ", " + names[j] + ": " + format_double(theta(static_cast<Eigen::Index>(j)));
  element += "}";
  const auto file = goland_with(
      "control_loops:\n  - {name: lead, from: tip_te_acc, to: flap_cmd, "
      "elements: [" +
      element + "]}\n");
  const StateSpace pasted = build_aeroelastic_plant(read_aeroelastic_file(file), fc);
  ASSERT_EQ(pasted.num_states(), tuned.num_states());
  const auto a = sorted_poles(tuned), b = sorted_poles(pasted);
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_LT(std::abs(a[i] - b[i]), 1e-9 * std::max(1.0, std::abs(a[i]))) << i;
  for (double w : {3.0, 60.0}) {
    const ComplexMatrix T1 = tuned.frequency_response(w), T2 = pasted.frequency_response(w);
    const int z = find_signal(tuned.outputs(), "wing_root_bending");
    const int zp = find_signal(pasted.outputs(), "wing_root_bending");
    const int u = find_signal(tuned.inputs(), "flap_cmd");
    EXPECT_LT(std::abs(T1(z, u) - T2(zp, u)), 1e-9 * std::abs(T1(z, u))) << w;
  }
}

TEST(ControlLoops, MimoStateSpaceLoopMatchesDynamicFeedback) {
  // Two measured outputs into one flap command through a 1-state, 2-input element.
  const FlightCondition fc = FlightCondition::from_velocity_density(110.0, 1.225);
  const auto file = goland_with(
      "control_loops:\n  - name: mimo\n    from: [tip_te_acc, wing_root_bending]\n"
      "    to: [flap_cmd]\n    elements:\n"
      "      - {kind: state_space, A: [[-40]], B: [[1, 0.5]], C: [[-0.003]], D: [[0.0001, 0]]}\n");
  const AeroelasticSetup s = read_aeroelastic_file(file);
  ASSERT_EQ(s.loops.size(), 1u);
  ASSERT_EQ(s.loops[0].from.size(), 2u);
  const StateSpace open = build_aeroelastic_plant(s, fc, {.loops = false});
  const StateSpace closed = build_aeroelastic_plant(s, fc);
  const StateSpace k = control_loop_model(s.loops[0]);
  EXPECT_EQ(k.num_inputs(), 2);
  const StateSpace want = dynamic_feedback(open, k);
  const auto a = sorted_poles(want), b = sorted_poles(closed);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_LT(std::abs(a[i] - b[i]), 1e-9 * std::max(1.0, std::abs(a[i]))) << i;
  EXPECT_GE(find_signal(closed.outputs(), "mimo"), 0);
}

TEST(ControlLoops, EarlierSpellingsSayHowToConvert) {
  auto error_of = [](const std::string& element) {
    try {
      (void)read_aeroelastic_file(
          goland_with("control_loops:\n  - {name: l, from: tip_te_acc, to: flap_cmd, elements: [" +
                      element + "]}\n"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("{kind: lead_lag, zero: 10, pole: 100}").find("T1 = 1/zero"),
            std::string::npos);
  EXPECT_NE(error_of("{kind: notch, omega: 1, zeta_zero: 0, zeta_pole: 1}").find("zeta_z"),
            std::string::npos);
  EXPECT_NE(error_of("{kind: gain, gain: 2}").find("`k`"), std::string::npos);
  EXPECT_NE(error_of("{kind: ss, A: [[1]], B: [[1]], C: [[1]], D: [[0]]}").find("state_space"),
            std::string::npos);
  EXPECT_NE(error_of("{kind: lead_lag, k: 1, T1: 0.1, T2: -1}").find("T2 = -1, expected"),
            std::string::npos);
  EXPECT_NE(error_of("{kind: lead_lag, k: 1, T1: 0.1}").find("T2"), std::string::npos);
  // A chain whose widths do not match.
  EXPECT_NE(error_of("{kind: state_space, A: [[-1]], B: [[1, 1]], C: [[1]], D: [[0, 0]]}")
                .find("2 inputs, expected 1"),
            std::string::npos);
}

}  // namespace
}  // namespace ase
