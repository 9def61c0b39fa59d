#pragma once
/// @file
/// The parked elastic wind turbine as an assembly (structure/assembly.hpp), read from an
/// OpenFAST ElastoDyn deck (main file, blade and tower files with distributed properties;
/// ServoDyn yaw spring), and its named modes.
///
/// Frames (global, ElastoDyn's tower-base axes): x downwind, z up, y to the left looking
/// downwind; origin at the tower base. Components: tower (beam, clamped to the ground,
/// fore-aft bending along x, side-side along y), nacelle (rigid body on a yaw bearing about z
/// with the ServoDyn yaw spring and damper), hub (rigid body with HubIner about the shaft),
/// shaft tilted by ShftTilt with the rotor apex at OverHang along it, N blades (beams, coned by
/// PreCone, pitched by BlPitch, structural twist StrcTwst), drivetrain: the hub turns on a
/// revolute joint with DTTorSpr and DTTorDmp against a massless gearbox stage geared by GBRatio
/// to the generator (GenIner), which the brake locks to the nacelle. Gravity: the tower's axial
/// compression under its own and the tower-top weight (geometric stiffness), when on.
///
/// ElastoDyn models blade flap and edge bending only; the blades here are beams with the same
/// distributed mass and bending stiffnesses, axial and torsion made stiff (1e3 x the largest
/// bending stiffness, per m^2), no section offsets (ElastoDyn has none). Not modelled: platform
/// DOFs, teeter, furl, tip brakes, the gravity moments of the tower-top mass offsets and of the
/// blades, aerodynamics, rotation.

#include <filesystem>
#include <string>
#include <vector>

#include "asekit/structure/assembly.hpp"

namespace ase {

/// What the turbine model is built from (ElastoDyn names in the comments).
struct TurbineSpec {
  std::string source;                                       ///< main file, for messages
  int blades = 3;                                           ///< NumBl
  double tip_radius = 0;                                    ///< TipRad, m
  double hub_radius = 0;                                    ///< HubRad, m
  double precone = 0;                                       ///< PreCone, rad
  double overhang = 0;                                      ///< OverHang, m
  double shaft_tilt = 0;                                    ///< ShftTilt, rad
  double tower_to_shaft = 0;                                ///< Twr2Shft, m
  double tower_height = 0;                                  ///< TowerHt - TowerBsHt, m
  double hub_cm = 0;                                        ///< HubCM, m
  Eigen::Vector3d nacelle_cm = Eigen::Vector3d::Zero();     ///< NacCMxn, NacCMyn, NacCMzn
  double hub_mass = 0, hub_inertia = 0;                     ///< HubMass, HubIner
  double generator_inertia = 0;                             ///< GenIner (high-speed side), kg m^2
  double nacelle_mass = 0, nacelle_yaw_inertia = 0;         ///< NacMass, NacYIner (about yaw axis)
  double gear_ratio = 1;                                    ///< GBRatio
  double drivetrain_stiffness = 0, drivetrain_damping = 0;  ///< DTTorSpr, DTTorDmp
  double yaw_stiffness = 0, yaw_damping = 0;                ///< ServoDyn YawSpr, YawDamp
  double gravity = 9.80665;                                 ///< Gravity
  std::vector<double> pitch;                                ///< BlPitch per blade, rad
  BeamModel blade, tower;                                   ///< distributed properties (x/L tables)
};

/// Reads an ElastoDyn main file, its blade and tower files and, when `servodyn` is not empty,
/// the yaw spring and damper. Throws InputError naming the file and key or line: missing keys,
/// non-monotonic or missing stations, a blade count that does not match the blade files,
/// unsupported switches (platform DOFs, teeter, furl) by name.
TurbineSpec read_elastodyn(const std::filesystem::path& main,
                           const std::filesystem::path& servodyn = {});

struct TurbineOptions {
  double azimuth = 0;       ///< rad, of blade 1 (0 = up), rotor parked
  bool brake = true;        ///< generator locked to the nacelle
  bool gravity = true;      ///< tower axial preload
  int blade_elements = 15;  ///< uniform mesh, properties integrated exactly per piece
  int tower_elements = 10;
};

/// The assembly of the parked turbine (component names: tower, nacelle, hub, gear_in,
/// generator, blade1..bladeN). Throws InputError for a spec that cannot be built (blade count
/// < 1, gear ratio 0, tip radius not above the hub radius).
Assembly turbine_assembly(const TurbineSpec& spec, const TurbineOptions& options = {});

/// A mode of the parked turbine with its name: "tower fore-aft", "tower side-side",
/// "drivetrain", "blade collective flap", "blade asymmetric flap", "blade collective edge",
/// "blade asymmetric edge" (with a number within its kind), or "other".
struct NamedMode {
  std::string name;
  double frequency_hz = 0;
  AssemblyMode mode;
};

/// Lowest `count` modes of the assembled turbine, named from their kinetic energy by component,
/// tower-top motion, hub rotation and blade tip motion.
std::vector<NamedMode> turbine_modes(const AssembledStructure& s, const TurbineSpec& spec,
                                     const TurbineOptions& options, int count);

}  // namespace ase
