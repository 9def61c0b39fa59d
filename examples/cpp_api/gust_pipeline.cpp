// The demo pipeline through library calls only (no tool, no subprocess): an aeroelastic model
// file -> the plant at one flight condition -> its modes -> RMS loads in von Karman turbulence ->
// the plant exported to MATLAB. Usage: gust_pipeline MODEL.yaml OUT_DIR
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "asekit/asekit.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: gust_pipeline MODEL.yaml OUT_DIR\n";
    return 2;
  }
  try {
    const std::filesystem::path model = argv[1], out = argv[2];
    std::filesystem::create_directories(out);

    // 1. The plant at V = 120 m/s, sea-level density.
    const ase::AeroelasticSetup setup = ase::read_aeroelastic_file(model);
    const ase::FlightCondition fc = ase::FlightCondition::from_velocity_density(120.0, 1.225, 0.0);
    const ase::StateSpace plant = ase::build_aeroelastic_plant(setup, fc, {});

    // 2. Its modes (undamped natural frequency, damping ratio).
    const ase::ModalResult modes = ase::modal_analysis(plant);
    if (!modes.ok()) throw ase::NumericalError(modes.message);
    for (const ase::Mode& m : modes.modes)
      if (m.eigenvalue.imag() > 0)
        std::printf("mode %8.4f Hz  damping %8.5f\n", m.frequency_hz, m.damping);

    // 3. RMS responses to von Karman turbulence of 1 m/s RMS, L = 762 m, entering through the
    //    plant's gust-velocity disturbance. Its gust_rate and gust_accel columns (the fit's A1
    //    and A2 gust terms) are part of the gust: extract_gust_plant folds them in
    //    (docs/gust.md), as `ase-gust --gust-input gust` does.
    ase::GustPlantOptions gust_options;
    gust_options.gust_input = "gust";
    const ase::GustPlant gp = ase::extract_gust_plant(plant, gust_options);
    ase::Turbulence turbulence;
    turbulence.velocity = fc.velocity;
    const ase::GustResult gust = ase::gust_response(gp, turbulence);
    for (const ase::OutputStatistics& o : gust.primary().outputs)
      std::printf("%-24s rms %.6g %s  N0 %.4g Hz\n", o.name.c_str(), o.rms, o.unit.c_str(), o.n0);

    // 4. The plant, with its signal names, units and operating point, as a MATLAB file.
    ase::write_model(plant, out / "plant.mat");
    std::printf("wrote %s\n", (out / "plant.mat").c_str());
    return 0;
  } catch (const ase::Error& e) {
    std::cerr << "gust_pipeline: error: " << e.what() << "\n";
    return 2;
  }
}
