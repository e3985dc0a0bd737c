#pragma once
// A Monte Carlo study (docs/studies.md): an object, a contact model and space, a nominal grasp,
// disturbances, what is perturbed and how, a sweep grid and a seed. load_study_spec reads and
// validates the study TOML; everything downstream (sampler, schema, runner) reads StudySpec.
//
// Format (lengths mm, masses g; every key is checked and any other key is an error):
//   seed = 1                         required, integer >= 0
//   object = "path.toml"             required, relative to the study file
//   samples_per_point = 500          required, integer >= 1
//   [contact]  model = "pcwf"        frictionless | pcwf | sfc (default pcwf)
//              edges = 8             pcwf only, >= 3
//              torsion_length = e    sfc only (mm); or patch_radius = a (e = 8a/15)
//              sampling = "parametric" | "graspit"   sfc only
//   [space]    kind = "6d"           6d | slice | projection (default 6d)
//              free = ["fz","tx","ty"]   slice/projection
//              fixed_values = [0,0,0]    slice only
//   [grasp]    markers = [{finger = "thumb", position = [x,y,z]}, ...]   projected onto the surface
//           or contacts = [{finger = "thumb", point = [x,y,z], normal = [x,y,z]}, ...] (inward)
//           or trials = "trials.csv"     recorded trials (engine/formats/trials_csv.hpp), relative
//              replicates = 1            to the study file: samples per trial per grid point
//              applied = "disturbance"   the factor naming the set each trial was lifted against
//                                        (q_w_applied); its sets are added to the disturbances
//              With trials, samples_per_point is not given: it is trials x replicates.
//   [disturbances]  names = ["D1", ...]            sets of the object file
//                   [disturbances.extra.NAME]  masses = [{site = "bin0", mass_g = 100} or
//                       {position = [x,y,z], mass_g = 50}], include_object_weight = false
//                   [disturbances.random.NAME]  sites = ["bin0", ...], count = 2, mass_g = 100:
//                       each sample puts `count` weights in distinct sites drawn uniformly
//                   set_names = ["S", ...]     disturbance sets of the object file
//                   [disturbances.sets.NAME]   a disturbance set (engine/formats/
//                       disturbance_set_toml.hpp): list, combinations or polytope; the same
//                       members in every sample (mass_rel_sd does not apply to them)
//   [perturb]  marker_sigma = 1.0    mm, isotropic Gaussian noise added to each marker
//              mu = 0.5 or {dist = "fixed", value} | {dist = "uniform", lo, hi} |
//                   {dist = "truncated_normal", mean, sd, lo, hi} |
//                   {dist = "lognormal", log_mean, log_sd}     for every finger
//              [perturb.mu_per_finger]  thumb = <distribution>  overrides mu for one finger
//              mass_rel_sd = 0.05    relative sd of every disturbance mass (truncated at > 0)
//   [sweep]    mu = [...], marker_sigma = [...], mass_rel_sd = [...]
//              the grid is their Cartesian product (first key slowest, in file order); a swept
//              key replaces the [perturb] value (mu becomes fixed for every finger).
//   [output]   facet_count = true    false skips the merged facet count (n_facets = -1); the
//                                    hull is then built only as far as the metrics need
//                                    (3.9x faster in 6-D, 2.3x in projection, per grasp)
//   [metrics]  norm = "l1"           l1 | linf: the GWS of the metrics (linf: each finger's
//                                    normal force bounded; columns q_eps_linf, q_w_linf_<D>)

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/evaluation/disturbance_sets.hpp"
#include "engine/evaluation/grasp_evaluation.hpp"
#include "engine/formats/object_spec.hpp"
#include "engine/formats/trials_csv.hpp"

namespace gwsweep {

/// A distribution of the friction coefficient. Parameters by kind:
/// fixed: a = value; uniform: [a, b); truncated_normal: mean a, sd b, bounds [c, d];
/// lognormal: ln(mu) ~ N(a, b).
struct MuDistribution {
  enum class Kind { fixed, uniform, truncated_normal, lognormal };
  Kind kind = Kind::fixed;
  double a = 0.5, b = 0.0, c = 0.0, d = 0.0;
};

/// One finger of the nominal grasp: a marker (projected onto the surface each sample) or a fixed
/// contact (point and unit inward normal).
struct StudyFinger {
  std::string name;
  Vec3 position = Vec3::Zero();  ///< the marker, or the contact point (mm)
  Vec3 normal = Vec3::UnitZ();   ///< contacts only: unit inward normal
  MuDistribution mu;
};

/// Random bins: each sample places `count` masses of mass_g in distinct sites drawn uniformly
/// from `sites` (without replacement).
struct RandomBins {
  std::vector<NamedSite> sites;  ///< candidates, in file order
  int count = 1;                 ///< 1 .. sites.size()
  double mass_g = 0.0;           ///< > 0
};

/// A parameter of the sweep grid and its listed values.
enum class SweepParameter { mu, marker_sigma, mass_rel_sd };

struct SweepAxis {
  SweepParameter parameter = SweepParameter::mu;
  std::vector<double> values;  ///< non-empty
};

/// The column-name part and unit of a sweep parameter ("mu" "", "marker_sigma" "mm", ...).
const char* sweep_parameter_name(SweepParameter parameter);
const char* sweep_parameter_unit(SweepParameter parameter);

struct StudySpec {
  explicit StudySpec(ObjectSpec object_spec) : object(std::move(object_spec)) {}

  std::filesystem::path source;  ///< the study file as given
  std::string text;              ///< its full text, recorded in the output
  ObjectSpec object;
  GraspEvalOptions eval;  ///< contact model, the object's torque frame, space
  bool markers = true;    ///< fingers are markers (projected) or fixed contacts
  /// The fingers: names, mu distributions and (without trials) the nominal markers or contacts.
  /// With trials, the names are the trials file's fingers and each sample's markers are its
  /// trial's (position holds the first trial's, unused).
  std::vector<StudyFinger> fingers;
  /// Recorded trials as the grasp source ([grasp] trials), or none.
  std::optional<TrialsFile> trials;
  std::uint64_t replicates = 1;  ///< samples per trial per grid point (trials only)
  std::string applied_factor;    ///< the factor naming each trial's applied disturbance ("" none)
  /// Per trial: index into `disturbances` of its applied disturbance (empty without one).
  std::vector<int> trial_applied;
  std::vector<DisturbanceSpec> disturbances;      ///< resolved masses, in study order
  std::vector<Disturbance> nominal_disturbances;  ///< the same at nominal masses (N, N*mm)
  /// Per disturbance: its random bins, or empty for a fixed set. For a random one,
  /// disturbances[k].masses holds `count` masses placed (as a placeholder) in the first sites.
  std::vector<std::optional<RandomBins>> random_bins;
  /// Disturbance sets ([disturbances] set_names and [disturbances.sets.NAME]), in study order:
  /// their members are evaluated after the disturbances, at their nominal masses.
  std::vector<DisturbanceSet> disturbance_sets;
  double marker_sigma = 0.0;  ///< mm
  double mass_rel_sd = 0.0;
  std::vector<SweepAxis> sweep;         ///< empty: one grid point
  std::uint64_t samples_per_point = 1;  ///< with trials: trials x replicates
  std::uint64_t seed = 0;

  /// Number of grid points: the product of the axes' sizes (1 without a sweep).
  std::uint64_t grid_points() const;
  /// grid_points() * samples_per_point.
  std::uint64_t total_samples() const;
};

/// Which trial and replicate sample `index` is (trials only): within a grid point, trial-major.
struct TrialSample {
  std::size_t trial = 0;
  std::uint64_t replicate = 0;
};
TrialSample trial_sample(const StudySpec& spec, std::uint64_t index);

/// The values of every parameter at one grid point, after the sweep replaced the [perturb] ones.
struct GridPoint {
  std::uint64_t index = 0;
  double marker_sigma = 0.0;
  double mass_rel_sd = 0.0;
  bool mu_swept = false;
  double mu = 0.0;                  ///< the swept mu when mu_swept
  std::vector<double> axis_values;  ///< one per sweep axis, in axis order
};

/// Grid point `index` (< spec.grid_points()): the first axis varies slowest.
GridPoint grid_point(const StudySpec& spec, std::uint64_t index);

/// Loads and validates a study file, and the object file it names. Throws InputError
/// (engine/formats/input_error.hpp), one line `FILE:LINE: field 'KEY': problem`, on an unreadable or
/// malformed file, an unknown or missing key, a wrong type or value, bad distribution parameters,
/// an unknown disturbance name or site, a duplicate finger or disturbance name, or marker noise
/// with fixed contacts; errors in the object file name the object file.
StudySpec load_study_spec(const std::filesystem::path& study_path);

/// The same from text (source names the file in messages; the object path is relative to it).
StudySpec parse_study_spec(const std::string& text, const std::filesystem::path& source);

}  // namespace gwsweep
