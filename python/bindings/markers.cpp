// gwsweep.load_object (an object file's frame, masses and named disturbances) and
// gwsweep.project_markers (markers onto its surface), with the engine's object loader and
// projection, the ones `gwsweep eval --object ... --markers ...` uses.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "bindings/array_args.hpp"
#include "bindings/bindings.hpp"
#include "engine/evaluation/mass_disturbances.hpp"
#include "engine/formats/input_limits.hpp"
#include "engine/formats/object_loader.hpp"

namespace py = pybind11;

namespace gwsweep::python {
namespace {

py::array_t<double> vec3_array(const Vec3& v) {
  py::array_t<double> a(3);
  for (int i = 0; i < 3; ++i) a.mutable_at(i) = v[i];
  return a;
}

std::string path_arg(py::handle value, const std::string& name) {
  const py::module_ os = py::module_::import("os");
  if (!py::isinstance<py::str>(value) && !py::hasattr(value, "__fspath__"))
    throw py::type_error(name + ": expected a path (str or os.PathLike)");
  return os.attr("fsdecode")(value).cast<std::string>();
}

py::dict load_object(py::handle path) {
  const ObjectSpec object = load_object_spec(path_arg(path, "path"));
  py::dict out;
  out["name"] = object.name;
  out["surface"] = object.surface.kind() == SurfaceKind::sphere ? "sphere" : "mesh";
  out["mass_g"] = object.mass_g;
  out["center_of_mass"] = vec3_array(object.center_of_mass);
  out["torque_reference"] = vec3_array(object.torque_frame.reference);
  out["torque_scale"] = object.torque_frame.torque_scale;
  py::dict sites;
  for (const NamedSite& site : object.sites) sites[py::str(site.name)] = vec3_array(site.position);
  out["sites"] = sites;
  // Each set as eval takes it: force (N) and torque (N*mm) about the torque reference, the
  // object's weight included where the set says so.
  py::dict disturbances;
  for (const DisturbanceSpec& spec : object.disturbances) {
    const Disturbance d = disturbance_from_spec(spec, object);
    py::array_t<double> w(6);
    for (int i = 0; i < 3; ++i) {
      w.mutable_at(i) = d.force[i];
      w.mutable_at(3 + i) = d.torque[i];
    }
    disturbances[py::str(spec.name)] = w;
  }
  out["disturbances"] = disturbances;
  return out;
}

py::dict project(py::handle path, py::handle markers_arg) {
  const auto markers = numeric_array(markers_arg, "markers");
  const auto shape = shape_of(markers);
  if (markers.ndim() < 1 || shape.back() != 3)
    throw py::value_error("markers: expected shape (..., 3) (marker positions in mm), got " +
                          shape_text(shape));
  require_finite_within(markers, "markers", input_limits::kMaxCoordinateMm, "mm");
  const ObjectSpec object = load_object_spec(path_arg(path, "object_file"));

  const std::vector<std::size_t> point_shape(shape.begin(), shape.end() - 1);
  py::array_t<double> points(shape), normals(shape), distance(point_shape);
  const auto count = static_cast<std::size_t>(distance.size());
  const double* m = markers.data();
  double* p = points.mutable_data();
  double* n = normals.mutable_data();
  double* d = distance.mutable_data();
  for (std::size_t i = 0; i < count; ++i) {
    const auto hit = object.surface.project(Vec3(m[3 * i], m[3 * i + 1], m[3 * i + 2]));
    if (!hit)
      throw py::value_error(element_name("markers", i, point_shape) +
                            ": the marker is at the sphere centre: it has no projection");
    for (int c = 0; c < 3; ++c) {
      p[3 * i + c] = hit->point[c];
      n[3 * i + c] = hit->inward_normal[c];
    }
    d[i] = hit->distance;
  }
  py::dict out;
  out["points"] = points;
  out["normals"] = normals;
  out["marker_distance"] = distance;
  return out;
}

}  // namespace

void bind_markers(py::module_& m) {
  m.def("load_object", &load_object, py::arg("path"),
        R"(Reads an object file (TOML, docs/objects-and-markers.md) as `gwsweep eval --object` does.

Returns a dict: name, surface ('sphere' or 'mesh'), mass_g, center_of_mass (3,),
torque_reference (3,) and torque_scale (the torque frame c, rho in mm), sites (name -> (3,)),
disturbances (name -> (6,) array: force in N and torque in N*mm about torque_reference, the
object's weight included where the set asks for it): pass them to evaluate() with
torque_scale=..., ref=... to get eval's q_w_NAME columns. Raises gwsweep.InputError with the
CLI's message for a bad file.)");
  m.def("project_markers", &project, py::arg("object_file"), py::arg("markers"),
        R"(Projects markers onto an object's surface, as `gwsweep eval --markers` does.

object_file: the object TOML; markers: array of shape (..., 3), marker positions in mm in the
object frame. Returns a dict: points and normals (the shape of markers: the surface points
nearest to the markers and the unit inward normals there) and marker_distance (shape
markers.shape[:-1], mm). Evaluate them with evaluate(points, normals, normalize=False, ...) to
get `eval --markers`'s numbers bit for bit. Raises gwsweep.InputError for a bad object file and
ValueError naming the marker for one at a sphere's centre.)");
}

}  // namespace gwsweep::python
