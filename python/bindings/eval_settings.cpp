#include "bindings/eval_settings.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "bindings/array_args.hpp"
#include "engine/formats/disturbance_set_toml.hpp"
#include "engine/formats/input_limits.hpp"

namespace py = pybind11;

namespace gwsweep::python {
namespace {

constexpr std::array<const char*, kWrenchDim> kCoordinateNames = {"fx", "fy", "fz",
                                                                  "tx", "ty", "tz"};

bool given(const py::object& value) { return !value.is_none(); }

ContactModel contact_model(const EvalKeywords& k) {
  ContactModel model;
  if (given(k.model))
    model.kind = *contact_model_kind_named(choice_arg(
        k.model, "model",
        std::vector<std::string>(kContactModelNames.begin(), kContactModelNames.end())));
  if (given(k.edges) && model.kind != ContactModelKind::pcwf)
    throw py::value_error("edges applies only to model='pcwf'");
  if (given(k.torsion_length) && model.kind != ContactModelKind::sfc)
    throw py::value_error("torsion_length applies only to model='sfc'");
  if (given(k.sampling) && model.kind != ContactModelKind::sfc)
    throw py::value_error("sampling applies only to model='sfc'");
  if (given(k.edges)) model.edges = integer_arg(k.edges, "edges", 3, kMaxFrictionEdges);
  if (given(k.torsion_length))
    model.torsion_length =
        number_arg(k.torsion_length, "torsion_length", 0.0, input_limits::kMaxTorsionLengthMm);
  if (given(k.sampling))
    model.sampling = *sfc_sampling_named(choice_arg(
        k.sampling, "sampling",
        std::vector<std::string>(kSfcSamplingNames.begin(), kSfcSamplingNames.end())));
  return model;
}

TorqueFrame torque_frame(const EvalKeywords& k) {
  // Required, as --torque-scale is: rho scales every torque coordinate, so a guess would silently
  // change Q_eps.
  if (!given(k.torque_scale))
    throw py::type_error(
        "torque_scale is required: the torque scale rho (mm) that divides torques into wrench "
        "coordinates, e.g. the object's largest radius about ref (40 for a sphere of radius 40 mm "
        "about its centre; load_object(path)['torque_scale'] for an object file)");
  TorqueFrame frame;
  frame.torque_scale = number_arg(k.torque_scale, "torque_scale", input_limits::kMinLengthMm,
                                  input_limits::kMaxLengthMm);
  if (given(k.ref)) frame.reference = triple_arg(k.ref, "ref", input_limits::kMaxCoordinateMm);
  return frame;
}

// `free`: "fz,tx,ty" (as on the command line) or a sequence of three names; any order, sorted.
std::array<int, 3> free_coordinates(const py::object& value) {
  std::vector<std::string> names;
  if (py::isinstance<py::str>(value)) {
    std::string text = value.cast<std::string>();
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t comma = std::min(text.find(',', start), text.size());
      names.push_back(text.substr(start, comma - start));
      start = comma + 1;
    }
  } else {
    for (py::handle item : value) {
      if (!py::isinstance<py::str>(item))
        throw py::type_error("free: expected coordinate names among fx fy fz tx ty tz");
      names.push_back(item.cast<std::string>());
    }
  }
  if (names.size() != 3)
    throw py::value_error("free: expected three coordinate names among fx fy fz tx ty tz, got " +
                          std::to_string(names.size()));
  std::array<int, 3> free{};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto* found = std::find(kCoordinateNames.begin(), kCoordinateNames.end(), names[i]);
    if (found == kCoordinateNames.end())
      throw py::value_error("free: '" + names[i] + "' is not one of fx fy fz tx ty tz");
    free[i] = static_cast<int>(found - kCoordinateNames.begin());
  }
  std::sort(free.begin(), free.end());
  if (free[0] == free[1] || free[1] == free[2])
    throw py::value_error("free: the three coordinates must differ");
  return free;
}

Space metric_space(const EvalKeywords& k) {
  Space space;
  const std::string kind =
      given(k.space) ? choice_arg(k.space, "space", {"6d", "slice", "projection"}) : "6d";
  if (kind == "slice") space.kind = SpaceKind::slice;
  if (kind == "projection") space.kind = SpaceKind::projection;
  if (given(k.free) && space.kind == SpaceKind::full6d)
    throw py::value_error("free applies only to space='slice' or 'projection'");
  if (given(k.slice_at) && space.kind != SpaceKind::slice)
    throw py::value_error("slice_at applies only to space='slice'");
  if (given(k.free)) space.free = free_coordinates(k.free);
  if (given(k.slice_at)) {
    const Vec3 v = triple_arg(k.slice_at, "slice_at", input_limits::kMaxWrenchComponent);
    space.fixed_values = {v.x(), v.y(), v.z()};
  }
  return space;
}

// (k, 6) or (6,): force (N) and torque (N*mm about ref) acting on the object, one per Q_w column,
// named by position as eval names numeric disturbances.
std::vector<Disturbance> disturbance_list(const py::object& value) {
  std::vector<Disturbance> out;
  if (!given(value)) return out;
  const auto a = numeric_array(value, "disturbances");
  const bool one = a.ndim() == 1 && a.shape(0) == 6;
  if (!one && !(a.ndim() == 2 && a.shape(1) == 6))
    throw py::value_error(
        "disturbances: expected shape (k, 6) (fx, fy, fz in N, tx, ty, tz in N*mm), got " +
        shape_text(shape_of(a)));
  require_finite_within(a, "disturbances", input_limits::kMaxWrenchComponent, "");
  const double* v = a.data();
  const std::size_t k = one ? 1 : static_cast<std::size_t>(a.shape(0));
  for (std::size_t i = 0; i < k; ++i, v += 6)
    out.push_back(Disturbance{std::to_string(i), Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5])});
  return out;
}

// disturbance_sets: {NAME: wrenches} or {NAME: (KIND, wrenches)}, wrenches of shape (n, 6) (or
// (6,) for one), KIND 'list' or 'polytope'. The checks are eval --disturbance-set's: a non-empty
// set of at most kMaxDisturbanceSetMembers finite wrenches within the CLI's range. (Weights over
// an object's sites, eval's combinations:, need an object, which evaluate() does not take.)
std::vector<DisturbanceSet> disturbance_sets(const py::object& value) {
  std::vector<DisturbanceSet> out;
  if (!given(value)) return out;
  if (!py::isinstance<py::dict>(value))
    throw py::type_error("disturbance_sets: expected a dict {name: wrenches or (kind, wrenches)}");
  for (const auto& [key, item] : value.cast<py::dict>()) {
    if (!py::isinstance<py::str>(key))
      throw py::type_error("disturbance_sets: the names must be strings");
    const std::string name = key.cast<std::string>();
    const std::string where = "disturbance_sets['" + name + "']";
    if (name.empty()) throw py::value_error("disturbance_sets: a name is empty");
    for (const char c : name)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f || c == ',' || c == '"')
        throw py::value_error(where + ": a name may not hold control characters, commas or quotes "
                              "(it becomes part of column names)");
    DisturbanceSetSpec spec;
    spec.name = name;
    py::object wrenches = py::reinterpret_borrow<py::object>(item);
    if (py::isinstance<py::tuple>(item)) {
      const py::tuple t = item.cast<py::tuple>();
      if (t.size() != 2)
        throw py::value_error(where + ": expected (kind, wrenches), a tuple of 2, got " +
                              std::to_string(t.size()) + " items");
      const std::string kind = choice_arg(t[0], where + " kind", {"list", "polytope"});
      spec.kind = kind == "polytope" ? DisturbanceSetKind::polytope : DisturbanceSetKind::list;
      wrenches = py::reinterpret_borrow<py::object>(t[1]);
    }
    const auto a = numeric_array(wrenches, where);
    const bool one = a.ndim() == 1 && a.shape(0) == 6;
    if (!one && !(a.ndim() == 2 && a.shape(1) == 6))
      throw py::value_error(where + ": expected shape (n, 6) (fx, fy, fz in N, tx, ty, tz in N*mm), got " +
                            shape_text(shape_of(a)));
    const std::size_t n = one ? 1 : static_cast<std::size_t>(a.shape(0));
    if (n == 0) throw py::value_error(where + ": the set is empty");
    if (n > kMaxDisturbanceSetMembers)
      throw py::value_error(where + ": " + std::to_string(n) + " members, more than " +
                            std::to_string(kMaxDisturbanceSetMembers) + " (the most a set may have)");
    require_finite_within(a, where, input_limits::kMaxWrenchComponent, "");
    const double* v = a.data();
    for (std::size_t i = 0; i < n; ++i, v += 6)
      spec.wrenches.push_back({v[0], v[1], v[2], v[3], v[4], v[5]});
    out.push_back(wrench_disturbance_set(spec));
  }
  return out;
}

}  // namespace

EvalSettings eval_settings(const EvalKeywords& k) {
  EvalSettings settings;
  settings.options.model = contact_model(k);
  settings.options.frame = torque_frame(k);
  settings.options.space = metric_space(k);
  if (given(k.count_facets)) {
    if (!py::isinstance<py::bool_>(k.count_facets))
      throw py::type_error("count_facets: expected True or False");
    settings.options.quality.count_facets = k.count_facets.cast<bool>();
  }
  if (given(k.norm) && choice_arg(k.norm, "norm", {"l1", "linf"}) == "linf") {
    // As eval: linf counts no facets, so asking it not to count them is a contradiction.
    if (given(k.count_facets))
      throw py::value_error("count_facets applies only to norm='l1' (linf counts no facets)");
    settings.options.norm = GwsNorm::linf;
  }
  settings.disturbances = disturbance_list(k.disturbances);
  settings.sets = disturbance_sets(k.disturbance_sets);
  return settings;
}

}  // namespace gwsweep::python
