#pragma once
/// @file
/// The free-flight model kind (`kind: free_flight` files, docs/free-flight.md) as a
/// re-linearizable model (analysis/relinearizable.hpp), so that ase-rlocus can sweep the flight
/// condition: `ase-rlocus models/helicopter_free_flight/helicopter.yaml --sweep speed=0:10:60`.
/// Each linearize() trims at the operating point (the file's trim variables, targets and start
/// values), takes the stability and control derivatives and returns the 6-DOF model
/// (flight_dynamics.hpp). A built-in kind of kinds/model_kinds.hpp.

#include <filesystem>
#include <memory>

#include "asekit/analysis/relinearizable.hpp"

namespace ase {

/// Parameters: speed (m/s), flight_path_angle, sideslip (rad), turn_rate (rad/s).
/// @throws InputError from read_free_flight_spec (file, line, key). linearize() throws
/// NumericalError naming the file and the remaining trim residual when the trim does not
/// converge. Cost of linearize(): one free-flight trim and 20 load evaluations.
std::unique_ptr<RelinearizableModel> open_free_flight_relinearizable(
    const std::filesystem::path& path);

}  // namespace ase
