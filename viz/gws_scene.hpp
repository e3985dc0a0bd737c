#pragma once
// What a GWS picture shows, computed once in C++ and drawn by both the interactive page
// (web/src/gws_view.js) and the static SVG (viz/gws_svg.hpp): for one grasp, the grasp wrench
// space in a 3-D space (`slice` or `projection`, docs/semantics.md 3) as a convex polytope
// (vertices and convex faces), the Q_eps ball, and each disturbance's balancing wrench -w with
// its Q_w and the point where the ray from the origin along -w leaves the hull.
//
// The hull is the kernel's (kernels/grasp_quality.hpp: projection_hull, wrench_hull_6d), from
// the same evaluate_quality call that gives the metrics, so the picture and the numbers cannot
// disagree:
// - projection: the 3-D hull of the projected wrenches; coplanar simplicial facets are merged
//   into one face;
// - slice: the 6-D hull's facets, each cut to a half-space of the three free coordinates, are
//   intersected (a box around the wrenches clipped by every half-space in turn), which works
//   whether or not the origin is inside.
// Coordinates are wrench coordinates: forces in N, torques divided by the torque scale rho (so
// also N); axis_scale() gives the factor back to N*mm.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/evaluation/grasp_evaluation.hpp"

namespace gwsweep::viz {

/// One face of the drawn hull: a convex polygon on the plane normal . x + offset = 0.
struct GwsFace {
  std::vector<int> loop;       ///< vertex indices, counter-clockwise seen from outside
  Vec3 normal = Vec3::Zero();  ///< unit, outward
  double offset = 0.0;
};

struct GwsDisturbance {
  std::string name;
  Vec3 balancing = Vec3::Zero();  ///< -w in the free coordinates: what the grasp must apply
  double q_w = 0.0;               ///< as evaluate_quality gives it (+inf: not resisted)
  /// Where the ray from the origin along -w leaves the hull: -w / Q_w (at distance |w| / Q_w).
  /// None when Q_w is +inf (the ray never leaves through a face that resists it) or 0 (w = 0).
  std::optional<Vec3> exit;
  /// Whether -w lies in the drawn hull (equivalently Q_w <= 1: a unit total normal force
  /// suffices). In slice space false also when -w is off the slice (off_slice).
  bool inside = false;
  /// slice only: -w's fixed coordinates differ from the slice's values, so the point drawn is
  /// the projection of -w onto the slice's coordinates, not a point of the slice.
  bool off_slice = false;
};

struct GwsAxis {
  std::string name;           ///< fx fy fz tx ty tz
  std::string label;          ///< e.g. "fz (N)", "tx/ρ (N), ρ = 40 mm"
  double to_physical = 1.0;   ///< coordinate x this = the physical value (rho for torques)
  std::string physical_unit;  ///< "N" or "N·mm"
};

struct GwsScene {
  std::string grasp;
  std::string space;  ///< "slice" or "projection"
  std::array<GwsAxis, 3> axes;
  std::array<double, 3> slice_at = {0, 0, 0};  ///< slice: values of the fixed coordinates
  std::array<std::string, 3> fixed_names;      ///< slice: their names
  TorqueFrame frame;
  std::string model;  ///< e.g. "pcwf, 8 edges"

  std::vector<Vec3> vertices;
  std::vector<GwsFace> faces;  ///< empty when the hull (or the slice) is empty or flat
  std::string hull_note;       ///< why there are no faces, when there are none
  /// A line shown under the panel's title, e.g. how the drawn values compare with a result
  /// file's (viz/result_row_scene.hpp); empty for none.
  std::string note;

  QualityResult quality;  ///< force_closure, q_eps (the radius of the ball), n_facets, ...
  std::vector<GwsDisturbance> disturbances;
  std::vector<Contact> contacts;  ///< for the object view: points, inward normals, mu
};

/// The scene of one grasp, evaluated with `options` (its space must be slice or projection;
/// facets are always counted, so the whole hull is built) and `disturbances`. Throws
/// std::invalid_argument for `6d` space.
GwsScene make_gws_scene(const std::string& grasp, std::span<const Contact> contacts,
                        const GraspEvalOptions& options, std::span<const Disturbance> disturbances);

/// The faces as triangles (a fan per face), for WebGL.
std::vector<std::array<int, 3>> scene_triangles(const GwsScene& scene);

/// The largest |coordinate| the picture must hold: vertices, balancing wrenches, exit points,
/// the Q_eps ball. Pictures of several grasps share the largest of theirs as one scale.
double scene_extent(const GwsScene& scene);

/// The name of wrench coordinate c (0..5): fx fy fz tx ty tz.
std::string coordinate_name(int c);

}  // namespace gwsweep::viz
