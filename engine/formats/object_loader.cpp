#include "engine/formats/object_loader.hpp"

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "engine/formats/disturbance_set_toml.hpp"
#include "engine/formats/disturbance_toml.hpp"
#include "engine/formats/input_error.hpp"
#include "engine/formats/input_file.hpp"
#include "engine/formats/input_limits.hpp"
#include "engine/geometry/mesh_mass_properties.hpp"
#include "engine/formats/toml_fields.hpp"

namespace gwsweep {

namespace {

// A closed mesh whose |volume| is below this fraction of its bounding-box volume is flat or
// degenerate: it has no meaningful centroid nor orientation.
constexpr double kMinRelativeMeshVolume = 1e-12;

// The surface part of the file, before the object's mass properties are known.
struct LoadedSurface {
  std::optional<GraspableSurface> surface;
  std::filesystem::path mesh_path;
  std::optional<Vec3> computed_center_of_mass;  // sphere centre, or closed-mesh centroid
  std::string why_no_center_of_mass;            // set when it could not be computed
  long line = 0;                                // where the reason applies
};

double bounding_box_volume(const TriangleMesh& mesh) {
  Vec3 lo = mesh.vertices.front(), hi = mesh.vertices.front();
  for (const Vec3& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Vec3 size = hi - lo;
  return size.x() * size.y() * size.z();
}

LoadedSurface read_sphere(const TomlFields& f, const toml::table& t) {
  f.reject_unknown_keys(t, "surface", {"type", "center", "radius"});
  SphereSurface sphere;
  sphere.center = f.as_vec3(f.required(t, "surface", "center"), "surface.center");
  sphere.radius = f.as_in_range(f.required(t, "surface", "radius"), "surface.radius",
                                input_limits::kMinLengthMm, input_limits::kMaxLengthMm);
  LoadedSurface out;
  out.surface.emplace(sphere);
  out.computed_center_of_mass = sphere.center;
  return out;
}

LoadedSurface read_mesh(const TomlFields& f, const toml::table& t) {
  f.reject_unknown_keys(t, "surface", {"type", "path", "scale"});
  const toml::node& path_node = f.required(t, "surface", "path");
  const std::string relative = f.as_string(path_node, "surface.path");
  if (relative.empty()) f.fail(path_node, "surface.path", "must not be empty");
  double scale = 1.0;
  if (const toml::node* s = t.get("scale"))
    scale = f.as_in_range(*s, "surface.scale", input_limits::kMinMeshScale,
                          input_limits::kMaxMeshScale);

  LoadedSurface out;
  out.line = static_cast<long>(path_node.source().begin.line);
  out.mesh_path = f.file().parent_path() / relative;
  TriangleMesh mesh;
  try {
    mesh = load_obj_mesh(out.mesh_path, scale);
  } catch (const InputError& e) {
    f.fail(path_node, "surface.path", e.what());
  }

  // Face normals need consistent winding, always. Outward orientation and the centroid need a
  // closed surface too; an open one is kept as the file winds it.
  if (const auto defect = orientation_defect(mesh))
    f.fail(path_node, "surface.path",
           "mesh '" + out.mesh_path.string() + "' is not consistently oriented (" + *defect +
               "), so its face normals would not all point the same way: fix the mesh");
  if (const auto defect = closure_defect(mesh)) {
    out.why_no_center_of_mass =
        "mesh '" + out.mesh_path.string() + "' is not closed (" + *defect +
        "), so its centre of mass cannot be computed: " + "close the mesh or give center_of_mass";
  } else {
    const MeshMassProperties props = orient_outward(mesh);
    if (props.volume <= kMinRelativeMeshVolume * bounding_box_volume(mesh))
      out.why_no_center_of_mass = "mesh '" + out.mesh_path.string() +
                                  "' encloses no volume, so its centre of mass cannot be "
                                  "computed: give center_of_mass";
    else
      out.computed_center_of_mass = props.centroid;
  }

  try {
    out.surface.emplace(std::make_shared<const EmbreeMeshScene>(std::move(mesh)));
  } catch (const std::invalid_argument& e) {
    f.fail(path_node, "surface.path", "mesh '" + out.mesh_path.string() + "': " + e.what());
  }
  return out;
}

LoadedSurface read_surface(const TomlFields& f, const toml::table& root) {
  const toml::table& t = f.as_table(f.required(root, "", "surface"), "surface");
  const toml::node& type_node = f.required(t, "surface", "type");
  const std::string type = f.as_string(type_node, "surface.type");
  if (type == "sphere") return read_sphere(f, t);
  if (type == "mesh") return read_mesh(f, t);
  f.fail(type_node, "surface.type", "must be \"sphere\" or \"mesh\", got \"" + type + "\"");
}

std::vector<NamedSite> read_sites(const TomlFields& f, const toml::table& root) {
  std::vector<NamedSite> sites;
  const toml::node* node = root.get("sites");
  if (!node) return sites;
  const toml::table& t = f.as_table(*node, "sites");
  for (const auto& [key, value] : TomlFields::in_file_order(t))
    sites.push_back({std::string(key->str()), f.as_vec3(*value, join_key("sites", key->str()))});
  return sites;
}

std::vector<DisturbanceSpec> read_disturbances(const TomlFields& f, const toml::table& root,
                                               const std::vector<NamedSite>& sites) {
  std::vector<DisturbanceSpec> out;
  const toml::node* node = root.get("disturbances");
  if (!node) return out;
  const toml::table& all = f.as_table(*node, "disturbances");
  for (const auto& [key, value] : TomlFields::in_file_order(all)) {
    const std::string path = join_key("disturbances", key->str());
    DisturbanceSpec spec = read_disturbance_table(f, *value, path, std::string(key->str()), sites);
    out.push_back(std::move(spec));
  }
  return out;
}

std::vector<DisturbanceSetSpec> read_disturbance_sets(const TomlFields& f, const toml::table& root,
                                                      const std::vector<NamedSite>& sites) {
  std::vector<DisturbanceSetSpec> out;
  const toml::node* node = root.get("disturbance_sets");
  if (!node) return out;
  const toml::table& all = f.as_table(*node, "disturbance_sets");
  for (const auto& [key, value] : TomlFields::in_file_order(all)) {
    const std::string path = join_key("disturbance_sets", key->str());
    out.push_back(read_disturbance_set_table(f, *value, path, std::string(key->str()), sites));
  }
  return out;
}

Gravity read_gravity(const TomlFields& f, const toml::table& root) {
  Gravity gravity;
  if (const toml::node* d = root.get("gravity")) {
    const Vec3 v = f.as_vec3(*d, "gravity");
    if (!(v.norm() > 0.0)) f.fail(*d, "gravity", "direction must not be the zero vector");
    gravity.direction = v.normalized();
  }
  if (const toml::node* g = root.get("g")) {
    gravity.g = f.as_in_range(*g, "g", 0.0, input_limits::kMaxGravity);
    if (!(gravity.g > 0.0)) f.fail(*g, "g", "must be > 0");
  }
  return gravity;
}

}  // namespace

ObjectSpec load_object_spec(const std::filesystem::path& toml_path) {
  const TomlFields f(toml_path);
  std::string text = read_input_text(toml_path, "object file");
  const toml::table root = parse_toml_text(text, toml_path);
  f.reject_unknown_keys(root, "",
                        {"name", "mass_g", "center_of_mass", "torque_reference", "torque_scale",
                         "gravity", "g", "surface", "sites", "disturbances", "disturbance_sets"});

  std::string name;
  if (const toml::node* n = root.get("name")) name = f.as_string(*n, "name");
  const double mass_g =
      f.as_in_range(f.required(root, "", "mass_g"), "mass_g", 0.0, input_limits::kMaxMassG);
  const Gravity gravity = read_gravity(f, root);
  LoadedSurface loaded = read_surface(f, root);

  // Centre of mass: given, or from the surface (sphere centre, closed-mesh centroid).
  Vec3 com;
  if (const toml::node* c = root.get("center_of_mass"))
    com = f.as_vec3(*c, "center_of_mass");
  else if (loaded.computed_center_of_mass)
    com = *loaded.computed_center_of_mass;
  else
    f.fail_at_line(loaded.line, "surface.path", loaded.why_no_center_of_mass);

  // Torque frame: defaults as GraspIt (docs/semantics.md section 1).
  TorqueFrame frame;
  frame.reference = com;
  if (const toml::node* r = root.get("torque_reference"))
    frame.reference = f.as_vec3(*r, "torque_reference");
  if (const toml::node* s = root.get("torque_scale")) {
    frame.torque_scale =
        f.as_in_range(*s, "torque_scale", input_limits::kMinLengthMm, input_limits::kMaxLengthMm);
  } else {
    frame.torque_scale = loaded.surface->max_distance_from(frame.reference);
    if (!(frame.torque_scale >= input_limits::kMinLengthMm))
      f.fail_at_line(0, "torque_scale",
                     "default (largest distance from the reference to the surface) is below "
                     "1e-06 mm: give torque_scale");
  }

  std::vector<NamedSite> sites = read_sites(f, root);
  std::vector<DisturbanceSpec> disturbances = read_disturbances(f, root, sites);

  std::vector<DisturbanceSetSpec> sets = read_disturbance_sets(f, root, sites);

  return ObjectSpec{toml_path,
                    std::move(name),
                    std::move(*loaded.surface),
                    loaded.mesh_path,
                    mass_g,
                    com,
                    frame,
                    gravity,
                    std::move(sites),
                    std::move(disturbances),
                    std::move(text),
                    std::move(sets)};
}

}  // namespace gwsweep
