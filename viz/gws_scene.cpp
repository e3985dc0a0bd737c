#include "viz/gws_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

#include "kernels/quickhull.hpp"
#include "kernels/tolerances.hpp"
#include "viz/json_writer.hpp"

namespace gwsweep::viz {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A face while the slice is being cut: its corners in order around it, and its plane.
struct Polygon {
  std::vector<Vec3> corners;
  Vec3 normal;
  double offset;
};

// Sorts `points` (on the plane with unit normal n) counter-clockwise seen from the side n
// points to. They are the corners of a convex polygon, so the angle about their centroid orders
// them.
template <typename Point, typename Position>
void sort_around(std::vector<Point>& points, const Vec3& n, Position position) {
  Vec3 centroid = Vec3::Zero();
  for (const Point& p : points) centroid += position(p);
  centroid /= static_cast<double>(points.size());
  Vec3 u = n.unitOrthogonal();
  const Vec3 v = n.cross(u);
  std::sort(points.begin(), points.end(), [&](const Point& a, const Point& b) {
    const Vec3 da = position(a) - centroid;
    const Vec3 db = position(b) - centroid;
    return std::atan2(da.dot(v), da.dot(u)) < std::atan2(db.dot(v), db.dot(u));
  });
}

// Points closer than tol are one point (keeps the first).
void remove_near_duplicates(std::vector<Vec3>& points, double tol) {
  std::vector<Vec3> kept;
  for (const Vec3& p : points)
    if (std::none_of(kept.begin(), kept.end(),
                     [&](const Vec3& q) { return (p - q).norm() <= tol; }))
      kept.push_back(p);
  points.swap(kept);
}

// Cuts the polyhedron `faces` by the half-space n . x + d <= 0 (n unit): each face keeps its
// part inside (Sutherland-Hodgman), and the cut adds one face on the plane, through the points
// where edges cross it. Points within tol of the plane count as on it.
void clip(std::vector<Polygon>& faces, const Vec3& n, double d, double tol) {
  std::vector<Polygon> kept;
  std::vector<Vec3> cap;
  bool cut = false;
  for (const Polygon& face : faces) {
    const std::size_t k = face.corners.size();
    std::vector<double> dist(k);
    for (std::size_t i = 0; i < k; ++i) dist[i] = n.dot(face.corners[i]) + d;
    Polygon inside{{}, face.normal, face.offset};
    for (std::size_t i = 0; i < k; ++i) {
      const Vec3& a = face.corners[i];
      const Vec3& b = face.corners[(i + 1) % k];
      const double da = dist[i];
      const double db = dist[(i + 1) % k];
      if (da > tol) cut = true;
      if (da <= tol) inside.corners.push_back(a);
      if (std::abs(da) <= tol) cap.push_back(a);
      if ((da < -tol && db > tol) || (da > tol && db < -tol)) {
        const Vec3 x = a + (da / (da - db)) * (b - a);
        inside.corners.push_back(x);
        cap.push_back(x);
      }
    }
    if (inside.corners.size() >= 3) kept.push_back(std::move(inside));
  }
  if (!cut) return;  // the plane does not cut the polyhedron: nothing changes
  remove_near_duplicates(cap, tol);
  if (cap.size() >= 3) {
    sort_around(cap, n, [](const Vec3& p) { return p; });
    kept.push_back({std::move(cap), n, d});
  }
  faces.swap(kept);
}

// The six faces of the box [lo, hi], each with its corners in order.
std::vector<Polygon> box_faces(const Vec3& lo, const Vec3& hi) {
  std::vector<Polygon> faces;
  for (int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      Polygon face;
      face.normal = Vec3::Zero();
      face.normal[axis] = side == 0 ? -1.0 : 1.0;
      face.offset = side == 0 ? lo[axis] : -hi[axis];
      const double fixed = side == 0 ? lo[axis] : hi[axis];
      const double us[4] = {lo[a], hi[a], hi[a], lo[a]};
      const double vs[4] = {lo[b], lo[b], hi[b], hi[b]};
      for (int i = 0; i < 4; ++i) {
        Vec3 p;
        p[axis] = fixed;
        p[a] = us[i];
        p[b] = vs[i];
        face.corners.push_back(p);
      }
      faces.push_back(std::move(face));
    }
  }
  return faces;
}

// Index of p among `vertices` (within tol), appended when new.
int vertex_index(std::vector<Vec3>& vertices, const Vec3& p, double tol) {
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if ((vertices[i] - p).norm() <= tol) return static_cast<int>(i);
  vertices.push_back(p);
  return static_cast<int>(vertices.size()) - 1;
}

// The scene's vertices and faces from polygons with their corners in order.
void set_faces(GwsScene& scene, std::vector<Polygon>& polygons, double tol) {
  for (Polygon& polygon : polygons) {
    sort_around(polygon.corners, polygon.normal, [](const Vec3& p) { return p; });
    GwsFace face{{}, polygon.normal, polygon.offset};
    for (const Vec3& p : polygon.corners) {
      const int v = vertex_index(scene.vertices, p, tol);
      if (std::find(face.loop.begin(), face.loop.end(), v) == face.loop.end())
        face.loop.push_back(v);
    }
    if (face.loop.size() >= 3) scene.faces.push_back(std::move(face));
  }
}

// projection: the kernel's 3-D hull, its simplicial facets merged by plane.
void projection_faces(GwsScene& scene, const ConvexHull<3>& hull, std::span<const Vec3> points,
                      double scale) {
  const double tol = tol::kRelative * scale;
  std::vector<Polygon> polygons;
  for (int f = 0; f < hull.facet_count(); ++f) {
    const Vec3 n(hull.normal(0)[f], hull.normal(1)[f], hull.normal(2)[f]);
    const double d = hull.offsets()[f];
    auto same = std::find_if(polygons.begin(), polygons.end(), [&](const Polygon& p) {
      return (p.normal - n).norm() <= 1e-9 && std::abs(p.offset - d) <= tol;
    });
    if (same == polygons.end()) {
      polygons.push_back({{}, n, d});
      same = polygons.end() - 1;
    }
    for (int v : hull.facet_vertices(f)) same->corners.push_back(points[v]);
  }
  for (Polygon& p : polygons) remove_near_duplicates(p.corners, tol);
  set_faces(scene, polygons, tol);
}

// slice: the 6-D hull's facets as half-spaces of the free coordinates, cutting a box that holds
// every wrench's free coordinates (the slice lies inside it).
void slice_faces(GwsScene& scene, const ConvexHull<6>& hull, std::span<const Wrench> wrenches,
                 const Space& space) {
  Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
  for (const Wrench& w : wrenches)
    for (int j = 0; j < 3; ++j) {
      lo[j] = std::min(lo[j], w[space.free[j]]);
      hi[j] = std::max(hi[j], w[space.free[j]]);
    }
  const double size = std::max((hi - lo).maxCoeff(), tol::kMinScale);
  const double tol = tol::kRelative * size;
  std::vector<Polygon> faces =
      box_faces(lo - Vec3::Constant(0.1 * size), hi + Vec3::Constant(0.1 * size));
  std::array<int, 3> fixed{};
  for (int c = 0, j = 0; c < 6; ++c)
    if (std::find(space.free.begin(), space.free.end(), c) == space.free.end()) fixed[j++] = c;
  for (int f = 0; f < hull.facet_count() && !faces.empty(); ++f) {
    const Vec3 a(hull.normal(space.free[0])[f], hull.normal(space.free[1])[f],
                 hull.normal(space.free[2])[f]);
    double d = hull.offsets()[f];
    for (int j = 0; j < 3; ++j) d += hull.normal(fixed[j])[f] * space.fixed_values[j];
    const double len = a.norm();
    if (len < tol::kSliceNormal) {
      // A facet parallel to the slice: the whole slice is inside it, or nothing is.
      if (d > tol) faces.clear();
      continue;
    }
    clip(faces, a / len, d / len, tol);
  }
  set_faces(scene, faces, 10 * tol);
}

GwsAxis axis_of(int c, const TorqueFrame& frame) {
  GwsAxis axis;
  axis.name = coordinate_name(c);
  if (c < 3) {
    axis.label = axis.name + " (N)";
    axis.physical_unit = "N";
  } else {
    axis.label = axis.name + "/\u03c1 (N), \u03c1 = " + shortest_number(frame.torque_scale) + " mm";
    axis.to_physical = frame.torque_scale;
    axis.physical_unit = "N\u00b7mm";
  }
  return axis;
}

std::string model_text(const ContactModel& model) {
  switch (model.kind) {
    case ContactModelKind::frictionless:
      return "frictionless";
    case ContactModelKind::pcwf:
      return "pcwf, " + std::to_string(model.edges) + " edges";
    case ContactModelKind::sfc:
      return "sfc, torsion length " + shortest_number(model.torsion_length) + " mm";
  }
  return "";
}

}  // namespace

std::string coordinate_name(int c) {
  static const char* const kNames[] = {"fx", "fy", "fz", "tx", "ty", "tz"};
  return kNames[c];
}

GwsScene make_gws_scene(const std::string& grasp, std::span<const Contact> contacts,
                        const GraspEvalOptions& options,
                        std::span<const Disturbance> disturbances) {
  if (options.space.kind == SpaceKind::full6d)
    throw std::invalid_argument(
        "the 6d space cannot be drawn: a picture shows a 3-D space, slice or projection");
  GwsScene scene;
  scene.grasp = grasp;
  scene.space = options.space.kind == SpaceKind::slice ? "slice" : "projection";
  scene.frame = options.frame;
  scene.model = model_text(options.model);
  scene.contacts.assign(contacts.begin(), contacts.end());
  const Space& space = options.space;
  for (int j = 0; j < 3; ++j) scene.axes[j] = axis_of(space.free[j], options.frame);
  for (int c = 0, j = 0; c < 6; ++c)
    if (std::find(space.free.begin(), space.free.end(), c) == space.free.end()) {
      scene.fixed_names[j] = coordinate_name(c);
      scene.slice_at[j] = space.fixed_values[j];
      ++j;
    }

  // The wrenches and the metrics exactly as GraspEvaluator computes them.
  const int per_contact = wrenches_per_contact(options.model);
  std::vector<Wrench> wrenches(contacts.size() * per_contact);
  for (std::size_t i = 0; i < contacts.size(); ++i)
    contact_wrenches(contacts[i], options.model, options.frame,
                     std::span<Wrench>(wrenches).subspan(i * per_contact, per_contact));
  std::vector<Wrench> loads;
  for (const Disturbance& d : disturbances)
    loads.push_back(to_wrench(d.force, d.torque, options.frame));
  std::vector<double> q_w(loads.size());
  QualityWorkspace workspace;
  QualityOptions quality = options.quality;
  quality.count_facets = true;  // the whole hull: every face is drawn
  scene.quality = evaluate_quality(wrenches, loads, space, workspace, q_w, quality);

  std::vector<Vec3> projected(wrenches.size());
  double scale = tol::kMinScale;
  for (std::size_t i = 0; i < wrenches.size(); ++i) {
    projected[i] =
        Vec3(wrenches[i][space.free[0]], wrenches[i][space.free[1]], wrenches[i][space.free[2]]);
    scale = std::max(scale, wrenches[i].norm());
  }
  if (!scene.quality.full_dimensional) {
    scene.hull_note = wrenches.empty() ? "no contacts: the grasp has no wrenches"
                                       : "the wrenches span fewer than " +
                                             std::string(scene.space == "slice" ? "6" : "3") +
                                             " dimensions: the hull is flat";
  } else if (space.kind == SpaceKind::projection) {
    projection_faces(scene, projection_hull(workspace), projected, scale);
  } else {
    slice_faces(scene, wrench_hull_6d(workspace), wrenches, space);
    if (scene.faces.empty()) scene.hull_note = "the slice misses the hull: it is empty";
  }

  const double tol = 10 * tol::kRelative * scale;
  for (std::size_t k = 0; k < loads.size(); ++k) {
    GwsDisturbance mark;
    mark.name = disturbances[k].name.empty() ? std::to_string(k) : disturbances[k].name;
    const Wrench b = -loads[k];
    mark.balancing = Vec3(b[space.free[0]], b[space.free[1]], b[space.free[2]]);
    mark.q_w = q_w[k];
    if (std::isfinite(q_w[k]) && q_w[k] > 0) mark.exit = mark.balancing / q_w[k];
    if (space.kind == SpaceKind::slice)
      for (int j = 0, c = 0; c < 6; ++c)
        if (std::find(space.free.begin(), space.free.end(), c) == space.free.end())
          if (std::abs(b[c] - space.fixed_values[j++]) > tol) mark.off_slice = true;
    mark.inside = !mark.off_slice && !scene.faces.empty() &&
                  std::all_of(scene.faces.begin(), scene.faces.end(), [&](const GwsFace& f) {
                    return f.normal.dot(mark.balancing) + f.offset <= tol;
                  });
    scene.disturbances.push_back(std::move(mark));
  }
  return scene;
}

std::vector<std::array<int, 3>> scene_triangles(const GwsScene& scene) {
  std::vector<std::array<int, 3>> out;
  for (const GwsFace& f : scene.faces)
    for (std::size_t i = 1; i + 1 < f.loop.size(); ++i)
      out.push_back({f.loop[0], f.loop[i], f.loop[i + 1]});
  return out;
}

double scene_extent(const GwsScene& scene) {
  double extent = scene.quality.q_eps;
  for (const Vec3& v : scene.vertices) extent = std::max(extent, v.cwiseAbs().maxCoeff());
  for (const GwsDisturbance& d : scene.disturbances) {
    extent = std::max(extent, d.balancing.cwiseAbs().maxCoeff());
    if (d.exit) extent = std::max(extent, d.exit->cwiseAbs().maxCoeff());
  }
  return extent;
}

}  // namespace gwsweep::viz
