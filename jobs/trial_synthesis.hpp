#pragma once
// SYNTHETIC trials: a deterministic generator of a made-up human-subject data set with the design
// of Ciocarlie, Dang, Lukos, Santello & Allen 2009 (tripod grasps of the sphere of the reference
// apparatus under two-weight disturbances, "blocked" and "random" conditions), written in the
// trials CSV format of engine/formats/trials_csv.hpp. NOTHING it writes is recorded data: it is a
// generative model with a tunable effect size, for testing analyses (does the analysis find an
// adaptation that was put in? does it find none when none was?). docs/synthetic-trials.md is the
// user guide; the model, exactly:
//
// Geometry. The object must have a sphere surface, centre s, radius r. A direction of azimuth phi
// (from +x towards +y, about +z) and latitude lam (from the sphere's equatorial plane, positive
// towards +z) is u(phi, lam) = (cos lam cos phi, cos lam sin phi, sin lam). A subject's nominal
// tripod puts all three fingers at its latitude_deg, the thumb at thumb_azimuth_deg, the index at
// thumb + 180 - finger_spacing_deg / 2 and the middle finger at thumb + 180 + finger_spacing_deg /
// 2 (spacing 120 = the three fingers 120 degrees apart, the tripod of the bundled study). A
// finger's contact is p = s + r u, its inward normal -u, its friction coefficient the design's mu,
// and its marker m = p + marker_offset * u (marker_offset mm outside the surface, radially).
//
// Adapted rotation. Rotating the tripod by delta about the vertical axis through s adds delta to
// every finger's azimuth. For subject k and disturbance D, delta_D is the delta among
// -180, -178, ..., 178 (kRotationStepDeg) that minimises Q_w of D of the unjittered tripod rotated
// by delta (GraspEvaluator, engine/evaluation/grasp_evaluation.hpp, with the design's contact
// model, mu and space, in the object's torque frame). Ties: every delta whose Q_w is within a
// relative kRotationTieRelTol of the minimum counts as a minimiser, and the one with the smallest
// |delta| wins, +|delta| before -|delta|; if no rotation resists D (Q_w = inf for all), delta_D =
// 0.
//
// Protocol (per subject, in presentation order). Blocked condition: blocked_blocks blocks of
// block_length trials; each disturbance heads blocked_blocks / n_D blocks (n_D = number of the
// design's disturbances), the block order a random permutation per subject. Random condition:
// random_trials trials, each disturbance random_trials / n_D times, in a random order. order =
// blocked_first (blocked, then random), random_first, or alternate (subjects 1, 3, 5, ... in file
// order blocked first, subjects 2, 4, ... random first). Factors written: condition "blocked" or
// "random"; block 1..blocked_blocks for blocked trials (in presentation order), 0 for random
// ones; position_in_block 1..block_length within a block, 1..random_trials across the random
// trials; disturbance the set's name. Trial ids NAME_tNN, NN the presentation number 1.. (two
// digits at least, zero-padded to the width of the largest).
//
// Rotation applied in a trial: adaptation * delta_D for the trials 2..block_length of a block (the
// subject knows the disturbance after the first trial of the block); 0 (nominal) for the first
// trial of a block and for every random trial.
//
// Jitter. Each finger's contact is then moved independently: at the (rotated) nominal contact
// p0 = s + r u with tangent basis east e = (-sin phi, cos phi, 0) and north
// n = (-sin lam cos phi, -sin lam sin phi, cos lam), the offset t = sigma (z1 e + z2 n), z1 and z2
// standard normals, and the contact p = s + r (r u + t) / |r u + t| (radial re-projection onto the
// sphere), the marker m = p + marker_offset (p - s) / r. sigma = tangent_jitter_sd(spread_mm, r),
// the value for which the expected squared 3-D distance of p to the mean contact of its
// distribution is exactly spread_mm^2 (so a finger's RMS distance to its mean contact over many
// trials tends to spread_mm; see tangent_jitter_sd). As spread_mm / r -> 0, sigma -> spread_mm /
// sqrt 2; the uncalibrated sigma = spread_mm / sqrt 2 would give an RMS 4.9% short at 10 mm on
// r = 40 mm and 14% short at 19 mm (sigma = 7.471 and 16.530 mm instead of 7.071 and 13.435).
//
// Randomness: counter-based (jobs/sampler.hpp), SampleStream(seed, k * 1000 + t, stream) for
// subject k (0-based, file order) and t = the trial's presentation number (1-based) for the
// jitter streams "jitter/thumb", "jitter/index", "jitter/middle" (z1 then z2), and t = 0 for the
// subject's shuffles "order/blocked" and "order/random" (Fisher-Yates from the last element down,
// j = min(i, floor(u (i + 1))) with u the stream's next uniform). The output is a pure function of
// the design file (and the object file); a trial's jitter does not depend on adaptation, so two
// designs that differ only in adaptation give paired data sets (the same draws).

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/evaluation/grasp_evaluation.hpp"
#include "engine/formats/object_spec.hpp"

namespace gwsweep {

/// The fingers of the tripod, in CSV order.
inline constexpr std::array<const char*, 3> kTripodFingers = {"thumb", "index", "middle"};
/// Step of the delta_D scan over [-180, 180) (degrees).
inline constexpr double kRotationStepDeg = 2.0;
/// Q_w values within this relative distance of the scan's minimum count as ties.
inline constexpr double kRotationTieRelTol = 1e-9;
/// Trials per subject at most: the sample index of the random streams is subject * 1000 + trial.
inline constexpr int kMaxTrialsPerSubject = 999;
/// A subject's spread_mm may be at most this fraction of the sphere's radius.
inline constexpr double kMaxSpreadPerRadius = 0.5;

enum class TrialOrder { blocked_first, random_first, alternate };
enum class TrialCondition { blocked, random };

/// "blocked" or "random".
const char* trial_condition_name(TrialCondition condition);

/// One subject of a design (file order).
struct TrialSubject {
  std::string name;                  ///< [A-Za-z0-9_-], 1..64 characters, unique
  double spread_mm = 0.0;            ///< target RMS distance of a finger to its mean contact, mm
  double thumb_azimuth_deg = 180.0;  ///< the thumb's nominal azimuth
  double latitude_deg = -20.0;       ///< the nominal latitude of all three fingers, in (-90, 90)
};

/// A design file, validated (load_trial_design).
struct TrialDesign {
  explicit TrialDesign(ObjectSpec object_spec) : object(std::move(object_spec)) {}

  std::filesystem::path source;  ///< the design file as given
  std::uint64_t seed = 0;
  ObjectSpec object;  ///< its surface is a sphere
  std::vector<TrialSubject> subjects;
  int blocked_blocks = 4;
  int block_length = 10;
  int random_trials = 40;
  std::vector<Disturbance> disturbances;  ///< the named sets of the object, in design order
  TrialOrder order = TrialOrder::blocked_first;
  double adaptation = 0.0;            ///< in [0, 1]
  double marker_offset = 4.0;         ///< mm, >= 0
  double finger_spacing_deg = 120.0;  ///< in (0, 360)
  double mu = 0.5;                    ///< every contact's friction coefficient
  GraspEvalOptions eval;              ///< contact model, the object's torque frame, space

  int trials_per_subject() const { return blocked_blocks * block_length + random_trials; }
  const SphereSurface& sphere() const { return *object.surface.sphere(); }
};

/// Loads and validates a design file (TOML) and the object file it names; see
/// docs/synthetic-trials.md for the keys. Throws InputError (engine/formats/input_error.hpp), one
/// line `FILE:LINE: field 'KEY': problem`, on an unreadable or malformed file, an unknown or
/// missing key, a wrong type or out-of-range value, an unknown or repeated disturbance, a bad or
/// repeated subject name, a protocol that does not divide evenly among the disturbances, or an
/// object whose surface is not a sphere; errors in the object file name the object file.
TrialDesign load_trial_design(const std::filesystem::path& path);

/// The same from text (`source` names the file in messages; the object path is relative to it).
TrialDesign parse_trial_design(const std::string& text, const std::filesystem::path& source);

/// The unjittered tripod of `subject` rotated by rotation_deg about the vertical axis through the
/// sphere's centre: contacts (point, inward normal, design mu) in kTripodFingers order.
std::array<Contact, 3> tripod_contacts(const TrialDesign& design, const TrialSubject& subject,
                                       double rotation_deg);

/// delta_D of one subject and disturbance, with the Q_w values at 0 and at delta_D.
struct AdaptedRotation {
  std::size_t subject = 0;      ///< index into design.subjects
  std::size_t disturbance = 0;  ///< index into design.disturbances
  double delta_deg = 0.0;
  double q_w_nominal = 0.0;  ///< Q_w of the disturbance for the nominal tripod (delta = 0), N
  double q_w_adapted = 0.0;  ///< Q_w at delta_deg, N (<= q_w_nominal)
};

/// Every subject's delta_D, subject-major (entry k * n_D + d is subject k, disturbance d).
std::vector<AdaptedRotation> adapted_rotations(const TrialDesign& design);

struct SynthesizedFinger {
  Vec3 contact = Vec3::Zero();  ///< on the sphere, mm
  Vec3 marker = Vec3::Zero();   ///< what the CSV holds: marker_offset mm outside, radially
};

struct SynthesizedTrial {
  std::string id;           ///< NAME_tNN
  std::size_t subject = 0;  ///< index into design.subjects
  int number = 0;           ///< presentation number within the subject, 1-based
  TrialCondition condition = TrialCondition::blocked;
  int block = 0;                ///< 1..blocked_blocks, 0 for random trials
  int position_in_block = 0;    ///< 1..block_length, or 1..random_trials for random trials
  std::size_t disturbance = 0;  ///< index into design.disturbances
  double rotation_deg = 0.0;    ///< rotation of the tripod before jitter (0 = nominal)
  std::array<SynthesizedFinger, 3> fingers;  ///< kTripodFingers order
};

/// Every trial of every subject: subjects in file order, each subject's trials in presentation
/// order. `rotations` must be adapted_rotations(design) (std::invalid_argument if its size is
/// not subjects x disturbances).
std::vector<SynthesizedTrial> synthesize_trials(const TrialDesign& design,
                                                std::span<const AdaptedRotation> rotations);
/// synthesize_trials(design, adapted_rotations(design)).
std::vector<SynthesizedTrial> synthesize_trials(const TrialDesign& design);

/// The trials CSV: the comment line `# SYNTHETIC trials generated by gwsweep synthesize-trials
/// from LABEL (seed N): not recorded data`, comment lines with the model's parameters and each
/// subject's delta_D, then the header `trial,finger,mx,my,mz,subject,condition,block,
/// position_in_block,disturbance` and one row per finger per trial (kTripodFingers order),
/// markers printed in the shortest form that reads back to the same doubles. `design_label` is how the
/// design is named in the first line (control characters shown as '?').
std::string format_trials_csv(const TrialDesign& design, std::span<const SynthesizedTrial> trials,
                              std::span<const AdaptedRotation> rotations,
                              std::string_view design_label);

/// Expected RMS 3-D distance to the mean contact of a tangent-plane Gaussian jitter of sd
/// `tangent_sd` per axis re-projected onto a sphere of radius r:
/// r sqrt(1 - c^2), c = E[cos theta] = integral_0^inf e^-y (1 + 2 sd^2 y / r^2)^(-1/2) dy.
/// (The distribution is symmetric about the nominal direction, so its mean contact lies on that
/// axis at s + r c u, and E|p - mean|^2 = r^2 - r^2 c^2.) Precondition: tangent_sd >= 0, r > 0.
double expected_rms_spread(double tangent_sd, double radius);

/// The tangent sd whose expected_rms_spread is `spread_mm` (bisection to full precision).
/// Precondition: 0 <= spread_mm < radius.
double tangent_jitter_sd(double spread_mm, double radius);

}  // namespace gwsweep
