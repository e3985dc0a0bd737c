#include "engine/evaluation/disturbance_sets.hpp"

#include <cmath>
#include <limits>

#include "engine/evaluation/mass_disturbances.hpp"

namespace gwsweep {

const char* disturbance_set_kind_name(DisturbanceSetKind kind) {
  switch (kind) {
    case DisturbanceSetKind::list:
      return "list";
    case DisturbanceSetKind::combinations:
      return "combinations";
    case DisturbanceSetKind::polytope:
      return "polytope";
  }
  return "?";
}

SetMetrics set_metrics(std::span<const double> member_q_w) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  SetMetrics m;
  std::size_t resisted = 0;
  for (double q : member_q_w) {
    if (std::isfinite(q)) ++resisted;
    // Q_w is never NaN (the kernel's contract), so max over +inf is +inf.
    if (q > m.q_w_worst) m.q_w_worst = q;
  }
  m.resisted_fraction = member_q_w.empty() ? 1.0 : double(resisted) / double(member_q_w.size());
  // s * (-w) is in the GWS exactly when s * Q_w(w) <= 1 (Q_w is the gauge of the GWS at -w), so
  // the largest s for all members is 1 / max Q_w; it holds for their convex hull too, as a
  // gauge is convex (docs/semantics.md section 11).
  if (m.q_w_worst == kInf)
    m.tws_scale = 0.0;
  else if (m.q_w_worst == 0.0)
    m.tws_scale = kInf;  // every member is the zero wrench: any scale is resisted
  else
    m.tws_scale = 1.0 / m.q_w_worst;
  return m;
}

namespace {

// Calls visit(chosen) for every increasing choice of `count` indices out of n, in lexicographic
// order.
template <typename Visit>
void for_each_combination(int n, int count, Visit visit) {
  std::vector<int> chosen(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) chosen[static_cast<std::size_t>(i)] = i;
  while (true) {
    visit(chosen);
    int i = count - 1;
    while (i >= 0 && chosen[static_cast<std::size_t>(i)] == n - count + i) --i;
    if (i < 0) return;
    ++chosen[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < count; ++j)
      chosen[static_cast<std::size_t>(j)] = chosen[static_cast<std::size_t>(j - 1)] + 1;
  }
}

}  // namespace

DisturbanceSet wrench_disturbance_set(const DisturbanceSetSpec& spec) {
  DisturbanceSet set;
  set.name = spec.name;
  set.kind = spec.kind;
  for (const std::array<double, 6>& w : spec.wrenches)
    set.members.push_back({spec.name + "/" + std::to_string(set.members.size()),
                           Vec3(w[0], w[1], w[2]), Vec3(w[3], w[4], w[5])});
  return set;
}

DisturbanceSet make_disturbance_set(const DisturbanceSetSpec& spec, const ObjectSpec& object) {
  if (spec.kind != DisturbanceSetKind::combinations) return wrench_disturbance_set(spec);
  DisturbanceSet set;
  set.name = spec.name;
  set.kind = spec.kind;
  const auto member_name = [&] { return spec.name + "/" + std::to_string(set.members.size()); };
  DisturbanceSpec masses;
  masses.include_object_weight = spec.include_object_weight;
  for_each_combination(static_cast<int>(spec.sites.size()), spec.count,
                       [&](const std::vector<int>& chosen) {
                         masses.name = member_name();
                         masses.masses.clear();
                         for (int i : chosen) {
                           const NamedSite& site = spec.sites[static_cast<std::size_t>(i)];
                           masses.masses.push_back({site.name, site.position, spec.mass_g});
                         }
                         set.members.push_back(disturbance_from_spec(masses, object));
                       });
  return set;
}

SetLayout append_set_members(std::vector<Disturbance>& disturbances,
                             std::span<const DisturbanceSet> sets) {
  SetLayout layout;
  layout.first.push_back(disturbances.size());
  for (const DisturbanceSet& set : sets) {
    disturbances.insert(disturbances.end(), set.members.begin(), set.members.end());
    layout.first.push_back(disturbances.size());
  }
  return layout;
}

void reduce_sets(const SetLayout& layout, std::span<const double> q_w, std::span<SetMetrics> out) {
  for (std::size_t k = 0; k + 1 < layout.first.size(); ++k)
    out[k] = set_metrics(q_w.subspan(layout.first[k], layout.first[k + 1] - layout.first[k]));
}

}  // namespace gwsweep
