#include "cli/disturbance_set_option.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <string_view>

#include "cli/option_values.hpp"
#include "cli/run_cli.hpp"
#include "engine/formats/disturbance_set_toml.hpp"
#include "engine/formats/input_error.hpp"
#include "engine/formats/input_limits.hpp"

namespace gwsweep::cli {
namespace {

const std::string kOption = "--disturbance-set";
const std::string kLimit = std::to_string(kMaxDisturbanceSetMembers);

// The first-level parts of `text` split at `separator` (empty parts kept, so that "a;;b" shows
// its empty member).
std::vector<std::string> split(std::string_view text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    parts.emplace_back(text.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

[[noreturn]] void fail(const std::string& value, const std::string& problem) {
  throw usage_error(kOption + " " + quoted_for_message(value) + ": " + problem);
}

std::array<double, 6> member_wrench(const std::string& value, const std::string& text,
                                    std::size_t index) {
  const std::string where = "member " + std::to_string(index);
  std::vector<double> v;
  try {
    v = parse_number_list(text, 6, kOption);
  } catch (const CLI::ValidationError&) {
    fail(value, where + " " + quoted_for_message(text) +
                    " is not 6 finite numbers FX,FY,FZ,TX,TY,TZ (N, N*mm)");
  }
  std::array<double, 6> w{};
  for (std::size_t i = 0; i < 6; ++i) {
    if (!(std::abs(v[i]) <= input_limits::kMaxWrenchComponent))
      fail(value, where + ": component " + std::to_string(i) + " must be within +-1e+12");
    w[i] = v[i];
  }
  return w;
}

DisturbanceSetSpec wrench_set(const std::string& value, DisturbanceSetKind kind,
                              const std::string& body) {
  DisturbanceSetSpec spec;
  spec.kind = kind;
  if (body.empty()) fail(value, "the set is empty: give at least one wrench");
  const std::vector<std::string> members = split(body, ';');
  if (members.size() > kMaxDisturbanceSetMembers)
    fail(value, std::to_string(members.size()) + " members, more than " + kLimit +
                    " (the most a set may have)");
  for (std::size_t i = 0; i < members.size(); ++i)
    spec.wrenches.push_back(member_wrench(value, members[i], i));
  return spec;
}

DisturbanceSetSpec combinations_set(const std::string& value, const std::string& body,
                                    const ObjectSpec* object) {
  if (!object) fail(value, "combinations of sites need --object OBJECT.toml");
  const std::vector<std::string> parts = split(body, ':');
  if (parts.size() != 3) fail(value, "expected combinations:COUNT:MASS_G:SITE,SITE,...");
  DisturbanceSetSpec spec;
  spec.kind = DisturbanceSetKind::combinations;
  for (const std::string& name : split(parts[2], ',')) {
    const auto site = std::find_if(object->sites.begin(), object->sites.end(),
                                   [&](const NamedSite& s) { return s.name == name; });
    if (site == object->sites.end())
      fail(value, "unknown site " + quoted_for_message(name) + " in " + object->source.string());
    for (const NamedSite& other : spec.sites)
      if (other.name == name) fail(value, "site " + quoted_for_message(name) + " appears twice");
    spec.sites.push_back(*site);
  }
  int count = 0;
  try {
    count = parse_integer(parts[0], kOption);
  } catch (const CLI::ValidationError&) {
    fail(value, "COUNT " + quoted_for_message(parts[0]) + " is not an integer");
  }
  if (count < 1 || static_cast<std::size_t>(count) > spec.sites.size())
    fail(value, "COUNT must be in [1, " + std::to_string(spec.sites.size()) +
                    "] (the number of sites), got " + std::to_string(count));
  spec.count = count;
  if (capped_combinations(spec.sites.size(), spec.count) > kMaxDisturbanceSetMembers)
    fail(value, "C(" + std::to_string(spec.sites.size()) + ", " + std::to_string(count) +
                    ") combinations are more than " + kLimit + " (the most a set may have)");
  double mass = 0.0;
  try {
    mass = parse_finite_number(parts[1], kOption);
  } catch (const CLI::ValidationError&) {
    fail(value, "MASS_G " + quoted_for_message(parts[1]) + " is not a finite number");
  }
  if (!(mass > 0.0 && mass <= input_limits::kMaxMassG))
    fail(value, "MASS_G must be in (0, 1e+09] g");
  spec.mass_g = mass;
  return spec;
}

}  // namespace

LabelledSets parse_disturbance_sets(const std::vector<std::string>& values,
                                    const ObjectSpec* object) {
  LabelledSets out;
  for (const std::string& value : values) {
    const std::size_t colon = value.find(':');
    DisturbanceSetSpec spec;
    std::string label = std::to_string(out.sets.size());
    if (colon == std::string::npos) {
      if (!object) fail(value, "names of the object's disturbance sets need --object OBJECT.toml");
      const auto found =
          std::find_if(object->disturbance_sets.begin(), object->disturbance_sets.end(),
                       [&](const DisturbanceSetSpec& s) { return s.name == value; });
      if (found == object->disturbance_sets.end()) {
        std::string known;
        for (const DisturbanceSetSpec& s : object->disturbance_sets)
          known += (known.empty() ? "" : ", ") + s.name;
        fail(value, "no such set in " + object->source.string() + " (known: " +
                        (known.empty() ? "none: the file has no [disturbance_sets]" : known) + ")");
      }
      spec = *found;
      label = value;
    } else {
      const std::string kind = value.substr(0, colon);
      const std::string body = value.substr(colon + 1);
      if (kind == "list")
        spec = wrench_set(value, DisturbanceSetKind::list, body);
      else if (kind == "polytope")
        spec = wrench_set(value, DisturbanceSetKind::polytope, body);
      else if (kind == "combinations")
        spec = combinations_set(value, body, object);
      else
        fail(value, "unknown kind " + quoted_for_message(kind) +
                        " (expected NAME, list:..., polytope:... or combinations:...)");
    }
    spec.name = label;
    // Weights over sites need the object's gravity and torque reference; wrenches need nothing.
    out.sets.push_back(spec.kind == DisturbanceSetKind::combinations
                           ? make_disturbance_set(spec, *object)
                           : wrench_disturbance_set(spec));
    out.labels.push_back(label);
  }
  std::set<std::string> seen;
  for (const std::string& label : out.labels)
    if (!seen.insert(label).second)
      throw usage_error(kOption + ": '" + label +
                        "' is given more than once (its columns would repeat)");
  return out;
}

}  // namespace gwsweep::cli
