#pragma once
// Reading one disturbance set (docs/semantics.md section 11) from TOML: shared by object files
// ([disturbance_sets.NAME]) and study files ([disturbances.sets.NAME]), so both accept the same
// keys and report the same errors.
//
//   kind = "list"          wrenches = [[fx, fy, fz, tx, ty, tz], ...]   N and N*mm about the
//   kind = "polytope"      vertices = [[fx, fy, fz, tx, ty, tz], ...]   object's torque reference
//   kind = "combinations"  sites = ["bin0", ...], count = 2, mass_g = 100,
//                          include_object_weight = false
//   description = "..."    optional

#include <cstddef>
#include <string>
#include <vector>

#include "engine/formats/object_spec.hpp"
#include "engine/formats/toml_checked.hpp"
#include "engine/formats/toml_fields.hpp"

namespace gwsweep {

/// The most members a set may have (listed wrenches, vertices, or combinations C(n, k)): each is
/// one more Q_w per grasp, so a set of this size already costs a few thousand Q_w per grasp.
inline constexpr std::size_t kMaxDisturbanceSetMembers = 4096;

/// C(n, k), or kMaxDisturbanceSetMembers + 1 when it is larger (no overflow for any n, k).
std::size_t capped_combinations(std::size_t n, std::size_t k);

/// Reads the table at `node` as the set `name`; `path` is its key path for messages, `sites` the
/// object's named sites. Throws InputError (file, line, key) on an unknown kind or key, an empty
/// list, a wrench that is not 6 finite numbers within +-1e12, an unknown or repeated site,
/// count outside 1 .. len(sites), mass_g <= 0, or more than kMaxDisturbanceSetMembers members.
DisturbanceSetSpec read_disturbance_set_table(const TomlFields& f, const toml::node& node,
                                              const std::string& path, std::string name,
                                              const std::vector<NamedSite>& sites);

}  // namespace gwsweep
