#pragma once
// A graspable object as described by an object TOML file (see load_object_spec): its surface,
// mass properties, torque frame, gravity, named sites, and named disturbance sets of masses.

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/geometry/graspable_surface.hpp"
#include "kernels/wrench.hpp"

namespace gwsweep {

/// Gravity in the object frame: unit direction and magnitude (m/s^2).
struct Gravity {
  Vec3 direction = -Vec3::UnitZ();
  double g = 9.81;
};

/// A named point of the object frame (e.g. a weight bin), mm.
struct NamedSite {
  std::string name;
  Vec3 position = Vec3::Zero();
};

/// A point mass of a disturbance. `site` names the site it was placed at, empty when the file gave
/// its position directly; `position` is resolved either way.
struct PointMass {
  std::string site;
  Vec3 position = Vec3::Zero();  ///< mm
  double mass_g = 0.0;           ///< > 0
};

/// A named set of masses; optionally also the object's own weight at its centre of mass.
struct DisturbanceSpec {
  std::string name;
  std::string description;
  std::vector<PointMass> masses;
  bool include_object_weight = false;
};

/// A disturbance set (docs/semantics.md section 11): the members a metric is taken over.
enum class DisturbanceSetKind {
  list,          ///< the listed wrenches
  combinations,  ///< every way to put `count` weights of mass_g in distinct sites of `sites`
  polytope,      ///< the convex hull of the listed vertices (metrics from the vertices)
};

/// A disturbance set as read: listed wrenches (list, polytope; force in N and torque in N*mm
/// about the object's torque reference, acting on the object) or weights over sites.
struct DisturbanceSetSpec {
  std::string name;
  std::string description;
  DisturbanceSetKind kind = DisturbanceSetKind::list;
  std::vector<std::array<double, 6>> wrenches;  ///< list and polytope: fx,fy,fz,tx,ty,tz
  std::vector<NamedSite> sites;                 ///< combinations: the candidate sites
  int count = 1;                                ///< combinations: 1 .. sites.size()
  double mass_g = 0.0;                          ///< combinations: each weight's mass, > 0
  bool include_object_weight = false;           ///< combinations: add the object's own weight
};

struct ObjectSpec {
  std::filesystem::path source;  ///< the TOML file it was read from
  std::string name;              ///< optional display name, empty when not given
  GraspableSurface surface;
  std::filesystem::path mesh_path;  ///< resolved OBJ path; empty for a sphere
  double mass_g = 0.0;
  Vec3 center_of_mass = Vec3::Zero();
  TorqueFrame torque_frame;  ///< reference c (mm) and scale rho (mm)
  Gravity gravity;
  std::vector<NamedSite> sites;               ///< in file order
  std::vector<DisturbanceSpec> disturbances;  ///< in file order
  std::string text;  ///< the TOML file's text as read (studies record it with its SHA-256)
  std::vector<DisturbanceSetSpec> disturbance_sets;  ///< [disturbance_sets.NAME], in file order
};

}  // namespace gwsweep
