// Actuators, sensor and load outputs of the aeroelastic plant (plant_channels.hpp): actuator
// transfer functions, strip-theory load rows against Theodorsen at k = 0, and the state-space
// load transfer functions against the frequency-domain solution with the tabulated GAFs.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "asekit/aero/gaf_file.hpp"
#include "asekit/aeroelastic/aeroelastic_file.hpp"
#include "asekit/core/error.hpp"
#include "asekit/io/number_format.hpp"
#include "asekit/structure/beam_file.hpp"
#include "support/test_support.hpp"

namespace ase {
namespace {

using cd = std::complex<double>;

const AeroelasticSetup& goland() {
  static const AeroelasticSetup s =
      read_aeroelastic_file(test::source_dir() / "models/goland_wing/aeroelastic.yaml");
  return s;
}

/// Response of output `out` to input (or disturbance) `name`, combining the value, rate and
/// acceleration channels of a direct surface or gust as i omega powers.
cd response(const StateSpace& ss, double omega, const std::string& out, const std::string& in,
            bool triple) {
  const ComplexMatrix F = ss.frequency_response(omega);
  const int o = require_signal(ss.outputs(), out, "output");
  int i = find_signal(ss.inputs(), in);
  if (i < 0) i = ss.num_inputs() + require_signal(ss.disturbances(), in, "disturbance");
  if (!triple) return F(o, i);
  const cd iw(0.0, omega);
  return F(o, i) + iw * F(o, i + 1) + iw * iw * F(o, i + 2);
}

TEST(Actuator, TransferFunctionRateAndAcceleration) {
  const ActuatorSpec a{"flap", {1.25e7}, {1, 500, 122500, 1.25e7}};
  const StateSpace act = actuator_model(a);
  ASSERT_EQ(act.num_states(), 3);
  EXPECT_EQ(act.states()[0].name, "flap_act");
  EXPECT_EQ(act.states()[2].name, "flap_act_accel");
  EXPECT_EQ(act.inputs()[0].name, "flap_cmd");
  for (double w : {0.0, 10.0, 150.0, 900.0}) {
    const cd s(0.0, w);
    const cd tf = 1.25e7 / (s * s * s + 500.0 * s * s + 122500.0 * s + 1.25e7);
    const ComplexMatrix F = act.frequency_response(w);
    EXPECT_LT(std::abs(F(0, 0) - tf), 1e-12);
    EXPECT_LT(std::abs(F(1, 0) - s * tf), 1e-9 * (1 + w));
    EXPECT_LT(std::abs(F(2, 0) - s * s * tf), 1e-9 * (1 + w * w));
  }
  // General numerator (a zero): deflection, rate, acceleration still N/D, s N/D, s^2 N/D.
  const StateSpace z = actuator_model({"ail", {2.0, 400.0}, {1, 30, 900, 4000}});
  EXPECT_EQ(z.states()[0].name, "ail_act_1");
  for (double w : {3.0, 70.0}) {
    const cd s(0.0, w), tf = (2.0 * s + 400.0) / (s * s * s + 30.0 * s * s + 900.0 * s + 4000.0);
    const ComplexMatrix F = z.frequency_response(w);
    EXPECT_LT(std::abs(F(0, 0) - tf), 1e-12);
    EXPECT_LT(std::abs(F(2, 0) - s * s * tf), 1e-9 * w * w);
  }
  EXPECT_THROW(actuator_model({"flap", {1.0, 0.0}, {1.0, 2.0, 3.0}}), InputError);  // degree
  EXPECT_THROW(actuator_model({"flap", {1.0}, {0.0, 1.0, 3.0}}), InputError);       // leading 0
}

TEST(Actuator, PlantCommandEqualsDirectDeflectionTimesActuator) {
  const AeroelasticSetup& s = goland();
  const FlightCondition fc = FlightCondition::from_velocity_density(120.0, 1.225);
  const StateSpace direct = build_aeroelastic_plant(s, fc, {.actuators = false});
  const StateSpace plant = build_aeroelastic_plant(s, fc);
  EXPECT_EQ(plant.num_states(), direct.num_states() + 3);
  EXPECT_LT(find_signal(plant.inputs(), "flap"), 0);
  EXPECT_GE(find_signal(plant.inputs(), "flap_cmd"), 0);
  EXPECT_GE(find_signal(plant.states(), "flap_act_rate"), 0);
  const StateSpace act = actuator_model(s.actuators.at(0));
  for (double w : {2.0, 60.0, 250.0}) {
    const cd a = act.frequency_response(w)(0, 0);
    for (const char* out : {"mode1", "wing_root_bending", "tip_te_acc"}) {
      const cd want = response(direct, w, out, "flap", true) * a;
      const cd got = response(plant, w, out, "flap_cmd", false);
      EXPECT_LT(std::abs(got - want), 1e-8 * std::abs(want)) << out << " " << w;
    }
    EXPECT_LT(std::abs(response(plant, w, "flap", "flap_cmd", false) - a), 1e-12);
  }
}

TEST(StructuralOutputs, AerodynamicLoadRowsMatchTheodorsenAtZeroFrequency) {
  // Uniform wing, gust per unit angle at k = 0: lift q 2 pi (2b) per unit span at the quarter
  // chord, so root shear 4 pi b L, bending 4 pi b L^2 / 2 and torque (about +span, nose down)
  // -4 pi b L (a + 1/2) b; midpoint strips integrate these exactly.
  const AeroelasticSetup& s = goland();
  ASSERT_EQ(s.outputs.k.front(), 0.0);
  const double b = 0.9144, a = -0.34, L = 6.096, pi = std::numbers::pi;
  const ComplexMatrix& q0 = s.outputs.aero_loads.front();
  const int g = static_cast<int>(q0.cols()) - 1;
  EXPECT_NEAR(q0(0, g).real(), 4 * pi * b * L * L / 2, 1e-9 * L * L);
  EXPECT_NEAR(q0(1, g).real(), 4 * pi * b * L, 1e-9 * L);
  EXPECT_NEAR(q0(2, g).real(), -4 * pi * b * L * (a + 0.5) * b, 1e-9 * L);
  EXPECT_NEAR(std::abs(q0(0, g).imag()), 0.0, 1e-12);
}

/// Frequency-domain loads per unit gust velocity (column n + nc + j of the GAF table divided by
/// V) or per unit flap deflection, with the TABULATED GAFs at table point l.
cd tabulated_load(const AeroelasticSetup& s, const FlightCondition& fc, int l, int row, int col,
                  bool modal_displacement) {
  const int n = s.structure.num_modes();
  const double V = fc.velocity, q = fc.dynamic_pressure(), w = s.gaf.k[l] * V / s.fit.semichord;
  const ComplexMatrix Q = s.gaf.all_columns(l);
  const double scale = col >= n + s.gaf.num_controls() ? 1.0 / V : 1.0;
  const ComplexMatrix Z = -w * w * s.structure.M.cast<cd>() + cd(0, w) * s.structure.C.cast<cd>() +
                          s.structure.K.cast<cd>() - q * Q.leftCols(n);
  const ComplexVector xi = Z.lu().solve(ComplexVector(q * scale * Q.col(col)));
  if (modal_displacement) return (s.outputs.modal_loads.row(row).cast<cd>() * xi)(0);
  const ComplexMatrix& QL = s.outputs.aero_loads[l];
  return (-w * w * s.outputs.inertia_loads.row(row).cast<cd>() * xi)(0) +
         q * ((QL.row(row).head(n) * xi)(0) + scale * QL(row, col));
}

TEST(StructuralOutputs, LoadTransferFunctionsEqualTabulatedGafSolution) {
  const AeroelasticSetup& s = goland();
  const FlightCondition fc = FlightCondition::from_velocity_density(110.0, 1.225);
  const StateSpace plant = build_aeroelastic_plant(s, fc, {.actuators = false});
  const int n = s.structure.num_modes(), flap = n, gust = n + 1;
  static const char* names[] = {"wing_root_bending", "wing_root_shear", "wing_root_torque"};
  for (int row = 0; row < 3; ++row)
    for (int col : {flap, gust}) {
      const std::string in = col == flap ? "flap" : "gust";
      for (bool md : {false, true}) {
        const std::string out = std::string(names[row]).replace(9, 0, md ? "_md" : "");
        double peak = 0.0, worst = 0.0;
        for (int l = 1; l < s.gaf.num_k(); ++l) {
          const double w = s.gaf.k[l] * fc.velocity / s.fit.semichord;
          if (s.gaf.k[l] > 1.5) break;  // the band the model file fits (frequency_weights)
          const cd want = tabulated_load(s, fc, l, md ? 3 + row : row, col, md);
          const cd got = response(plant, w, out, in, true);
          peak = std::max(peak, std::abs(want));
          worst = std::max(worst, std::abs(got - want));
        }
        // Within the fit error: a few percent of the peak response.
        EXPECT_LT(worst, 0.03 * peak) << out << " / " << in;
        std::printf("%-22s / %-4s: max error %.3g of peak %.4g\n", out.c_str(), in.c_str(),
                    worst / peak, peak);
      }
    }
}

TEST(StructuralOutputs, ForceSummationAndModalDisplacementAgreeStatically) {
  // A static gust (omega -> 0): both methods give the root loads of the same deformed wing. The
  // modal-displacement method converges slowly with the number of modes (-EI w''' of 4 modes
  // misses ~20 % of the root shear of a distributed load; force summation is exact for the
  // modal deformation), so bending and torque are compared.
  const AeroelasticSetup& s = goland();
  const StateSpace plant =
      build_aeroelastic_plant(s, FlightCondition::from_velocity_density(100.0, 1.225));
  for (const char* q : {"_bending", "_torque"}) {
    const double fs = response(plant, 1e-6, std::string("wing_root") + q, "gust", true).real();
    const double md = response(plant, 1e-6, std::string("wing_root_md") + q, "gust", true).real();
    std::printf("static gust root%s: force summation %.6g, modal displacement %.6g\n", q, fs, md);
    EXPECT_NEAR(md, fs, 0.05 * std::abs(fs)) << q;
  }
  // Sensors: tip trailing-edge displacement = w + x phi of the modal response.
  const ComplexMatrix F = plant.frequency_response(30.0);
  const int te = require_signal(plant.outputs(), "tip_te_disp", "output");
  const int g = plant.num_inputs() + require_signal(plant.disturbances(), "gust", "disturbance");
  cd want = 0.0;
  for (int j = 0; j < s.structure.num_modes(); ++j) want += s.outputs.sensor_shapes(1, j) * F(j, g);
  EXPECT_LT(std::abs(F(te, g) - want), 1e-12 * std::abs(want));
}

TEST(StructuralOutputs, BadStationIsAnInputError) {
  EXPECT_THROW(load_method_from_string("lumped"), InputError);
  const AeroelasticSetup& s = goland();
  EXPECT_THROW(fit_load_rows({0.0}, {s.outputs.aero_loads[0]}, s.fit), InputError);
}

// ---- Outputs given as rows over the modal coordinates (models without mode shapes) ----------

/// One folder for the whole run (test::temp_dir() empties its folder at every call).
const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = test::temp_dir();
  return dir;
}

std::filesystem::path write_model(const std::string& name, const std::string& text) {
  const std::filesystem::path p = scratch() / name;
  std::ofstream(p) << text;
  return p;
}

std::string jet_transport_modal(const std::string& outputs) {
  return "kind: aeroelastic\nunits: in-lbf-s\ndensity: 1.146e-7\nstructure:\n  modal:\n"
         "    mass: [8.9735, 994.534]\n    frequencies_hz: [1.8309, 3.6540]\n    unit: in\n"
         "aero:\n  gaf: " +
         (test::source_dir() / "models/jet_transport/jet_transport_gaf.yaml").string() +
         "\nfit: {method: roger, lags: [0.05, 0.1, 0.2, 0.4]}\n" + outputs;
}

int row_of(const StateSpace& ss, const std::string& name) {
  return require_signal(ss.outputs(), name, "output");
}

// A sensor row equal to a unit vector is exactly that modal coordinate (displacement, velocity,
// acceleration, with D and H); a load row equal to a stiffness row is the spring force K_j xi.
TEST(RowOutputs, UnitSensorRowIsTheModalCoordinateAndStiffnessRowTheSpringForce) {
  const AeroelasticSetup s = read_aeroelastic_file(write_model(
      "rows.yaml", jet_transport_modal("outputs:\n  sensors: [{name: m2, row: [0, 1], unit: in}]\n"
                                       "  loads: [{name: spring2, row: [0, 524223.46612995496], "
                                       "unit: lbf}]\n")));
  const StateSpace p =
      build_aeroelastic_plant(s, FlightCondition::from_velocity_density(9000.0, 1.146e-7));
  const std::pair<const char*, const char*> same[] = {
      {"m2_disp", "mode2"}, {"m2_vel", "mode2_dot"}, {"m2_acc", "mode2_accel"}};
  for (const auto& [sensor, modal] : same) {
    const int a = row_of(p, sensor), b = row_of(p, modal);
    EXPECT_EQ(p.C().row(a), p.C().row(b)) << sensor;
    EXPECT_EQ(p.D().row(a), p.D().row(b)) << sensor;
    EXPECT_EQ(p.H().row(a), p.H().row(b)) << sensor;
  }
  EXPECT_EQ(p.outputs()[static_cast<std::size_t>(row_of(p, "m2_acc"))].unit, "in/s^2");
  // K_22 = m_2 omega_2^2 of the file's modal data.
  EXPECT_NEAR(s.structure.K(1, 1), 524223.46612995496, 1e-9 * 524223.0);
  const int f = row_of(p, "spring2");
  EXPECT_EQ(p.C().row(f), 524223.46612995496 * p.C().row(row_of(p, "mode2")));
  EXPECT_EQ(p.D().row(f).norm(), 0.0);  // (the jet transport has no control columns)
  EXPECT_EQ(p.H().row(f).norm(), 0.0);
  EXPECT_EQ(p.outputs()[static_cast<std::size_t>(f)].unit, "lbf");
}

TEST(RowOutputs, TypicalSectionTrailingEdgeAndPitchSpring) {
  const AeroelasticSetup s =
      read_aeroelastic_file(test::source_dir() / "models/typical_section/aeroelastic.yaml");
  PlantOptions direct;
  direct.actuators = false;
  const StateSpace p =
      build_aeroelastic_plant(s, FlightCondition::from_velocity_density(80.0, 1.225), direct);
  // z = w - x theta at x = (1 - a) b = 1.2 m aft of the axis.
  const Matrix te = p.C().row(row_of(p, "plunge")) - 1.2 * p.C().row(row_of(p, "pitch"));
  EXPECT_LT((p.C().row(row_of(p, "trailing_edge_disp")) - te).norm(), 1e-15 * te.norm());
  const double Ka = s.structure.K(1, 1);
  EXPECT_NEAR(Ka, 20 * std::numbers::pi * 1.225 * 0.24 * 2500.0, 1e-9 * Ka);
  EXPECT_LT(
      (p.C().row(row_of(p, "pitch_spring_moment")) - Ka * p.C().row(row_of(p, "pitch"))).norm(),
      1e-9 * Ka);
}

void expect_input_error(const std::string& text, const std::string& needle) {
  try {
    (void)read_aeroelastic_file(write_model("bad_rows.yaml", text));
    FAIL() << "expected an InputError mentioning " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(RowOutputs, BadRowsAreInputErrors) {
  expect_input_error(jet_transport_modal("outputs:\n  sensors: [{name: a, row: [1, 2, 3]}]\n"),
                     "expected one per mode (2)");
  expect_input_error(jet_transport_modal("outputs:\n  sensors: [{name: a, y: 3.0}]\n"),
                     "need a beam structure");
  expect_input_error(jet_transport_modal("outputs:\n  loads: [{name: a, row: [1, 0], unit: lbf, "
                                         "method: force_summation}]\n"),
                     "expected modal_displacement");
  expect_input_error(jet_transport_modal("outputs:\n  loads: [{name: a, row: [1, 0]}]\n"),
                     "/outputs/loads/0/unit");
}

// Fit errors of a model file name the file and the `fit` key.
TEST(ModelFileFitErrors, LagRootsAndTooFewFrequencies) {
  const std::string text =
      test::read_text(test::source_dir() / "models/typical_section/aeroelastic.yaml");
  const std::string lags = "lags: [0.05, 0.15, 0.3, 0.6]";
  ASSERT_NE(text.find(lags), std::string::npos);
  std::string neg = text;
  neg.replace(neg.find(lags), lags.size(), "lags: [0.05, -0.15]");
  expect_input_error(neg, "key '/fit': ");
  std::string few = text;
  const std::string k =
      "k: [0, 0.02, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.5, 0.6, 0.8, 1.0, 1.5, 2.0]";
  ASSERT_NE(few.find(k), std::string::npos);
  few.replace(few.find(k), k.size(), "k: [0, 0.3]");
  expect_input_error(few, "singular");
}

// Coupled generalized matrices given in the file reproduce the typical section exactly.
TEST(CoupledModalMatrices, ReproduceTheTypicalSection) {
  const AeroelasticSetup ts =
      read_aeroelastic_file(test::source_dir() / "models/typical_section/aeroelastic.yaml");
  GafSet set;
  set.tables.push_back(ts.gaf);
  write_gaf_set(set, scratch() / "ts_gaf.yaml");
  const auto row = [](const Matrix& X, int i) {
    return "[" + format_double(X(i, 0)) + ", " + format_double(X(i, 1)) + "]";
  };
  const Matrix &M = ts.structure.M, &K = ts.structure.K;
  const std::string head = "kind: aeroelastic\nstructure:\n  modal:\n    mass_matrix: [" +
                           row(M, 0) + ", " + row(M, 1) + "]\n    stiffness_matrix: [" + row(K, 0) +
                           ", " + row(K, 1) + "]\n";
  const std::string tail =
      "aero: {gaf: ts_gaf.yaml}\nfit: {method: roger, lags: [0.05, 0.15, 0.3, 0.6], "
      "gust_lags: [0.05, 0.15, 0.3, 0.6]}\n";
  const AeroelasticSetup m = read_aeroelastic_file(write_model("coupled.yaml", head + tail));
  const FlightCondition fc = FlightCondition::from_velocity_density(100.0, 1.225);
  const Matrix A = aeroelastic_state_matrix(ts.structure, ts.fit, fc);
  EXPECT_LT((aeroelastic_state_matrix(m.structure, m.fit, fc) - A).norm(), 1e-12 * A.norm());
  expect_input_error(
      head + "  damping: {kind: viscous, values: [0.01]}\n" + tail,
      "key '/structure/damping': modal damping: the mass or stiffness matrix is coupled");
  expect_input_error(
      "kind: aeroelastic\nstructure:\n  modal:\n    mass_matrix: [[1, 2], [2, "
      "1]]\n    stiffness_matrix: [[1, 0], [0, 1]]\n" +
          tail,
      "positive definite");
}

// A flight condition outside the GAF table's Mach range, or away from the fit's Mach.
TEST(MachRange, OutsideTheTableIsAnInputError) {
  const std::string gaf = (test::source_dir() / "models/bah_wing/bah_wing_gaf.yaml").string();
  const std::string text = "kind: aeroelastic\nstructure:\n  modal:\n    file: " +
                           (test::source_dir() / "models/bah_wing/bah_plane_modes.csv").string() +
                           "\naero:\n  gaf: " + gaf + "\n  mach: MACH\nfit: {lags: [0.1, 0.5]}\n";
  std::string bad = text;
  bad.replace(bad.find("MACH"), 4, "0.5");
  expect_input_error(bad, "/aero/mach");
  std::string ok = text;
  ok.replace(ok.find("MACH"), 4, "0.2");
  const AeroelasticSetup s = read_aeroelastic_file(write_model("mach.yaml", ok));
  EXPECT_THROW(build_aeroelastic_plant(s, FlightCondition::from_mach_altitude(0.6, 0.0)),
               InputError);
  EXPECT_NO_THROW(build_aeroelastic_plant(s, FlightCondition::from_mach_altitude(0.2, 0.0)));
}

// Misspelled keys of aeroelastic model files were silently ignored (issue 15): `damping_matrx`
// left the structure undamped, `k:` on a gain element left the gain at 1.
TEST(ModelFileKeys, MisspelledKeysAreErrorsThatListTheAllowedOnes) {
  const std::string coupled =
      "kind: aeroelastic\nstructure:\n  modal:\n    mass_matrix: [[1, 0], [0, 1]]\n"
      "    stiffness_matrix: [[4, 0], [0, 9]]\n    damping_matrx: [[0.1, 0], [0, 0.1]]\n"
      "aero:\n  gaf: x.yaml\n";
  expect_input_error(coupled,
                     ":6:5: key '/structure/modal/damping_matrx': found an unknown key, expected "
                     "one of unit, mass_matrix, stiffness_matrix, damping_matrix,");
  expect_input_error(jet_transport_modal("fitt: {lags: [0.1]}\n"),
                     "key '/fitt': found an unknown key, expected one of asekit, kind, name,");
  expect_input_error(jet_transport_modal("control_loops:\n  - {name: l, from: m2, to: u, "
                                         "elements: [{kind: gain, gain: 0.0155}]}\n"),
                     "the gain of an element is `k`");
  expect_input_error(jet_transport_modal("control_loops:\n  - {name: l, from: m2, to: u, "
                                         "elements: [{kind: pid, gain: 1}]}\n"),
                     "key '/control_loops/0/elements/0/kind': found 'pid', expected an element "
                     "kind: gain, lead_lag,");
  expect_input_error(
      jet_transport_modal("outputs:\n  sensors: [{name: a, row: [1, 0], unt: in}]\n"),
      "key '/outputs/sensors/0/unt': found an unknown key");
  // The kind rule: a beam structure file is not an aeroelastic model file.
  expect_input_error("structure:\n  length: 1\n",
                     "bad_rows.yaml:1:1: found 'structure' (by its keys), expected aeroelastic");
}

// ase-modes took an aeroelastic model file for a beam file (a line starting with `structure:`).
TEST(ModelFileKeys, AnAeroelasticFileIsNotAStructureFile) {
  EXPECT_FALSE(
      is_structure_file(test::source_dir() / "models/goland_wing/aeroelastic.yaml"));
  EXPECT_TRUE(
      is_structure_file(test::source_dir() / "models/goland_wing/goland_wing.yaml"));
  EXPECT_TRUE(is_aeroelastic_file(test::source_dir() / "models/goland_wing/aeroelastic.yaml"));
  EXPECT_FALSE(is_aeroelastic_file(test::source_dir() / "models/goland_wing/goland_wing.yaml"));
}

// Every bundled aeroelastic model file passes the key checks (valid files load as before).
TEST(ModelFileKeys, BundledModelsLoad) {
  for (const char* m : {"goland_wing", "bah_wing", "jet_transport", "typical_section"}) {
    const auto path = test::source_dir() / "models" / m / "aeroelastic.yaml";
    EXPECT_NO_THROW((void)read_aeroelastic_file(path)) << m;
  }
}

TEST(ModelFileKeys, CountsAreCheckedIntegers) {
  const std::string text =
      test::read_text(test::source_dir() / "models/goland_wing/aeroelastic.yaml");
  const std::string key = "file: goland_wing.yaml";
  ASSERT_NE(text.find(key), std::string::npos);
  std::string yaml = text;
  yaml.replace(yaml.find(key), key.size(),
               "file: " + (test::source_dir() / "models/goland_wing/goland_wing.yaml").string());
  const std::string strips = "strips: ";
  const auto at = yaml.find(strips);
  ASSERT_NE(at, std::string::npos);
  const auto end = yaml.find_first_of(",}\n", at);
  yaml.replace(at, end - at, "strips: 40.5");
  expect_input_error(yaml,
                     "key '/aero/strip_theory/strips': found 40.5, expected an integer "
                     "from 1 to 100000");
}

}  // namespace
}  // namespace ase

namespace ase {
namespace {

// Reading and building are separate steps: the reader opens no other file, so a missing beam
// model is the builder's error (naming the beam file), and a specification edited between the
// steps builds what it says.
TEST(AeroelasticSpec, ReaderOpensNoOtherFileAndAnEditedSpecBuilds) {
  const std::string text =
      "kind: aeroelastic\nstructure: {file: no_such_beam.yaml, modes: 2}\n"
      "aero:\n  strip_theory: {semichord: 1.0, axis: 0.0}\n  k: [0, 0.5, 1.0]\n"
      "fit: {method: roger, lags: [0.2]}\n";
  const AeroelasticSpec spec = read_aeroelastic_spec(write_model("missing_beam.yaml", text));
  EXPECT_EQ(spec.structure_source, StructureSource::beam_file);
  EXPECT_EQ(spec.beam_file.filename(), "no_such_beam.yaml");
  EXPECT_EQ(spec.beam_modes, 2);
  EXPECT_EQ(spec.k, (std::vector<double>{0.0, 0.5, 1.0}));
  try {
    (void)build_aeroelastic_setup(spec);
    ADD_FAILURE() << "a missing beam file must be an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_beam.yaml"), std::string::npos) << e.what();
  }

  AeroelasticSpec section =
      read_aeroelastic_spec(test::source_dir() / "models/typical_section/aeroelastic.yaml");
  EXPECT_EQ(section.structure_source, StructureSource::typical_section);
  const AeroelasticSetup as_read = build_aeroelastic_setup(section);
  section.k = {0.0, 0.1, 0.3, 0.6, 1.0, 1.5};
  section.fit.frequency_weights.clear();
  const AeroelasticSetup edited = build_aeroelastic_setup(section);
  EXPECT_EQ(edited.gaf.k, section.k);
  EXPECT_EQ(as_read.structure.M, edited.structure.M);
  EXPECT_NE(as_read.gaf.k, edited.gaf.k);
}

// A check that needs the built GAF table still names the key of the file.
TEST(AeroelasticSpec, ActuatorOfAnUnknownSurfaceNamesItsKey) {
  const std::string text = jet_transport_modal("actuators:\n  rudder: {numerator: [1], "
                                               "denominator: [0.01, 0.2, 1]}\n");
  const AeroelasticSpec spec = read_aeroelastic_spec(write_model("rudder.yaml", text));
  ASSERT_EQ(spec.actuators.size(), 1u);
  try {
    (void)build_aeroelastic_setup(spec);
    ADD_FAILURE() << "an unknown surface must be an InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("rudder.yaml:"), std::string::npos) << m;
    EXPECT_NE(m.find("/actuators/rudder"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace ase
