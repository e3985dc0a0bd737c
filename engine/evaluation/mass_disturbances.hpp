#pragma once
// Disturbances made of point masses under gravity (docs/semantics.md section 6), and lookup of an
// object's named disturbance sets.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/evaluation/grasp_evaluation.hpp"
#include "engine/formats/object_spec.hpp"

namespace gwsweep {

/// Weight of a mass: f = mass_g / 1000 * g * direction (N). Precondition: direction is unit.
Vec3 weight_force(double mass_g, const Gravity& gravity);

/// Sum over the masses of f_i and of the torque (q_i - c) x f_i about `torque_reference` c
/// (N*mm). An empty list gives the zero disturbance.
Disturbance disturbance_from_masses(std::string name, std::span<const PointMass> masses,
                                    const Gravity& gravity, const Vec3& torque_reference);

/// The object's disturbance set `spec` as a Disturbance about the object's torque reference,
/// plus the object's own weight at its centre of mass when spec.include_object_weight.
Disturbance disturbance_from_spec(const DisturbanceSpec& spec, const ObjectSpec& object);

/// The object's disturbance set called `name`. Throws InputError (engine/formats/input_error.hpp) naming
/// the object file and the unknown name, and listing the known names, when there is none.
const DisturbanceSpec& find_disturbance_spec(const ObjectSpec& object, std::string_view name);

/// disturbance_from_spec(find_disturbance_spec(object, name), object).
Disturbance named_disturbance(const ObjectSpec& object, std::string_view name);

/// Every disturbance set of the object, in file order.
std::vector<Disturbance> object_disturbances(const ObjectSpec& object);

}  // namespace gwsweep
