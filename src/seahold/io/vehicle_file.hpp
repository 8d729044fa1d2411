#pragma once
// Vehicle files: a vehicle's dynamic model as YAML data (SPEC R1.5), so that another vehicle
// can be simulated without recompiling. data/vehicles/angus003.yaml (six-d.o.f., thesis
// appendix A) and data/vehicles/angus003-reduced.yaml (surge/sway, table 7.1) ship with seahold.
//
// Schema (top level is a map; every key below is checked, unknown keys are refused):
//   model: six_dof | surge_sway     required
//   name: <text>                    required
//   description: <text>             optional
//   model: six_dof  -> M, B0 (6x6), D (6 numbers), E0, F0 (6x4), W, B, H (numbers) required;
//                      B_sign_u (6x6), E_u, E_v, E_r, F_u, F_v, F_r (6x4) optional, zero if absent.
//                      Matrices are lists of rows. See SixDofParams (six_dof_model.hpp).
//   model: surge_sway -> M11, M22, B11, B22, D_u, D_v, a1, a2, a3 (numbers), all required.
//                      See SurgeSwayParams (surge_sway_model.hpp).
//   model: fossen   -> the standard 6-d.o.f. model (vehicle/fossen_model.hpp), SI units:
//                      mass_kg, volume_m3, rho_kgpm3, g_mps2 (W = m g, B = rho g V);
//                      inertia_kgm2 (3 numbers: the diagonal, or 3 rows of 3) about the origin;
//                      r_G_m, r_B_m (3 numbers); added_mass (6 numbers or 6 rows of 6, positive:
//                      M_A = -[X_udot ...]); linear_damping, quadratic_damping (6 numbers);
//                      thruster_curves: a map name -> {table: [[command, thrust_N], ...]} |
//                        {odd_polynomial: [a1, a3, a5, ...], command_range: [lo, hi], samples: n}
//                        | {file: <thrust-curve file, relative to this file>};
//                      thrusters: a list of {name, position_m, direction (normalised on
//                        reading; zero length refused), curve (a name in thruster_curves),
//                        time_constant_s (optional, [0, 10] s: a first-order lag of the
//                        command, sim/plant.hpp; 0 or absent: none)};
//                      underactuated: [d.o.f. names] (optional): the d.o.f. the thrusters are
//                        declared unable to produce; any other lost d.o.f. is refused.
// Thrust-curve files (data/thrusters/*.yaml): name, description, command_unit (text), table.
// Numbers must be finite; the parameter checks of SixDofParams::validate() and
// SurgeSwayParams::validate() apply (positive masses, W, B; non-negative H, D; drag signs).
#include <filesystem>
#include <memory>

#include "seahold/vehicle/vehicle_description.hpp"

namespace seahold::io {

/// Parses and validates a vehicle file. Throws seahold::InputError(file, key, value, expected)
/// for a missing or unreadable file, invalid YAML, a missing, unknown or mistyped key, a
/// matrix of the wrong size, a non-finite number or a parameter that fails validation.
vehicle::VehicleDescription readVehicleFile(const std::filesystem::path& path);

/// readVehicleFile, then the model it describes.
std::unique_ptr<vehicle::VehicleModel> loadVehicleFile(const std::filesystem::path& path);

/// Parses a thrust-curve file (name, description, command_unit, table). Throws InputError.
vehicle::ThrustCurve readThrustCurveFile(const std::filesystem::path& path);

struct Scenario;
/// The scenario's vehicle file with the scenario's overrides (sign_velocity, sign_smoothing_mps).
std::unique_ptr<vehicle::VehicleModel> loadScenarioVehicle(const Scenario& sc);

}  // namespace seahold::io
