#pragma once
// The [contact] and [space] sections shared by the TOML files that name a contact model and a
// metric space: study files (jobs/study_spec.hpp) and trial designs (jobs/trial_synthesis.hpp).
// Errors are InputError `FILE:LINE: field 'contact.edges': problem`.
//
//   [contact]  model = "pcwf"        frictionless | pcwf | sfc (default pcwf)
//              edges = 8             pcwf only, in [3, kMaxFrictionEdges]
//              torsion_length = e    sfc only (mm); or patch_radius = a (e = 8a/15)
//              sampling = "parametric" | "graspit"   sfc only
//   [space]    kind = "6d"           6d | slice | projection (default 6d)
//              free = ["fz","tx","ty"]   slice/projection
//              fixed_values = [0,0,0]    slice only

#include <initializer_list>
#include <string_view>

#include "engine/formats/object_spec.hpp"
#include "engine/formats/toml_fields.hpp"
#include "kernels/contact_models.hpp"
#include "kernels/grasp_quality.hpp"

namespace gwsweep {

/// The contact model of root's [contact] table (the defaults without one). `extra_keys` are
/// further keys the caller reads itself (a trial design's `mu`); any other key is an error.
ContactModel read_contact_section(const TomlFields& f, const toml::table& root,
                                  std::initializer_list<std::string_view> extra_keys = {});

/// The metric space of root's [space] table (6-D without one).
Space read_space_section(const TomlFields& f, const toml::table& root);

/// The object's disturbance set named by the string at `node` (key `path`), or an error that
/// names it and lists the sets the object has.
const DisturbanceSpec& object_disturbance(const TomlFields& f, const toml::node& node,
                                          const std::string& path, const ObjectSpec& object);

}  // namespace gwsweep
