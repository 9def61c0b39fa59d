#pragma once
/// @file
/// Aeroelastic model files (YAML, `kind: aeroelastic`, docs/aeroelastic.md) built into what an
/// analysis needs: the modal structure, its GAF table and rational fit, and the plant's
/// channels. Reading (aeroelastic_spec.hpp) and building are separate steps.

#include <filesystem>
#include <string>
#include <vector>

#include "asekit/aero/gaf_table.hpp"
#include "asekit/aero/rational_fit.hpp"
#include "asekit/aeroelastic/aeroelastic_model.hpp"
#include "asekit/aeroelastic/aeroelastic_spec.hpp"
#include "asekit/aeroelastic/control_loops.hpp"
#include "asekit/aeroelastic/plant_channels.hpp"

namespace ase {

/// Everything an analysis needs: modal structure, tabulated GAFs, their rational fit.
struct AeroelasticSetup {
  std::string name;
  ModalStructure structure;
  GafTable gaf;
  FitOptions fit_options;
  RationalFit fit;
  double density = 1.225;  ///< default density of flutter sweeps (kg/m^3), key `density`
  std::vector<ActuatorSpec> actuators;  ///< key `actuators` (surfaces not listed: direct)
  StructuralOutputs outputs;            ///< keys `outputs/sensors`, `outputs/loads`
  std::vector<ControlLoop> loops;       ///< key `control_loops` (closed by default)
};

/// Plant channels chosen by the user (the tools' options).
struct PlantOptions {
  bool actuators = true;  ///< false: every surface takes its deflection directly
  bool outputs = true;    ///< sensor and load outputs of the file
  bool loops = true;      ///< close the file's control loops (false: open-loop plant)
};

/// The aeroservoelastic plant of a model file at a flight condition: build_aeroelastic_model,
/// then the sensor and load outputs (plant_channels.hpp), then the actuators, then the control
/// loops (control_loops.hpp).
/// @throws InputError as build_aeroelastic_model and add_structural_outputs.
StateSpace build_aeroelastic_plant(const AeroelasticSetup& setup, const FlightCondition& fc,
                                   const PlantOptions& options = {});

/// True when the YAML/JSON file's top level has `kind: aeroelastic`.
bool is_aeroelastic_file(const std::filesystem::path& path);

/// Builds what a specification names (aeroelastic_spec.hpp): reads the files it refers to (beam
/// model, GAF source, Nastran deck and mode shapes), computes the structure's modes, the GAF
/// table (strip theory, the GAF source at the Mach number, or the doublet lattice) and its
/// rational fit, and checks what needs them (GAF and structure mode counts, actuator surfaces
/// against the GAF's control columns, row outputs one per mode, fit weights one per k).
/// Cost: the beam's modal analysis, strip theory or the doublet lattice, and the fit.
/// @throws InputError with file, line and key of the specification's source.
AeroelasticSetup build_aeroelastic_setup(const AeroelasticSpec& spec);

/// read_aeroelastic_spec() then build_aeroelastic_setup().
/// @throws InputError with file, line and key.
AeroelasticSetup read_aeroelastic_file(const std::filesystem::path& path);

}  // namespace ase
