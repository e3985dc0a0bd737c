#include "jobs/model_toml.hpp"

#include <string>
#include <vector>

#include "engine/formats/input_error.hpp"
#include "engine/formats/input_limits.hpp"

namespace gwsweep {
namespace {

int edges_in_range(const TomlFields& f, const toml::node& node) {
  const auto* i = node.as_integer();
  if (!i) f.fail(node, "contact.edges", "must be an integer");
  if (i->get() < 3 || i->get() > kMaxFrictionEdges) {
    f.fail(node, "contact.edges",
           "must be in [3, " + std::to_string(kMaxFrictionEdges) + "], got " +
               std::to_string(i->get()));
  }
  return static_cast<int>(i->get());
}

int coordinate_index(const TomlFields& f, const toml::node& node, const std::string& path) {
  static constexpr const char* kNames[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};
  const std::string name = f.as_string(node, path);
  for (int k = 0; k < 6; ++k) {
    if (name == kNames[k]) return k;
  }
  f.fail(node, path,
         "unknown coordinate " + quoted_for_message(name) + " (expected fx, fy, fz, tx, ty or tz)");
}

}  // namespace

ContactModel read_contact_section(const TomlFields& f, const toml::table& root,
                                  std::initializer_list<std::string_view> extra_keys) {
  ContactModel model;
  const toml::node* node = root.get("contact");
  if (!node) return model;
  const toml::table& t = f.as_table(*node, "contact");
  std::vector<std::string_view> allowed = {"model", "edges", "torsion_length", "patch_radius",
                                           "sampling"};
  allowed.insert(allowed.end(), extra_keys.begin(), extra_keys.end());
  f.reject_unknown_keys(t, "contact", allowed);
  std::string kind = "pcwf";
  if (const toml::node* m = t.get("model")) kind = f.as_string(*m, "contact.model");
  if (const std::optional<ContactModelKind> named = contact_model_kind_named(kind)) {
    model.kind = *named;
  } else {
    f.fail(*t.get("model"), "contact.model",
           "unknown model " + quoted_for_message(kind) + " (expected frictionless, pcwf or sfc)");
  }
  const auto only_for = [&](std::string_view key, ContactModelKind k, const char* name) {
    const toml::node* n = t.get(key);
    if (n && model.kind != k) {
      f.fail(*n, join_key("contact", key), std::string("applies only to model ") + name);
    }
    return n;
  };
  if (const toml::node* n = only_for("edges", ContactModelKind::pcwf, "pcwf")) {
    model.edges = static_cast<int>(edges_in_range(f, *n));
  }
  const toml::node* e = only_for("torsion_length", ContactModelKind::sfc, "sfc");
  const toml::node* a = only_for("patch_radius", ContactModelKind::sfc, "sfc");
  if (e && a) f.fail(*a, "contact.patch_radius", "give torsion_length or patch_radius, not both");
  if (e)
    model.torsion_length =
        f.as_in_range(*e, "contact.torsion_length", 0.0, input_limits::kMaxTorsionLengthMm);
  if (a)
    model.torsion_length =
        8.0 * f.as_in_range(*a, "contact.patch_radius", 0.0, input_limits::kMaxTorsionLengthMm) /
        15.0;
  if (const toml::node* s = only_for("sampling", ContactModelKind::sfc, "sfc")) {
    const std::string sampling = f.as_string(*s, "contact.sampling");
    if (const std::optional<SfcSampling> named = sfc_sampling_named(sampling)) {
      model.sampling = *named;
    } else {
      f.fail(*s, "contact.sampling", "must be \"parametric\" or \"graspit\"");
    }
  }
  return model;
}

Space read_space_section(const TomlFields& f, const toml::table& root) {
  Space space;
  const toml::node* node = root.get("space");
  if (!node) return space;
  const toml::table& t = f.as_table(*node, "space");
  f.reject_unknown_keys(t, "space", {"kind", "free", "fixed_values"});
  if (const toml::node* k = t.get("kind")) {
    const std::string kind = f.as_string(*k, "space.kind");
    if (kind == "6d") {
      space.kind = SpaceKind::full6d;
    } else if (kind == "slice") {
      space.kind = SpaceKind::slice;
    } else if (kind == "projection") {
      space.kind = SpaceKind::projection;
    } else {
      f.fail(*k, "space.kind", "must be \"6d\", \"slice\" or \"projection\"");
    }
  }
  if (const toml::node* n = t.get("free")) {
    if (space.kind == SpaceKind::full6d)
      f.fail(*n, "space.free", "applies only to slice or projection");
    const toml::array& a = f.as_array(*n, "space.free");
    if (a.size() != 3) f.fail(*n, "space.free", "must list 3 coordinates");
    for (std::size_t i = 0; i < 3; ++i) {
      space.free[i] = coordinate_index(f, a[i], "space.free[" + std::to_string(i) + "]");
    }
    if (!(space.free[0] < space.free[1] && space.free[1] < space.free[2])) {
      f.fail(*n, "space.free", "must list 3 distinct coordinates in the order fx fy fz tx ty tz");
    }
  }
  if (const toml::node* n = t.get("fixed_values")) {
    if (space.kind != SpaceKind::slice) f.fail(*n, "space.fixed_values", "applies only to slice");
    const Vec3 v = f.as_vec3(*n, "space.fixed_values", input_limits::kMaxWrenchComponent);
    space.fixed_values = {v[0], v[1], v[2]};
  }
  return space;
}

// [output] facet_count = true: whether n_facets is computed (-1 in every row when false).

const DisturbanceSpec& object_disturbance(const TomlFields& f, const toml::node& node,
                                          const std::string& path, const ObjectSpec& object) {
  const std::string name = f.as_string(node, path);
  for (const DisturbanceSpec& d : object.disturbances) {
    if (d.name == name) return d;
  }
  std::string known;
  for (const DisturbanceSpec& d : object.disturbances)
    known += (known.empty() ? "" : ", ") + d.name;
  f.fail(node, path,
         "no disturbance " + quoted_for_message(name) + " in " + object.source.string() +
             " (it has: " + (known.empty() ? "none" : known) + ")");
}

}  // namespace gwsweep
