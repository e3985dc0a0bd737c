#include "engine/formats/disturbance_set_toml.hpp"

#include <cstdint>
#include <limits>

#include "engine/formats/input_error.hpp"
#include "engine/formats/input_limits.hpp"

namespace gwsweep {
namespace {

const std::string kLimit = std::to_string(kMaxDisturbanceSetMembers);

std::array<double, 6> read_wrench(const TomlFields& f, const toml::node& node,
                                  const std::string& path) {
  const toml::array& a = f.as_array(node, path);
  if (a.size() != 6)
    f.fail(node, path,
           "must be 6 numbers fx, fy, fz (N), tx, ty, tz (N*mm), got " + std::to_string(a.size()));
  std::array<double, 6> w{};
  for (std::size_t i = 0; i < 6; ++i)
    w[i] = f.as_in_range(a[i], path + "[" + std::to_string(i) + "]",
                         -input_limits::kMaxWrenchComponent, input_limits::kMaxWrenchComponent);
  return w;
}

void read_wrench_list(const TomlFields& f, const toml::table& t, const std::string& path,
                      const char* key, DisturbanceSetSpec& spec) {
  const std::string list_path = join_key(path, key);
  const toml::array& list = f.as_array(f.required(t, path, key), list_path);
  if (list.empty()) f.fail(list, list_path, "is empty: a set needs at least one member");
  if (list.size() > kMaxDisturbanceSetMembers)
    f.fail(list, list_path,
           "lists " + std::to_string(list.size()) + " wrenches, more than " + kLimit +
               " (the most members a set may have)");
  for (std::size_t i = 0; i < list.size(); ++i)
    spec.wrenches.push_back(read_wrench(f, list[i], list_path + "[" + std::to_string(i) + "]"));
}

void read_combinations(const TomlFields& f, const toml::table& t, const std::string& path,
                       const std::vector<NamedSite>& sites, DisturbanceSetSpec& spec) {
  const std::string sites_path = join_key(path, "sites");
  const toml::array& names = f.as_array(f.required(t, path, "sites"), sites_path);
  if (names.empty()) f.fail(names, sites_path, "is empty: a set needs at least one site");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string site_path = sites_path + "[" + std::to_string(i) + "]";
    const std::string name = f.as_string(names[i], site_path);
    const NamedSite* found = nullptr;
    for (const NamedSite& s : sites)
      if (s.name == name) found = &s;
    if (!found) {
      std::string known;
      for (const NamedSite& s : sites) known += (known.empty() ? "" : ", ") + s.name;
      f.fail(names[i], site_path,
             "unknown site " + quoted_for_message(name) +
                 " (known: " + (known.empty() ? "no [sites] defined" : known) + ")");
    }
    for (const NamedSite& other : spec.sites)
      if (other.name == name) f.fail(names[i], site_path, "appears twice");
    spec.sites.push_back(*found);
  }
  const std::string count_path = join_key(path, "count");
  const toml::node& count_node = f.required(t, path, "count");
  const auto* count = count_node.as_integer();
  if (!count) f.fail(count_node, count_path, "must be an integer");
  if (count->get() < 1 || count->get() > static_cast<std::int64_t>(spec.sites.size()))
    f.fail(count_node, count_path,
           "must be in [1, " + std::to_string(spec.sites.size()) + "] (the number of sites), got " +
               std::to_string(count->get()));
  spec.count = static_cast<int>(count->get());
  const std::size_t members = capped_combinations(spec.sites.size(), spec.count);
  if (members > kMaxDisturbanceSetMembers)
    f.fail(count_node, count_path,
           "C(" + std::to_string(spec.sites.size()) + ", " + std::to_string(spec.count) +
               ") combinations are more than " + kLimit + " (the most members a set may have)");
  const std::string mass_path = join_key(path, "mass_g");
  spec.mass_g =
      f.as_in_range(f.required(t, path, "mass_g"), mass_path, 0.0, input_limits::kMaxMassG);
  if (!(spec.mass_g > 0.0)) f.fail(*t.get("mass_g"), mass_path, "must be > 0");
  if (const toml::node* w = t.get("include_object_weight"))
    spec.include_object_weight = f.as_bool(*w, join_key(path, "include_object_weight"));
}

}  // namespace

std::size_t capped_combinations(std::size_t n, std::size_t k) {
  if (k > n) return 0;
  k = std::min(k, n - k);
  // C(n, i) = C(n, i - 1) * (n - i + 1) / i is exact at every step; stop once past the cap, so
  // the product never exceeds (cap + 1) * n, far from overflow.
  std::size_t c = 1;
  for (std::size_t i = 1; i <= k; ++i) {
    c = c * (n - i + 1) / i;
    if (c > kMaxDisturbanceSetMembers) return kMaxDisturbanceSetMembers + 1;
  }
  return c;
}

DisturbanceSetSpec read_disturbance_set_table(const TomlFields& f, const toml::node& node,
                                              const std::string& path, std::string name,
                                              const std::vector<NamedSite>& sites) {
  const toml::table& t = f.as_table(node, path);
  DisturbanceSetSpec spec;
  spec.name = std::move(name);
  const std::string kind_path = join_key(path, "kind");
  const std::string kind = f.as_string(f.required(t, path, "kind"), kind_path);
  if (kind == "list") {
    f.reject_unknown_keys(t, path, {"kind", "wrenches", "description"});
    spec.kind = DisturbanceSetKind::list;
    read_wrench_list(f, t, path, "wrenches", spec);
  } else if (kind == "polytope") {
    f.reject_unknown_keys(t, path, {"kind", "vertices", "description"});
    spec.kind = DisturbanceSetKind::polytope;
    read_wrench_list(f, t, path, "vertices", spec);
  } else if (kind == "combinations") {
    f.reject_unknown_keys(
        t, path, {"kind", "sites", "count", "mass_g", "include_object_weight", "description"});
    spec.kind = DisturbanceSetKind::combinations;
    read_combinations(f, t, path, sites, spec);
  } else {
    f.fail(
        *t.get("kind"), kind_path,
        "unknown kind " + quoted_for_message(kind) + " (expected list, combinations or polytope)");
  }
  if (const toml::node* d = t.get("description"))
    spec.description = f.as_string(*d, join_key(path, "description"));
  return spec;
}

}  // namespace gwsweep
