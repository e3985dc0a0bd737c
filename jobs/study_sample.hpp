#pragma once
// One Monte Carlo sample of a study: what is drawn (draw_sample, a pure function of the study and
// the sample index) and what the kernel says about it (evaluate_sample).
//
// Sample index s belongs to grid point s / samples_per_point; with trials, within the grid point,
// to trial (s % samples_per_point) / replicates, replicate s % replicates. Its random streams
// (jobs/sampler.hpp), keyed by (seed, s, name):
//   "marker/<finger>"           3 normals: the marker noise (x, y, z), times the grid's sigma
//   "mu/<finger>"               the finger's mu (uniform: 1 uniform; normals: as many as needed)
//   "mass/<disturbance>"        one normal per mass, in list order (only when mass_rel_sd > 0)
//   "bins/<disturbance>"        random bins: `count` uniforms, a partial Fisher-Yates shuffle of
//                               the candidate sites (index floor(u * remaining))

#include <cstdint>
#include <string_view>
#include <vector>

#include "engine/evaluation/grasp_evaluation.hpp"
#include "jobs/study_spec.hpp"

namespace gwsweep {

/// Why a sample has no metrics. The text forms are the `status` column's values.
enum class SampleStatus { ok, projection_failed };
std::string_view sample_status_name(SampleStatus status);

/// Everything drawn for one sample. Sized by the study on first use, then reused without
/// allocating.
struct DrawnSample {
  std::uint64_t index = 0;
  GridPoint grid;
  TrialSample trial;              ///< which trial and replicate (studies of trials only)
  std::vector<double> mu;         ///< per finger
  std::vector<Contact> contacts;  ///< per finger: projected point, inward normal, mu
  std::vector<double> masses_g;   ///< per disturbance: total drawn mass (g)
  /// Per disturbance: for random bins, the chosen sites' indices into RandomBins::sites,
  /// increasing; empty for a fixed set.
  std::vector<std::vector<int>> bins;
  std::vector<int> shuffle;               ///< scratch for drawing bins
  std::vector<Disturbance> disturbances;  ///< per disturbance, as drawn (physical units)
  SampleStatus status = SampleStatus::ok;
};

/// A drawn sample and its metrics.
struct SampleRecord {
  DrawnSample drawn;
  QualityResult quality;
  /// per disturbance, N, +inf when not resisted; then one per member of each disturbance set
  std::vector<double> q_w;
  std::vector<SetMetrics> sets;  ///< per disturbance set
};

/// What the study's evaluators are made with: spec.nominal_disturbances, then the members of
/// every disturbance set in order (sets' metrics reduce their Q_w).
std::vector<Disturbance> evaluator_disturbances(const StudySpec& spec);

/// Draws sample `index` (< spec.total_samples()) into `out`.
void draw_sample(const StudySpec& spec, std::uint64_t index, DrawnSample& out);

/// Draws sample `index` and evaluates it with `evaluator` (made from spec.eval and
/// evaluator_disturbances(spec); throws std::logic_error for another count of disturbances); its disturbances are replaced by the drawn ones when the masses
/// are perturbed. A sample whose projection failed gets force_closure = false, q_eps = 0,
/// q_eps_signed = 0, n_facets = 0 and every q_w = +inf.
void compute_sample(const StudySpec& spec, std::uint64_t index, GraspEvaluator& evaluator,
                    SampleRecord& out);

}  // namespace gwsweep
