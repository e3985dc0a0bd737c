#include "jobs/study_sample.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/evaluation/mass_disturbances.hpp"
#include "jobs/sampler.hpp"

namespace gwsweep {
namespace {

// Rejection sampling gives up after this many tries and clamps (the study loader guarantees the
// bounds hold at least 0.1% of the mass, so this is never reached in practice).
constexpr int kMaxRejections = 100000;

double draw_mu(const MuDistribution& d, SampleStream& rng) {
  switch (d.kind) {
    case MuDistribution::Kind::fixed:
      return d.a;
    case MuDistribution::Kind::uniform:
      return d.a + (d.b - d.a) * rng.uniform();
    case MuDistribution::Kind::truncated_normal:
      for (int i = 0; i < kMaxRejections; ++i) {
        const double x = d.a + d.b * rng.normal();
        if (x >= d.c && x <= d.d) return x;
      }
      return std::clamp(d.a, d.c, d.d);
    case MuDistribution::Kind::lognormal:
      return std::exp(d.a + d.b * rng.normal());
  }
  return d.a;
}

}  // namespace

std::string_view sample_status_name(SampleStatus status) {
  return status == SampleStatus::ok ? "ok" : "projection_failed";
}

void draw_sample(const StudySpec& spec, std::uint64_t index, DrawnSample& out) {
  const std::size_t fingers = spec.fingers.size();
  const std::size_t nd = spec.disturbances.size();
  out.index = index;
  out.grid = grid_point(spec, index / spec.samples_per_point);
  const TrialRecord* trial = nullptr;
  if (spec.trials) {
    out.trial = trial_sample(spec, index);
    trial = &spec.trials->trials[out.trial.trial];
  }
  out.mu.resize(fingers);
  out.contacts.resize(fingers);
  out.masses_g.resize(nd);
  out.bins.resize(nd);
  if (out.disturbances.size() != nd) out.disturbances = spec.nominal_disturbances;
  out.status = SampleStatus::ok;

  for (std::size_t i = 0; i < fingers; ++i) {
    const StudyFinger& finger = spec.fingers[i];
    // Friction: the swept value, or the finger's distribution.
    if (out.grid.mu_swept) {
      out.mu[i] = out.grid.mu;
    } else {
      SampleStream rng(spec.seed, index, stream_name_hash("mu", finger.name));
      out.mu[i] = draw_mu(finger.mu, rng);
    }
    Contact& contact = out.contacts[i];
    contact.mu = out.mu[i];
    if (!spec.markers) {
      contact.point = finger.position;
      contact.normal = finger.normal;
      continue;
    }
    // Marker noise before projection; the stream is drawn even at sigma 0 so that a sample's
    // numbers do not depend on which sigma its grid point has.
    SampleStream rng(spec.seed, index, stream_name_hash("marker", finger.name));
    Vec3 noise;
    for (int k = 0; k < 3; ++k) noise[k] = rng.normal();
    const Vec3& nominal = trial ? trial->fingers[i].marker : finger.position;
    const Vec3 marker = nominal + out.grid.marker_sigma * noise;
    const std::optional<SurfacePoint> p = spec.object.surface.project(marker);
    if (!p) {
      out.status = SampleStatus::projection_failed;
      contact.point = marker;
      contact.normal = Vec3::Zero();
      continue;
    }
    contact.point = p->point;
    contact.normal = p->inward_normal;
  }

  // Disturbance masses: each mass times (1 + rel_sd * z), z redrawn while the factor is <= 0.
  const Vec3& reference = spec.object.torque_frame.reference;
  for (std::size_t k = 0; k < nd; ++k) {
    const DisturbanceSpec& d = spec.disturbances[k];
    const std::optional<RandomBins>& random = spec.random_bins[k];
    std::vector<int>& chosen = out.bins[k];
    chosen.clear();
    if (random) {
      // Partial Fisher-Yates: the first `count` entries of a shuffle of the candidates.
      SampleStream rng(spec.seed, index, stream_name_hash("bins", d.name));
      const int n = static_cast<int>(random->sites.size());
      out.shuffle.resize(random->sites.size());
      for (int i = 0; i < n; ++i) out.shuffle[static_cast<std::size_t>(i)] = i;
      for (int i = 0; i < random->count; ++i) {
        const int j = i + std::min(n - i - 1, static_cast<int>(rng.uniform() * (n - i)));
        std::swap(out.shuffle[static_cast<std::size_t>(i)],
                  out.shuffle[static_cast<std::size_t>(j)]);
        chosen.push_back(out.shuffle[static_cast<std::size_t>(i)]);
      }
      std::sort(chosen.begin(), chosen.end());
    }
    if (!(out.grid.mass_rel_sd > 0.0) && !random) {
      double total = 0.0;
      for (const PointMass& m : d.masses) total += m.mass_g;
      out.masses_g[k] = total;
      out.disturbances[k] = spec.nominal_disturbances[k];
      continue;
    }
    Vec3 force = Vec3::Zero();
    Vec3 torque = Vec3::Zero();
    double total = 0.0;
    SampleStream rng(spec.seed, index, stream_name_hash("mass", d.name));
    for (std::size_t j = 0; j < d.masses.size(); ++j) {
      const PointMass& m = d.masses[j];
      double factor = 1.0;
      if (out.grid.mass_rel_sd > 0.0) {
        factor = 0.0;
        for (int i = 0; i < kMaxRejections && !(factor > 0.0); ++i) {
          factor = 1.0 + out.grid.mass_rel_sd * rng.normal();
        }
        if (!(factor > 0.0)) factor = 1.0;
      }
      const double mass = m.mass_g * factor;
      const Vec3& position =
          random ? random->sites[static_cast<std::size_t>(chosen[j])].position : m.position;
      const Vec3 f = weight_force(mass, spec.object.gravity);
      force += f;
      torque += (position - reference).cross(f);
      total += mass;
    }
    if (d.include_object_weight) {
      const Vec3 f = weight_force(spec.object.mass_g, spec.object.gravity);
      force += f;
      torque += (spec.object.center_of_mass - reference).cross(f);
    }
    out.masses_g[k] = total;
    out.disturbances[k].force = force;
    out.disturbances[k].torque = torque;
  }
}

std::vector<Disturbance> evaluator_disturbances(const StudySpec& spec) {
  std::vector<Disturbance> all = spec.nominal_disturbances;
  append_set_members(all, spec.disturbance_sets);
  return all;
}

void compute_sample(const StudySpec& spec, std::uint64_t index, GraspEvaluator& evaluator,
                    SampleRecord& out) {
  draw_sample(spec, index, out.drawn);
  const std::size_t nd = spec.disturbances.size();
  const std::size_t all = evaluator.disturbances().size();
  std::size_t members = 0;
  for (const DisturbanceSet& set : spec.disturbance_sets) members += set.members.size();
  if (all != nd + members)
    throw std::logic_error("compute_sample: the evaluator has " + std::to_string(all) +
                           " disturbances, the study " + std::to_string(nd + members));
  out.q_w.resize(all);
  out.sets.resize(spec.disturbance_sets.size());
  if (out.drawn.status != SampleStatus::ok) {
    out.quality = QualityResult{};
    for (double& q : out.q_w) q = std::numeric_limits<double>::infinity();
  } else {
    // Always set: the evaluator may hold another grid point's drawn masses. The sets' members
    // after them are never drawn.
    for (std::size_t k = 0; k < nd; ++k) {
      evaluator.set_disturbance(k, out.drawn.disturbances[k].force,
                                out.drawn.disturbances[k].torque);
    }
    out.quality = evaluator.evaluate(out.drawn.contacts, out.q_w);
  }
  // The members start where the disturbances end, set after set.
  std::size_t first = nd;
  for (std::size_t s = 0; s < spec.disturbance_sets.size(); ++s) {
    const std::size_t n = spec.disturbance_sets[s].members.size();
    out.sets[s] = set_metrics(std::span<const double>(out.q_w).subspan(first, n));
    first += n;
  }
}

}  // namespace gwsweep
