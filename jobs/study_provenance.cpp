#include "jobs/study_provenance.hpp"

#include <filesystem>

#include "engine/formats/eval_table.hpp"
#include "gwsweep/version.hpp"
#include "io/sha256.hpp"

namespace gwsweep {
namespace {

constexpr const char* kCoordinateNames[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};

std::string number(double value) { return format_metric(value); }

std::string triple(double a, double b, double c) {
  return number(a) + ',' + number(b) + ',' + number(c);
}

std::string absolute_text(const std::filesystem::path& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

}  // namespace

bool disturbance_is_drawn(const StudySpec& spec, std::size_t k) {
  if (spec.random_bins[k]) return true;
  if (spec.mass_rel_sd > 0.0) return true;
  for (const SweepAxis& axis : spec.sweep) {
    if (axis.parameter != SweepParameter::mass_rel_sd) continue;
    for (double v : axis.values)
      if (v > 0.0) return true;
  }
  return false;
}

std::string eval_arguments(const GraspEvalOptions& options) {
  const ContactModel& m = options.model;
  std::string out = "--model " + std::string(contact_model_kind_name(m.kind));
  if (m.kind == ContactModelKind::pcwf) out += " --edges " + std::to_string(m.edges);
  if (m.kind == ContactModelKind::sfc) {
    out += " --torsion-length " + number(m.torsion_length);
    out += std::string(" --sampling ") + std::string(sfc_sampling_name(m.sampling));
  }
  const Vec3& c = options.frame.reference;
  out += " --ref " + triple(c.x(), c.y(), c.z());
  out += " --torque-scale " + number(options.frame.torque_scale);
  const Space& s = options.space;
  out += std::string(" --space ") + space_kind_name(s.kind);
  if (s.kind != SpaceKind::full6d) {
    out += std::string(" --free ") + kCoordinateNames[s.free[0]] + ',' +
           kCoordinateNames[s.free[1]] + ',' + kCoordinateNames[s.free[2]];
  }
  if (s.kind == SpaceKind::slice) {
    out += " --slice-at " + triple(s.fixed_values[0], s.fixed_values[1], s.fixed_values[2]);
  }
  if (options.norm == GwsNorm::linf)
    out += " --norm linf";  // linf counts no facets: never with --no-facet-count
  else if (!options.quality.count_facets)
    out += " --no-facet-count";
  return out;
}

std::string wrench_text(const Disturbance& d) {
  return triple(d.force.x(), d.force.y(), d.force.z()) + ',' +
         triple(d.torque.x(), d.torque.y(), d.torque.z());
}

std::vector<KeyValue> provenance_key_value_metadata(const StudySpec& spec) {
  const ObjectSpec& object = spec.object;
  const TorqueFrame& frame = spec.eval.frame;
  std::vector<KeyValue> out = {
      {"gwsweep.study_sha256", sha256_hex(spec.text)},
      {"gwsweep.object_file", absolute_text(object.source)},
      {"gwsweep.object_toml", object.text},
      {"gwsweep.object_sha256", sha256_hex(object.text)},
  };
  if (!object.mesh_path.empty()) {
    out.push_back({"gwsweep.mesh_file", absolute_text(object.mesh_path)});
    out.push_back({"gwsweep.mesh_sha256", sha256_hex_of_file(object.mesh_path)});
  }
  out.push_back({"gwsweep.torque_reference_mm",
                 triple(frame.reference.x(), frame.reference.y(), frame.reference.z())});
  out.push_back({"gwsweep.torque_scale_mm", number(frame.torque_scale)});
  out.push_back({"gwsweep.contact_model", std::string(contact_model_kind_name(spec.eval.model.kind))});
  out.push_back({"gwsweep.eval_arguments", eval_arguments(spec.eval)});
  for (std::size_t k = 0; k < spec.disturbances.size(); ++k) {
    if (disturbance_is_drawn(spec, k)) continue;
    out.push_back({"gwsweep.disturbance." + spec.disturbances[k].name,
                   wrench_text(spec.nominal_disturbances[k])});
  }
  // A set's members as eval --disturbance-set takes them: KIND:W;W;... (combinations as the
  // list of their wrenches, so that rebuilding needs no object file).
  for (const DisturbanceSet& set : spec.disturbance_sets) {
    std::string members;
    for (const Disturbance& d : set.members)
      members += (members.empty() ? "" : ";") + wrench_text(d);
    const char* kind = set.kind == DisturbanceSetKind::polytope ? "polytope:" : "list:";
    out.push_back({"gwsweep.disturbance_set." + set.name, kind + members});
  }
  out.push_back({"gwsweep.source_commit", GWSWEEP_SOURCE_COMMIT});
  return out;
}

}  // namespace gwsweep
