#pragma once
// Reading one disturbance set (a table of point masses) from TOML: shared by object files
// ([disturbances.NAME]) and study files ([disturbances.extra.NAME]), so both accept the same keys
// and report the same errors.

#include <string>
#include <vector>

#include "engine/formats/toml_checked.hpp"

#include "engine/formats/object_spec.hpp"
#include "engine/formats/toml_fields.hpp"

namespace gwsweep {

/// Reads the table at `node` (keys: masses = [{site = NAME | position = [x,y,z], mass_g}],
/// include_object_weight, description) as the disturbance set `name`; `path` is its key path for
/// messages, `sites` the object's named sites. Throws InputError (file, line, key) on any
/// problem, including an unknown site (listing the known ones) and an empty set.
DisturbanceSpec read_disturbance_table(const TomlFields& f, const toml::node& node,
                                       const std::string& path, std::string name,
                                       const std::vector<NamedSite>& sites);

}  // namespace gwsweep
