// SYNTHETIC trials (jobs/trial_synthesis.hpp): the generator is a pure function of the design, it
// follows the protocol (counts, blocks, orders), its CSV reads back with the trials reader, the
// jitter gives the documented spread, adaptation moves the blocked trials by adaptation * delta_D
// and delta_D is the Q_w-minimising rotation of the scan; bad design files name file, line and
// field; the bundled data set is the one the bundled design generates.
#include "jobs/trial_synthesis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/formats/input_error.hpp"
#include "engine/formats/trials_csv.hpp"
#include "tests/support/file_bytes.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"

namespace gwsweep {
namespace {

namespace fs = std::filesystem;

const std::string kSource = GWSWEEP_SOURCE_DIR;
const std::string kDesign = kSource + "/examples/trials/reference_design.toml";
const std::string kBundledCsv = kSource + "/examples/trials/reference_trials.csv";
const std::string kObject = kSource + "/examples/objects/reference_apparatus.toml";
constexpr const char* kBundledLabel = "examples/trials/reference_design.toml";

// A design text around the reference apparatus: `subjects` (TOML array body), `trials` (the body
// of [trials]) and `extra` (further tables) are spliced in.
std::string design_text(const std::string& subjects, const std::string& trials,
                        const std::string& extra = "") {
  return "seed = 11\nobject = \"" + kObject + "\"\nsubjects = [\n" + subjects + "]\n[trials]\n" +
         trials + extra;
}

std::string subjects_like(int count, double spread, double azimuth = 180, double latitude = -20) {
  std::string out;
  for (int i = 0; i < count; ++i) {
    char line[160];
    std::snprintf(
        line, sizeof line,
        "  {name = \"P%d\", spread_mm = %g, thumb_azimuth_deg = %g, latitude_deg = %g},\n", i + 1,
        spread, azimuth, latitude);
    out += line;
  }
  return out;
}

using testing_support::file_bytes;
using testing_support::TempDir;

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

// The angle a - b wrapped into (-180, 180].
double angle_difference(double a, double b) {
  double d = std::remainder(a - b, 360.0);
  if (d <= -180.0) d += 360.0;
  return d;
}

// Circular mean (degrees) of the azimuths of `points` about the sphere's vertical axis.
double mean_azimuth(const std::vector<Vec3>& points, const Vec3& centre) {
  double c = 0.0, s = 0.0;
  for (const Vec3& p : points) {
    const double a = std::atan2(p[1] - centre[1], p[0] - centre[0]);
    c += std::cos(a);
    s += std::sin(a);
  }
  return degrees(std::atan2(s, c));
}

Vec3 mean_of(const std::vector<Vec3>& points) {
  Vec3 m = Vec3::Zero();
  for (const Vec3& p : points) m += p;
  return m / static_cast<double>(points.size());
}

// sqrt(mean |p - mean|^2): the finger's spread (docs/semantics.md section 9).
double rms_to_mean(const std::vector<Vec3>& points) {
  const Vec3 m = mean_of(points);
  double sum = 0.0;
  for (const Vec3& p : points) sum += (p - m).squaredNorm();
  return std::sqrt(sum / static_cast<double>(points.size()));
}

// ---------------------------------------------------------------------------------------------

TEST(TrialSynthesis, BundledDesignLoads) {
  const TrialDesign design = load_trial_design(kDesign);
  ASSERT_EQ(design.subjects.size(), 6u);
  EXPECT_EQ(design.trials_per_subject(), 80);
  EXPECT_EQ(design.blocked_blocks, 4);
  EXPECT_EQ(design.block_length, 10);
  EXPECT_EQ(design.random_trials, 40);
  ASSERT_EQ(design.disturbances.size(), 4u);
  EXPECT_EQ(design.disturbances[0].name, "D1");
  EXPECT_EQ(design.disturbances[3].name, "D4");
  EXPECT_DOUBLE_EQ(design.adaptation, 0.5);
  EXPECT_DOUBLE_EQ(design.marker_offset, 4.0);
  EXPECT_DOUBLE_EQ(design.mu, 0.5);
  EXPECT_EQ(design.eval.model.kind, ContactModelKind::pcwf);
  EXPECT_EQ(design.eval.model.edges, 8);
  EXPECT_EQ(design.eval.space.kind, SpaceKind::full6d);
  EXPECT_DOUBLE_EQ(design.eval.frame.torque_scale, 100.0);
  EXPECT_DOUBLE_EQ(design.subjects.front().spread_mm, 7.5);
  EXPECT_DOUBLE_EQ(design.subjects.back().spread_mm, 19.0);
}

TEST(TrialSynthesis, DefaultsOfOptionalKeys) {
  const TrialDesign design = parse_trial_design(
      design_text("  {name = \"A\", spread_mm = 5},\n", "adaptation = 0.25\n"), "design.toml");
  EXPECT_EQ(design.blocked_blocks, 4);
  EXPECT_EQ(design.block_length, 10);
  EXPECT_EQ(design.random_trials, 40);
  EXPECT_EQ(design.order, TrialOrder::blocked_first);
  ASSERT_EQ(design.disturbances.size(), 4u);  // every set of the object, in file order
  EXPECT_EQ(design.disturbances[1].name, "D2");
  EXPECT_DOUBLE_EQ(design.marker_offset, 4.0);
  EXPECT_DOUBLE_EQ(design.finger_spacing_deg, 120.0);
  EXPECT_DOUBLE_EQ(design.mu, 0.5);
  EXPECT_DOUBLE_EQ(design.subjects[0].thumb_azimuth_deg, 180.0);
  EXPECT_DOUBLE_EQ(design.subjects[0].latitude_deg, -20.0);
  EXPECT_EQ(design.eval.model.kind, ContactModelKind::pcwf);
  EXPECT_EQ(design.eval.space.kind, SpaceKind::full6d);
}

TEST(TrialSynthesis, TwoRunsAreByteIdenticalAndTheSeedMatters) {
  const TrialDesign a = load_trial_design(kDesign);
  const TrialDesign b = load_trial_design(kDesign);
  const std::vector<AdaptedRotation> ra = adapted_rotations(a);
  const std::vector<AdaptedRotation> rb = adapted_rotations(b);
  const std::string first = format_trials_csv(a, synthesize_trials(a, ra), ra, kBundledLabel);
  const std::string second = format_trials_csv(b, synthesize_trials(b, rb), rb, kBundledLabel);
  EXPECT_EQ(first, second);
  EXPECT_GT(first.size(), 480u * 3u * 40u);

  TrialDesign reseeded = load_trial_design(kDesign);
  reseeded.seed += 1;
  const std::string third =
      format_trials_csv(reseeded, synthesize_trials(reseeded, ra), ra, kBundledLabel);
  EXPECT_NE(first, third);
}

TEST(TrialSynthesis, ProtocolCountsOfTheBundledDesign) {
  const TrialDesign design = load_trial_design(kDesign);
  const std::vector<AdaptedRotation> rotations = adapted_rotations(design);
  const std::vector<SynthesizedTrial> trials = synthesize_trials(design, rotations);
  ASSERT_EQ(trials.size(), 480u);
  std::set<std::vector<std::size_t>> block_orders;
  for (std::size_t s = 0; s < 6; ++s) {
    const std::string name = design.subjects[s].name;
    std::vector<const SynthesizedTrial*> mine;
    for (const SynthesizedTrial& t : trials)
      if (t.subject == s) mine.push_back(&t);
    ASSERT_EQ(mine.size(), 80u) << name;
    // Presentation order: ids NAME_t01 .. NAME_t80, contiguous.
    for (std::size_t i = 0; i < 80; ++i) {
      EXPECT_EQ(mine[i], &trials[s * 80 + i]);
      char id[32];
      std::snprintf(id, sizeof id, "%s_t%02zu", name.c_str(), i + 1);
      EXPECT_EQ(mine[i]->id, id);
      EXPECT_EQ(mine[i]->number, static_cast<int>(i + 1));
    }
    // order = "alternate": S1, S3, S5 blocked first; S2, S4, S6 random first.
    const TrialCondition first = s % 2 == 0 ? TrialCondition::blocked : TrialCondition::random;
    for (std::size_t i = 0; i < 80; ++i) {
      EXPECT_EQ(mine[i]->condition == first, i < 40) << name << " trial " << i + 1;
    }
    // Blocked: 4 blocks of 10 in order, one disturbance each, each disturbance heading one block.
    std::vector<std::size_t> block_disturbance;
    std::map<std::size_t, int> random_count;
    int blocked_seen = 0, random_seen = 0;
    for (const SynthesizedTrial* t : mine) {
      if (t->condition == TrialCondition::blocked) {
        EXPECT_EQ(t->block, blocked_seen / 10 + 1);
        EXPECT_EQ(t->position_in_block, blocked_seen % 10 + 1);
        if (t->position_in_block == 1) {
          block_disturbance.push_back(t->disturbance);
          EXPECT_EQ(t->rotation_deg, 0.0) << "the first trial of a block is nominal";
        } else {
          EXPECT_EQ(t->disturbance, block_disturbance.back());
          EXPECT_EQ(t->rotation_deg, 0.5 * rotations[s * 4 + t->disturbance].delta_deg);
        }
        ++blocked_seen;
      } else {
        EXPECT_EQ(t->block, 0);
        EXPECT_EQ(t->position_in_block, ++random_seen);
        EXPECT_EQ(t->rotation_deg, 0.0) << "random trials are nominal";
        ++random_count[t->disturbance];
      }
    }
    EXPECT_EQ(blocked_seen, 40);
    EXPECT_EQ(random_seen, 40);
    ASSERT_EQ(block_disturbance.size(), 4u);
    EXPECT_EQ(std::set<std::size_t>(block_disturbance.begin(), block_disturbance.end()).size(), 4u)
        << name << ": the blocks' disturbances are a permutation of D1..D4";
    block_orders.insert(block_disturbance);
    ASSERT_EQ(random_count.size(), 4u);
    for (const auto& [d, count] : random_count) EXPECT_EQ(count, 10) << name << " D" << d + 1;
    // The random trials' disturbances do change from trial to trial (not sorted runs of 10).
    int changes = 0;
    for (std::size_t i = 1; i < 80; ++i) {
      if (mine[i]->condition == TrialCondition::random &&
          mine[i - 1]->condition == TrialCondition::random &&
          mine[i]->disturbance != mine[i - 1]->disturbance)
        ++changes;
    }
    EXPECT_GT(changes, 15) << name;
  }
  EXPECT_GT(block_orders.size(), 1u) << "each subject gets its own block order";
}

TEST(TrialSynthesis, OrdersBlockedFirstAndRandomFirst) {
  for (const std::string order : {"blocked_first", "random_first"}) {
    const TrialDesign design =
        parse_trial_design(design_text(subjects_like(2, 5.0),
                                       "blocked_blocks = 2\nblock_length = 3\nrandom_trials = 4\n"
                                       "disturbances = [\"D2\", \"D3\"]\norder = \"" +
                                           order + "\"\nadaptation = 1\n"),
                           "design.toml");
    const std::vector<SynthesizedTrial> trials = synthesize_trials(design);
    ASSERT_EQ(trials.size(), 20u);
    for (const SynthesizedTrial& t : trials) {
      const bool early = t.number <= (order == "blocked_first" ? 6 : 4);
      EXPECT_EQ(t.condition == TrialCondition::blocked, order == "blocked_first" ? early : !early)
          << order << " " << t.id;
      EXPECT_TRUE(design.disturbances[t.disturbance].name == "D2" ||
                  design.disturbances[t.disturbance].name == "D3");
    }
    EXPECT_EQ(trials[9].id, "P1_t10");
    EXPECT_EQ(trials[10].id, "P2_t01");
  }
}

TEST(TrialSynthesis, CsvReadsBackWithTheTrialsReader) {
  const TrialDesign design = load_trial_design(kDesign);
  const std::vector<AdaptedRotation> rotations = adapted_rotations(design);
  const std::vector<SynthesizedTrial> trials = synthesize_trials(design, rotations);
  const std::string csv = format_trials_csv(design, trials, rotations, "some/design.toml");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "# SYNTHETIC trials generated by gwsweep synthesize-trials from some/design.toml "
            "(seed 20090512): not recorded data");
  EXPECT_NE(csv.find("\ntrial,finger,mx,my,mz,subject,condition,block,position_in_block,"
                     "disturbance\n"),
            std::string::npos);

  TempDir dir;
  const fs::path path = dir.path() / "trials.csv";
  std::ofstream(path, std::ios::binary) << csv;
  const TrialsFile file = read_trials_csv(path);
  EXPECT_EQ(file.factor_names, (std::vector<std::string>{"subject", "condition", "block",
                                                         "position_in_block", "disturbance"}));
  EXPECT_EQ(file.fingers, (std::vector<std::string>{"thumb", "index", "middle"}));
  ASSERT_EQ(file.trials.size(), trials.size());
  EXPECT_NO_THROW(require_factor_values(file, "disturbance", {"D1", "D2", "D3", "D4"}));
  EXPECT_NO_THROW(require_factor_values(file, "condition", {"blocked", "random"}));
  const SphereSurface& sphere = design.sphere();
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const SynthesizedTrial& t = trials[i];
    const TrialRecord& r = file.trials[i];
    EXPECT_EQ(r.id, t.id);
    ASSERT_EQ(r.factors.size(), 5u);
    EXPECT_EQ(r.factors[0], design.subjects[t.subject].name);
    EXPECT_EQ(r.factors[1], trial_condition_name(t.condition));
    EXPECT_EQ(r.factors[2], std::to_string(t.block));
    EXPECT_EQ(r.factors[3], std::to_string(t.position_in_block));
    EXPECT_EQ(r.factors[4], design.disturbances[t.disturbance].name);
    ASSERT_EQ(r.fingers.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(r.fingers[k].marker, t.fingers[k].marker) << t.id << " reads back exactly";
      // The contact is on the sphere; the marker 4 mm outside it, radially.
      EXPECT_NEAR((t.fingers[k].contact - sphere.center).norm(), sphere.radius, 1e-9);
      EXPECT_NEAR((r.fingers[k].marker - sphere.center).norm(), sphere.radius + 4.0, 1e-9);
      const Vec3 outward = (t.fingers[k].contact - sphere.center).normalized();
      EXPECT_LT((t.fingers[k].marker - t.fingers[k].contact - 4.0 * outward).norm(), 1e-9);
    }
  }
}

TEST(TrialSynthesis, BundledCsvIsWhatTheBundledDesignGenerates) {
  const TrialDesign design = load_trial_design(kDesign);
  const std::vector<AdaptedRotation> rotations = adapted_rotations(design);
  const std::vector<SynthesizedTrial> trials = synthesize_trials(design, rotations);
  const std::string expected = format_trials_csv(design, trials, rotations, kBundledLabel);
  const std::string bundled = file_bytes(kBundledCsv);
  ASSERT_FALSE(bundled.empty()) << kBundledCsv;
  // Regenerate with: gwsweep synthesize-trials examples/trials/reference_design.toml
  //                    --out examples/trials/reference_trials.csv   (from the repository root)
  EXPECT_EQ(bundled.substr(0, bundled.find('\n')), expected.substr(0, expected.find('\n')));
  // The values: exact on this platform; another C library's sin/cos/log may move the last bits.
  const TrialsFile file = read_trials_csv(kBundledCsv);
  ASSERT_EQ(file.trials.size(), trials.size());
  for (std::size_t i = 0; i < trials.size(); ++i) {
    EXPECT_EQ(file.trials[i].id, trials[i].id);
    EXPECT_EQ(file.trials[i].factors[4], design.disturbances[trials[i].disturbance].name);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_LT((file.trials[i].fingers[k].marker - trials[i].fingers[k].marker).norm(), 1e-9)
          << trials[i].id;
    }
  }
}

TEST(TrialSynthesis, CalibratedTangentSdGivesTheSpreadExactly) {
  for (double spread : {0.5, 7.5, 10.0, 19.0, 20.0}) {
    const double sd = tangent_jitter_sd(spread, 40.0);
    EXPECT_NEAR(expected_rms_spread(sd, 40.0), spread, 1e-9 * spread) << spread;
    EXPECT_GT(sd, spread / std::sqrt(2.0)) << "re-projection shrinks the spread: sd is larger";
  }
  // Small spreads: the tangent plane is the sphere, sd -> spread / sqrt 2.
  EXPECT_NEAR(tangent_jitter_sd(0.01, 40.0), 0.01 / std::sqrt(2.0), 1e-9);
  EXPECT_EQ(tangent_jitter_sd(0.0, 40.0), 0.0);
  // The uncalibrated rule would be visibly short (the numbers the header states).
  EXPECT_NEAR(expected_rms_spread(10.0 / std::sqrt(2.0), 40.0), 9.514, 1e-3);
  EXPECT_NEAR(expected_rms_spread(19.0 / std::sqrt(2.0), 40.0), 16.344, 1e-3);
}

TEST(TrialSynthesis, MeasuredSpreadOfManyNominalTrialsIsSpreadMm) {
  // 4 subjects with the same nominal tripod x 500 random (nominal) trials = 2000 per finger.
  for (double spread : {10.0, 19.0}) {
    const TrialDesign design = parse_trial_design(
        design_text(subjects_like(4, spread),
                    "blocked_blocks = 0\nrandom_trials = 500\ndisturbances = [\"D4\"]\n"
                    "adaptation = 0\n"),
        "design.toml");
    const std::vector<SynthesizedTrial> trials = synthesize_trials(design);
    ASSERT_EQ(trials.size(), 2000u);
    for (std::size_t k = 0; k < 3; ++k) {
      std::vector<Vec3> contacts;
      for (const SynthesizedTrial& t : trials) contacts.push_back(t.fingers[k].contact);
      const double measured = rms_to_mean(contacts);
      EXPECT_NEAR(measured, spread, 0.05 * spread) << kTripodFingers[k] << " at " << spread;
      // The mean contact lies on the nominal direction (inside the sphere: an average of points
      // on it).
      const Vec3 nominal =
          tripod_contacts(design, design.subjects[0], 0.0)[k].point - design.sphere().center;
      const Vec3 mean = mean_of(contacts) - design.sphere().center;
      EXPECT_LT(mean.normalized().cross(nominal.normalized()).norm(), 0.02);
    }
  }
}

// One subject, long blocks: the mean contacts of the blocked trials after the first.
struct BlockedMeans {
  TrialDesign design;
  std::vector<AdaptedRotation> rotations;
  std::vector<SynthesizedTrial> trials;
};

BlockedMeans long_blocks(double adaptation, double spread) {
  char trials[256];
  std::snprintf(trials, sizeof trials,
                "blocked_blocks = 4\nblock_length = 100\nrandom_trials = 400\nadaptation = %g\n",
                adaptation);
  BlockedMeans out{
      parse_trial_design(design_text(subjects_like(1, spread), trials), "design.toml"), {}, {}};
  out.rotations = adapted_rotations(out.design);
  out.trials = synthesize_trials(out.design, out.rotations);
  return out;
}

TEST(TrialSynthesis, AdaptationZeroLeavesBlockedTrialsDistributedAsNominal) {
  const BlockedMeans zero = long_blocks(0.0, 5.0);
  const BlockedMeans full = long_blocks(1.0, 5.0);
  for (const SynthesizedTrial& t : zero.trials) EXPECT_EQ(t.rotation_deg, 0.0) << t.id;
  for (std::size_t k = 0; k < 3; ++k) {
    std::vector<Vec3> blocked, random, blocked_full;
    for (std::size_t i = 0; i < zero.trials.size(); ++i) {
      const SynthesizedTrial& t = zero.trials[i];
      if (t.condition == TrialCondition::random) {
        random.push_back(t.fingers[k].contact);
        // Jitter does not depend on adaptation: the random trials are the same draws.
        EXPECT_EQ(full.trials[i].fingers[k].contact, t.fingers[k].contact);
      } else if (t.position_in_block > 1) {
        blocked.push_back(t.fingers[k].contact);
        blocked_full.push_back(full.trials[i].fingers[k].contact);
      }
    }
    ASSERT_EQ(blocked.size(), 396u);
    ASSERT_EQ(random.size(), 400u);
    // Same mean within noise: per axis sd about 5/sqrt(3) mm, so the difference of two means of
    // ~400 has sd about 0.2 mm per axis.
    EXPECT_LT((mean_of(blocked) - mean_of(random)).norm(), 1.0) << kTripodFingers[k];
    EXPECT_NEAR(rms_to_mean(blocked), rms_to_mean(random), 0.75) << kTripodFingers[k];
    // With adaptation 1 the same trials have moved far (the tripod turns by up to 60 degrees).
    EXPECT_GT((mean_of(blocked_full) - mean_of(random)).norm(), 5.0) << kTripodFingers[k];
  }
}

TEST(TrialSynthesis, AdaptationMovesBlockedMeanAzimuthByAdaptationTimesDelta) {
  for (double adaptation : {1.0, 0.5}) {
    const BlockedMeans run = long_blocks(adaptation, 3.0);
    const TrialDesign& design = run.design;
    const Vec3 centre = design.sphere().center;
    for (std::size_t d = 0; d < design.disturbances.size(); ++d) {
      const double delta = run.rotations[d].delta_deg;
      for (std::size_t k = 0; k < 3; ++k) {
        std::vector<Vec3> later, first;
        for (const SynthesizedTrial& t : run.trials) {
          if (t.condition != TrialCondition::blocked || t.disturbance != d) continue;
          (t.position_in_block == 1 ? first : later).push_back(t.fingers[k].contact);
        }
        ASSERT_EQ(later.size(), 99u);
        const double nominal =
            mean_azimuth({tripod_contacts(design, design.subjects[0], 0.0)[k].point}, centre);
        // Per trial the azimuth's sd is about 2.2 / 37.6 rad = 3.4 degrees: 0.34 for the mean.
        EXPECT_NEAR(angle_difference(mean_azimuth(later, centre), nominal), adaptation * delta, 1.5)
            << design.disturbances[d].name << " " << kTripodFingers[k] << " adaptation "
            << adaptation;
        ASSERT_EQ(first.size(), 1u);
        EXPECT_NEAR(angle_difference(mean_azimuth(first, centre), nominal), 0.0, 15.0);
      }
    }
    // The torques of D1..D3 need a turn of the tripod; the test would not see a missing rotation
    // otherwise.
    for (std::size_t d = 0; d < 3; ++d) EXPECT_GT(std::abs(run.rotations[d].delta_deg), 20.0);
  }
}

TEST(TrialSynthesis, DeltaIsTheScanMinimumAndLowersQw) {
  const TrialDesign design = load_trial_design(kDesign);
  const std::vector<AdaptedRotation> rotations = adapted_rotations(design);
  ASSERT_EQ(rotations.size(), 24u);
  GraspEvaluator evaluator(design.eval, design.disturbances);
  std::vector<double> q(design.disturbances.size());
  for (std::size_t s = 0; s < design.subjects.size(); ++s) {
    // An independent scan of Q_w over the rotations.
    std::vector<std::vector<double>> scan;
    for (int delta = -180; delta < 180; delta += 2) {
      evaluator.evaluate(tripod_contacts(design, design.subjects[s], delta), q);
      scan.push_back(q);
    }
    for (std::size_t d = 0; d < design.disturbances.size(); ++d) {
      const AdaptedRotation& r = rotations[s * design.disturbances.size() + d];
      EXPECT_EQ(r.subject, s);
      EXPECT_EQ(r.disturbance, d);
      EXPECT_LE(r.q_w_adapted, r.q_w_nominal);
      EXPECT_TRUE(std::isfinite(r.q_w_adapted));
      EXPECT_EQ(std::fmod(r.delta_deg, 2.0), 0.0);
      EXPECT_EQ(scan[90][d], r.q_w_nominal);  // delta = 0
      const auto at = static_cast<std::size_t>((r.delta_deg + 180.0) / 2.0);
      EXPECT_EQ(scan[at][d], r.q_w_adapted);
      for (std::size_t i = 0; i < scan.size(); ++i) {
        const double delta = -180.0 + 2.0 * static_cast<double>(i);
        EXPECT_GE(scan[i][d], r.q_w_adapted * (1.0 - 1e-9)) << "delta " << delta;
        // No rotation as good (within the tie tolerance) is smaller.
        if (scan[i][d] <= r.q_w_adapted * (1.0 + 1e-9)) {
          EXPECT_GE(std::abs(delta), std::abs(r.delta_deg));
        }
      }
      // The equilateral tripod is 3-fold symmetric: the tie rule keeps the turn within 60 degrees.
      EXPECT_LE(std::abs(r.delta_deg), 60.0);
    }
  }
  // The adapted tripod, fully applied, resists the torque disturbances with clearly less force.
  for (std::size_t s = 0; s < design.subjects.size(); ++s) {
    for (std::size_t d = 0; d < 3; ++d) {
      const AdaptedRotation& r = rotations[s * 4 + d];
      EXPECT_LT(r.q_w_adapted, 0.9 * r.q_w_nominal) << "S" << s + 1 << " D" << d + 1;
    }
  }
}

TEST(TrialSynthesis, RotationIsATurnAboutTheVerticalAxis) {
  const TrialDesign design = load_trial_design(kDesign);
  const TrialSubject& subject = design.subjects[2];
  const std::array<Contact, 3> nominal = tripod_contacts(design, subject, 0.0);
  const std::array<Contact, 3> turned = tripod_contacts(design, subject, 30.0);
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  Eigen::Matrix3d rz;
  rz << c, -s, 0, s, c, 0, 0, 0, 1;
  const Vec3 centre = design.sphere().center;
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_LT((rz * (nominal[k].point - centre) + centre - turned[k].point).norm(), 1e-12);
    EXPECT_LT((nominal[k].normal + (nominal[k].point - centre) / 40.0).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(nominal[k].mu, 0.5);
    EXPECT_NEAR(degrees(std::asin((nominal[k].point - centre)[2] / 40.0)), subject.latitude_deg,
                1e-12);
  }
  // Thumb at its azimuth, index at thumb + 180 - 60, middle at thumb + 180 + 60.
  const double thumb = subject.thumb_azimuth_deg;
  const double expected[3] = {thumb, thumb + 120.0, thumb + 240.0};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(angle_difference(mean_azimuth({nominal[k].point}, centre), expected[k]), 0.0, 1e-9);
  }
}

// ---------------------------------------------------------------------------------------------
// Bad design files: one line FILE:LINE: field 'KEY': problem.

struct BadCase {
  const char* name;
  std::string text;
  std::string expected;      ///< the whole message after "design.toml:"
  bool prefix_only = false;  ///< `expected` is only the start of the message
};

std::string valid_trials(const std::string& extra = "") {
  return "disturbances = [\"D1\", \"D2\", \"D3\", \"D4\"]\nadaptation = 0.5\n" + extra;
}

std::string one_subject(const std::string& fields = "spread_mm = 8") {
  return "  {name = \"A\", " + fields + "},\n";
}

class BadDesign : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadDesign, NamesFileLineAndField) {
  const BadCase& c = GetParam();
  try {
    parse_trial_design(c.text, "design.toml");
    FAIL() << "accepted:\n" << c.text;
  } catch (const InputError& e) {
    const std::string message = e.what();
    const std::string expected = "design.toml:" + c.expected;
    EXPECT_EQ(c.prefix_only ? message.substr(0, expected.size()) : message, expected) << c.text;
  }
}

// Line numbers of design_text: 1 seed, 2 object, 3 "subjects = [", 4.. the subjects, then "]",
// "[trials]" and the [trials] body.
INSTANTIATE_TEST_SUITE_P(
    TrialSynthesis, BadDesign,
    ::testing::Values(
        BadCase{"unknown_top_key", "colour = 3\n" + design_text(one_subject(), valid_trials()),
                "1: field 'colour': unknown key (expected one of: seed, object, marker_offset, "
                "finger_spacing_deg, subjects, trials, contact, space)"},
        BadCase{"unknown_trials_key", design_text(one_subject(), valid_trials("blocks = 3\n")),
                "9: field 'trials.blocks': unknown key (expected one of: blocked_blocks, "
                "block_length, random_trials, disturbances, order, adaptation)"},
        BadCase{"unknown_subject_key",
                design_text(one_subject("spread_mm = 8, age = 30"), valid_trials()),
                "4: field 'subjects[0].age': unknown key (expected one of: name, spread_mm, "
                "thumb_azimuth_deg, latitude_deg)"},
        BadCase{
            "missing_seed",
            design_text(one_subject(), valid_trials()).substr(std::string("seed = 11\n").size()),
            "1: field 'seed': missing required key"},
        BadCase{"negative_seed",
                "seed = -1\n" + design_text(one_subject(), valid_trials()).substr(10),
                "1: field 'seed': must be in [0, 9223372036854775807], got -1"},
        BadCase{"adaptation_above_one",
                design_text(one_subject(), "disturbances = [\"D1\"]\nadaptation = 1.5\n"),
                "8: field 'trials.adaptation': must be in [0, 1], got 1.5"},
        BadCase{"adaptation_negative", design_text(one_subject(), "adaptation = -0.1\n"),
                "7: field 'trials.adaptation': must be in [0, 1], got -0.1"},
        BadCase{"adaptation_missing", design_text(one_subject(), "order = \"alternate\"\n"),
                "6: field 'trials.adaptation': missing required key"},
        BadCase{"unknown_disturbance",
                design_text(one_subject(), "disturbances = [\"D1\",\n  \"D9\"]\nadaptation = 0\n"),
                "8: field 'trials.disturbances[1]': no disturbance 'D9' in " + kObject +
                    " (it has: D1, D2, D3, D4)"},
        BadCase{"repeated_disturbance",
                design_text(one_subject(), "disturbances = [\"D1\", \"D1\"]\nadaptation = 0\n"),
                "7: field 'trials.disturbances[1]': disturbance 'D1' appears twice"},
        BadCase{"negative_spread", design_text(one_subject("spread_mm = -1"), valid_trials()),
                "4: field 'subjects[0].spread_mm': must be >= 0, got -1"},
        BadCase{"spread_above_half_radius",
                design_text(one_subject("spread_mm = 25"), valid_trials()),
                "4: field 'subjects[0].spread_mm': must be at most half the sphere's radius (20 "
                "mm), got 25"},
        BadCase{"missing_spread", design_text(one_subject("thumb_azimuth_deg = 0"), valid_trials()),
                "4: field 'subjects[0].spread_mm': missing required key"},
        BadCase{
            "latitude_at_pole",
            design_text(one_subject() + "  {name = \"B\", spread_mm = 1, latitude_deg = -90},\n",
                        valid_trials()),
            "5: field 'subjects[1].latitude_deg': must be in (-90, 90), got -90"},
        BadCase{"repeated_subject", design_text(one_subject() + one_subject(), valid_trials()),
                "5: field 'subjects[1].name': subject 'A' appears twice"},
        BadCase{"bad_subject_name",
                design_text("  {name = \"A,B\", spread_mm = 1},\n", valid_trials()),
                "4: field 'subjects[0].name': must be 1 to 64 characters among A-Z a-z 0-9 _ -, "
                "got 'A,B'"},
        BadCase{"no_subjects", design_text("", valid_trials()),
                "3: field 'subjects': must list at least one subject"},
        BadCase{"bad_order", design_text(one_subject(), valid_trials("order = \"shuffled\"\n")),
                "9: field 'trials.order': must be \"blocked_first\", \"random_first\" or "
                "\"alternate\", got 'shuffled'"},
        BadCase{"blocks_not_divisible",
                design_text(one_subject(), valid_trials("blocked_blocks = 6\n")),
                "9: field 'trials.blocked_blocks': must be a multiple of the number of "
                "disturbances (4), got 6"},
        BadCase{"random_not_divisible",
                design_text(one_subject(), valid_trials("random_trials = 42\n")),
                "9: field 'trials.random_trials': must be a multiple of the number of "
                "disturbances (4), got 42"},
        BadCase{"too_many_trials", design_text(one_subject(), valid_trials("block_length = 300\n")),
                "6: field 'trials': blocked_blocks * block_length + random_trials must be in [1, "
                "999], got 1240"},
        BadCase{"spacing_zero",
                "finger_spacing_deg = 0\n" + design_text(one_subject(), valid_trials()),
                "1: field 'finger_spacing_deg': must be in (0, 360), got 0"},
        BadCase{"negative_marker_offset",
                "marker_offset = -4\n" + design_text(one_subject(), valid_trials()),
                "1: field 'marker_offset': must be >= 0, got -4"},
        BadCase{"negative_mu", design_text(one_subject(), valid_trials(), "[contact]\nmu = -0.5\n"),
                "10: field 'contact.mu': must be >= 0, got -0.5"},
        BadCase{"edges_too_few",
                design_text(one_subject(), valid_trials(), "[contact]\nedges = 2\n"),
                "10: field 'contact.edges': must be in [3, 256], got 2"},
        BadCase{"bad_space", design_text(one_subject(), valid_trials(), "[space]\nkind = \"7d\"\n"),
                "10: field 'space.kind': must be \"6d\", \"slice\" or \"projection\""},
        BadCase{"object_not_a_sphere",
                "seed = 1\nobject = \"" + kSource + "/examples/objects/rounded_box.toml\"\n" +
                    "subjects = [\n" + one_subject() + "]\n[trials]\nadaptation = 0\n",
                "2: field 'object': the surface of " + kSource +
                    "/examples/objects/rounded_box.toml must be a sphere (tripods are placed by "
                    "azimuth and latitude on it)"},
        BadCase{"missing_object_file", "seed = 1\nobject = \"no/such/object.toml\"\n",
                "2: field 'object': no such file: no/such/object.toml"},
        // Found by fuzzing (std::filesystem::exists threw filesystem_error: std::terminate).
        BadCase{"object_name_too_long", "seed = 1\nobject = \"" + std::string(300, 'a') + "\"\n",
                "2: field 'object': the file name is too long: " + std::string(300, 'a')},
        BadCase{"object_is_a_directory", "seed = 1\nobject = \".\"\n",
                "2: field 'object': it is a directory, not a file: ."},
        BadCase{"object_with_a_nul_byte",
                "seed = 1\nobject = \"" + kSource + "/examples/objects/sphere.toml\\u0000\"\n",
                "2: field 'object': the path holds a NUL byte: " + kSource +
                    "/examples/objects/sphere.toml\\x00"},
        BadCase{"invalid_toml", "seed = = 1\n", "1: invalid TOML: ", true}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

TEST(TrialSynthesis, UnreadableDesignFileIsAnInputError) {
  try {
    load_trial_design("/no/such/design.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/no/such/design.toml: cannot open design file: no such file");
  }
  // A directory is named as one, not parsed as an empty design.
  try {
    load_trial_design(fs::temp_directory_path());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("design file: it is a directory"), std::string::npos)
        << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// The subcommand, end to end (runs once cli/main.cpp registers add_synthesize_command).

using testing_support::ProcessResult;
using testing_support::run_gwsweep;

// Whether the built gwsweep has the subcommand (an unknown one gets the program's own --help).
bool has_synthesize_command(const fs::path& dir) {
  if (!fs::exists(GWSWEEP_BINARY)) return false;
  const ProcessResult help = run_gwsweep("synthesize-trials --help", dir);
  return help.status == 0 && help.out.find("Usage: gwsweep synthesize-trials") != std::string::npos;
}

TEST(TrialSynthesisCli, WritesTheSameFileAsTheLibrary) {
  TempDir dir;
  if (!has_synthesize_command(dir.path())) {
    GTEST_SKIP() << "gwsweep has no synthesize-trials subcommand (not registered in cli/main.cpp)";
  }
  const fs::path csv = dir.path() / "trials.csv";
  const ProcessResult run =
      run_gwsweep("synthesize-trials " + kDesign + " --out " + csv.string(), dir.path());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "");
  const TrialDesign design = load_trial_design(kDesign);
  const std::vector<AdaptedRotation> rotations = adapted_rotations(design);
  const std::string expected =
      format_trials_csv(design, synthesize_trials(design, rotations), rotations, kDesign);
  EXPECT_EQ(file_bytes(csv), expected);
  // '-' (the default) is standard output.
  const ProcessResult to_stdout =
      run_gwsweep("synthesize-trials " + kDesign + " --out -", dir.path());
  ASSERT_EQ(to_stdout.status, 0) << to_stdout.err;
  EXPECT_EQ(to_stdout.out, expected);
}

TEST(TrialSynthesisCli, BadDesignIsOneErrorLineAndNoOutput) {
  TempDir dir;
  if (!has_synthesize_command(dir.path())) {
    GTEST_SKIP() << "gwsweep has no synthesize-trials subcommand (not registered in cli/main.cpp)";
  }
  const fs::path design = dir.path() / "bad.toml";
  std::ofstream(design) << design_text(one_subject("spread_mm = -2"), valid_trials());
  const fs::path csv = dir.path() / "trials.csv";
  const ProcessResult run =
      run_gwsweep("synthesize-trials " + design.string() + " --out " + csv.string(), dir.path());
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err, "gwsweep: error: " + design.string() +
                         ":4: field 'subjects[0].spread_mm': must be >= 0, got -2\n");
  EXPECT_FALSE(fs::exists(csv));
  // A directory as --out is refused before any work.
  const ProcessResult dir_out =
      run_gwsweep("synthesize-trials " + kDesign + " --out " + dir.path().string(), dir.path());
  EXPECT_EQ(dir_out.status, 1);
  EXPECT_NE(dir_out.err.find("cannot write"), std::string::npos) << dir_out.err;
}

}  // namespace
}  // namespace gwsweep
