#pragma once
// eval's --disturbance-set values (docs/cli.md): a disturbance set whose worst-case Q_w,
// resisted fraction and task-wrench-space scale become three columns (docs/semantics.md 11).
//
//   NAME                                 the object's [disturbance_sets.NAME] (needs --object)
//   list:W;W;...                         the listed wrenches W = FX,FY,FZ,TX,TY,TZ (N, N*mm
//   polytope:W;W;...                     about the reference point): members or vertices
//   combinations:COUNT:MASS_G:S,S,...    every way to put COUNT weights of MASS_G grams in
//                                        distinct sites S of the object (needs --object)
// A named set is labelled by its name, the others by their 0-based position among the sets.

#include <string>
#include <vector>

#include "engine/evaluation/disturbance_sets.hpp"
#include "engine/formats/object_spec.hpp"

namespace gwsweep::cli {

struct LabelledSets {
  std::vector<DisturbanceSet> sets;
  std::vector<std::string> labels;
};

/// The sets of the --disturbance-set values, in order, for `object` (null without --object).
/// Throws a usage error (exit status 2) naming the option, the value and, for a bad member, its
/// 0-based position: an empty set, a wrench that is not 6 finite numbers within +-1e12, COUNT
/// outside 1 .. the number of sites, an unknown or repeated site, MASS_G not in (0, 1e9], more
/// than 4096 members, an unknown kind or set name, a name or sites without --object, or a label
/// given twice.
LabelledSets parse_disturbance_sets(const std::vector<std::string>& values,
                                    const ObjectSpec* object);

}  // namespace gwsweep::cli
