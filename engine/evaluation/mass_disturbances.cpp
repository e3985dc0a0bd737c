#include "engine/evaluation/mass_disturbances.hpp"

#include <Eigen/Geometry>

#include "engine/formats/input_error.hpp"

namespace gwsweep {

Vec3 weight_force(double mass_g, const Gravity& gravity) {
  return (mass_g / 1000.0 * gravity.g) * gravity.direction;
}

Disturbance disturbance_from_masses(std::string name, std::span<const PointMass> masses,
                                    const Gravity& gravity, const Vec3& torque_reference) {
  Disturbance d;
  d.name = std::move(name);
  for (const PointMass& m : masses) {
    const Vec3 f = weight_force(m.mass_g, gravity);
    d.force += f;
    d.torque += (m.position - torque_reference).cross(f);
  }
  return d;
}

Disturbance disturbance_from_spec(const DisturbanceSpec& spec, const ObjectSpec& object) {
  const Vec3& c = object.torque_frame.reference;
  Disturbance d = disturbance_from_masses(spec.name, spec.masses, object.gravity, c);
  // The object's own weight acts at its centre of mass, like any other mass.
  if (spec.include_object_weight) {
    const PointMass self{"", object.center_of_mass, object.mass_g};
    const Disturbance w = disturbance_from_masses("", {&self, 1}, object.gravity, c);
    d.force += w.force;
    d.torque += w.torque;
  }
  return d;
}

const DisturbanceSpec& find_disturbance_spec(const ObjectSpec& object, std::string_view name) {
  for (const DisturbanceSpec& spec : object.disturbances)
    if (spec.name == name) return spec;
  std::string known;
  for (const DisturbanceSpec& spec : object.disturbances)
    known += (known.empty() ? "" : ", ") + spec.name;
  if (known.empty()) known = "none defined";
  throw InputError(object.source.string(), 0, "disturbances." + std::string(name),
                   "unknown disturbance '" + std::string(name) + "' (known: " + known + ")");
}

Disturbance named_disturbance(const ObjectSpec& object, std::string_view name) {
  return disturbance_from_spec(find_disturbance_spec(object, name), object);
}

std::vector<Disturbance> object_disturbances(const ObjectSpec& object) {
  std::vector<Disturbance> out;
  out.reserve(object.disturbances.size());
  for (const DisturbanceSpec& spec : object.disturbances)
    out.push_back(disturbance_from_spec(spec, object));
  return out;
}

}  // namespace gwsweep
