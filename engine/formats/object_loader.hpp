#pragma once
// Reads an object description (TOML) into an ObjectSpec, building the mesh scene once.
//
// Format (lengths mm, masses g; every key below is checked and any other key is an error):
//   name = "..."                      optional display name
//   mass_g = 350                      required, >= 0
//   center_of_mass = [x, y, z]        optional: sphere centre, or computed from a closed mesh
//   torque_reference = [x, y, z]      optional, default the centre of mass
//   torque_scale = rho                optional (> 0), default the largest distance from the
//                                     reference to the surface (|c - s| + r; farthest vertex)
//   gravity = [0, 0, -1]              optional direction (normalised), default -z
//   g = 9.81                          optional, m/s^2, > 0
//   [surface]  type = "sphere", center = [x, y, z], radius = r
//          or  type = "mesh", path = "file.obj" (relative to the TOML file), scale = 1.0
//              (optional, > 0: multiplies the OBJ's coordinates to give mm; every other length
//              in the file is in the scaled object frame)
//   [sites]    NAME = [x, y, z] ...
//   [disturbances.NAME]
//     masses = [{site = "bin0", mass_g = 100}, {position = [x, y, z], mass_g = 50}]
//     include_object_weight = false   optional
//     description = "..."             optional

#include <filesystem>

#include "engine/formats/object_spec.hpp"

namespace gwsweep {

/// Loads and validates the object file. A mesh is loaded, must be consistently oriented (see
/// orientation_defect), is checked for closedness (closure_defect) and, when closed, turned
/// outward-facing by the sign of its volume; its centre of mass is then computed when not given.
/// An open mesh is accepted only with an explicit center_of_mass, and its winding is taken as
/// given (counter-clockwise seen from outside = outward).
/// Throws InputError (engine/formats/input_error.hpp), one line `FILE:LINE: field 'KEY.PATH': problem`,
/// on any invalid input: unreadable or malformed TOML, unknown or missing key, wrong type or
/// value, unknown site, unreadable mesh, or an open mesh when the centre of mass must be computed.
ObjectSpec load_object_spec(const std::filesystem::path& toml_path);

}  // namespace gwsweep
