#include "engine/formats/disturbance_toml.hpp"

namespace gwsweep {
namespace {

std::string known_site_names(const std::vector<NamedSite>& sites) {
  std::string known;
  for (const NamedSite& s : sites) known += (known.empty() ? "" : ", ") + s.name;
  return known.empty() ? std::string("no [sites] defined") : known;
}

PointMass read_mass(const TomlFields& f, const toml::node& node, const std::string& path,
                    const std::vector<NamedSite>& sites) {
  const toml::table& t = f.as_table(node, path);
  f.reject_unknown_keys(t, path, {"site", "position", "mass_g"});
  PointMass mass;
  mass.mass_g = f.as_in_range(f.required(t, path, "mass_g"), join_key(path, "mass_g"), 0.0,
                              input_limits::kMaxMassG);
  if (!(mass.mass_g > 0.0)) f.fail(*t.get("mass_g"), join_key(path, "mass_g"), "must be > 0");
  const toml::node* site = t.get("site");
  const toml::node* position = t.get("position");
  if ((site != nullptr) == (position != nullptr))
    f.fail(t, path, "needs exactly one of 'site' or 'position'");
  if (position) {
    mass.position = f.as_vec3(*position, join_key(path, "position"));
    return mass;
  }
  mass.site = f.as_string(*site, join_key(path, "site"));
  for (const NamedSite& s : sites)
    if (s.name == mass.site) {
      mass.position = s.position;
      return mass;
    }
  f.fail(*site, join_key(path, "site"),
         "unknown site '" + mass.site + "' (known: " + known_site_names(sites) + ")");
}

}  // namespace

DisturbanceSpec read_disturbance_table(const TomlFields& f, const toml::node& node,
                                       const std::string& path, std::string name,
                                       const std::vector<NamedSite>& sites) {
  const toml::table& t = f.as_table(node, path);
  f.reject_unknown_keys(t, path, {"masses", "include_object_weight", "description"});
  DisturbanceSpec spec;
  spec.name = std::move(name);
  if (const toml::node* d = t.get("description"))
    spec.description = f.as_string(*d, join_key(path, "description"));
  if (const toml::node* w = t.get("include_object_weight"))
    spec.include_object_weight = f.as_bool(*w, join_key(path, "include_object_weight"));
  const std::string masses_path = join_key(path, "masses");
  const toml::array& masses = f.as_array(f.required(t, path, "masses"), masses_path);
  for (std::size_t i = 0; i < masses.size(); ++i)
    spec.masses.push_back(
        read_mass(f, masses[i], masses_path + "[" + std::to_string(i) + "]", sites));
  // An empty set would silently be the zero disturbance: almost surely a mistake.
  if (spec.masses.empty() && !spec.include_object_weight)
    f.fail(masses, masses_path, "is empty and include_object_weight is false");
  return spec;
}

}  // namespace gwsweep
