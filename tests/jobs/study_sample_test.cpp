// Drawing one sample of a study (jobs/study_sample.hpp): draw_sample is a pure function of
// (spec, index), whatever was drawn before into the same DrawnSample; trial_sample indexes
// trial-major within a grid point; marker noise of sigma 0 gives the projection of the nominal
// marker; swept mu is fixed for every finger.
#include "jobs/study_sample.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "jobs/study_spec.hpp"

namespace gwsweep {
namespace {

const std::string kSource = GWSWEEP_SOURCE_DIR;

const std::string kMarkers =
    "[grasp]\nmarkers = [{finger = \"thumb\", position = [-41.35, 0, -15.05]},\n"
    "  {finger = \"index\", position = [20.67, 35.81, -15.05]},\n"
    "  {finger = \"middle\", position = [20.67, -35.81, -15.05]}]\n";

StudySpec marker_study(const std::string& sweep, bool mu_drawn = true) {
  const std::string text =
      "seed = 5\nobject = \"" + kSource +
      "/examples/objects/reference_apparatus.toml\"\n"
      "samples_per_point = 4\n" +
      kMarkers +
      "[disturbances]\nnames = [\"D1\", \"D4\"]\n"
      "[disturbances.random.R2]\nsites = [\"bin0\", \"bin1\", \"bin2\", \"bin3\", \"bin4\"]\n"
      "count = 3\nmass_g = 100\n"
      "[perturb]\nmass_rel_sd = 0.1\n" +
      (mu_drawn ? "mu = {dist = \"uniform\", lo = 0.3, hi = 0.9}\n" : "") + sweep;
  return parse_study_spec(text, kSource + "/examples/studies/sample_test.toml");
}

StudySpec trials_study(int replicates) {
  const std::string text =
      "seed = 7\nobject = \"" + kSource +
      "/examples/objects/reference_apparatus.toml\"\n"
      "[grasp]\ntrials = \"" +
      kSource + "/examples/trials/tiny_trials.csv\"\nreplicates = " + std::to_string(replicates) +
      "\n[sweep]\nmarker_sigma = [0, 1, 3]\n";
  return parse_study_spec(text, kSource + "/examples/studies/sample_trials_test.toml");
}

void expect_same(const DrawnSample& a, const DrawnSample& b) {
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.grid.index, b.grid.index);
  EXPECT_EQ(a.trial.trial, b.trial.trial);
  EXPECT_EQ(a.trial.replicate, b.trial.replicate);
  EXPECT_EQ(a.mu, b.mu);
  EXPECT_EQ(a.masses_g, b.masses_g);
  EXPECT_EQ(a.bins, b.bins);
  EXPECT_EQ(a.status, b.status);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    EXPECT_EQ(a.contacts[i].point, b.contacts[i].point);
    EXPECT_EQ(a.contacts[i].normal, b.contacts[i].normal);
    EXPECT_EQ(a.contacts[i].mu, b.contacts[i].mu);
  }
}

TEST(StudySample, DrawSampleIsAPureFunctionOfSpecAndIndex) {
  const StudySpec spec = marker_study("[sweep]\nmarker_sigma = [0, 2]\n");
  ASSERT_EQ(spec.total_samples(), 8u);
  // Fresh draws against draws into one reused sample, in a scrambled order.
  DrawnSample reused;
  for (std::uint64_t index : {7u, 0u, 3u, 3u, 5u, 1u, 6u, 2u, 4u}) {
    DrawnSample fresh;
    draw_sample(spec, index, fresh);
    draw_sample(spec, index, reused);
    SCOPED_TRACE("index " + std::to_string(index));
    expect_same(fresh, reused);
    EXPECT_EQ(fresh.index, index);
    EXPECT_EQ(fresh.grid.index, index / spec.samples_per_point);
  }
  // A second spec parsed from the same text draws the same samples.
  const StudySpec again = marker_study("[sweep]\nmarker_sigma = [0, 2]\n");
  DrawnSample a, b;
  draw_sample(spec, 6, a);
  draw_sample(again, 6, b);
  expect_same(a, b);
  // Different indices draw different numbers.
  DrawnSample c;
  draw_sample(spec, 5, c);
  EXPECT_NE(a.mu, c.mu);
  EXPECT_NE(a.masses_g, c.masses_g);
}

TEST(StudySample, RandomBinsAreDistinctIncreasingCandidates) {
  const StudySpec spec = marker_study("");
  DrawnSample s;
  for (std::uint64_t i = 0; i < spec.total_samples(); ++i) {
    draw_sample(spec, i, s);
    ASSERT_EQ(s.bins.size(), 3u);
    EXPECT_TRUE(s.bins[0].empty());
    EXPECT_TRUE(s.bins[1].empty());
    ASSERT_EQ(s.bins[2].size(), 3u);
    EXPECT_TRUE(std::is_sorted(s.bins[2].begin(), s.bins[2].end()));
    EXPECT_EQ(std::set<int>(s.bins[2].begin(), s.bins[2].end()).size(), 3u);
    for (int k : s.bins[2]) {
      EXPECT_GE(k, 0);
      EXPECT_LT(k, 5);
    }
    for (double m : s.masses_g) EXPECT_GT(m, 0.0);
  }
}

TEST(StudySample, MarkerSigmaZeroGivesTheNominalProjection) {
  const StudySpec spec = marker_study("[sweep]\nmarker_sigma = [0, 2]\n");
  DrawnSample s;
  for (std::uint64_t i = 0; i < spec.total_samples(); ++i) {
    draw_sample(spec, i, s);
    ASSERT_EQ(s.status, SampleStatus::ok);
    const bool zero = s.grid.marker_sigma == 0.0;
    EXPECT_EQ(zero, i < spec.samples_per_point);
    for (std::size_t f = 0; f < spec.fingers.size(); ++f) {
      const auto nominal = spec.object.surface.project(spec.fingers[f].position);
      ASSERT_TRUE(nominal);
      if (zero) {
        EXPECT_EQ(s.contacts[f].point, nominal->point) << spec.fingers[f].name;
        EXPECT_EQ(s.contacts[f].normal, nominal->inward_normal) << spec.fingers[f].name;
      } else {
        EXPECT_GT((s.contacts[f].point - nominal->point).norm(), 0.0) << spec.fingers[f].name;
      }
      EXPECT_NEAR(s.contacts[f].normal.norm(), 1.0, 1e-12);
      EXPECT_EQ(s.contacts[f].mu, s.mu[f]);
    }
  }
}

TEST(StudySample, SweptMuIsFixedForEveryFinger) {
  const StudySpec spec = marker_study("[sweep]\nmu = [0.25, 0.75]\n", false);
  DrawnSample s;
  for (std::uint64_t i = 0; i < spec.total_samples(); ++i) {
    draw_sample(spec, i, s);
    const double mu = i < spec.samples_per_point ? 0.25 : 0.75;
    EXPECT_TRUE(s.grid.mu_swept);
    for (double m : s.mu) EXPECT_EQ(m, mu);
    for (const Contact& c : s.contacts) EXPECT_EQ(c.mu, mu);
  }
}

TEST(StudySample, TrialSampleIsTrialMajorWithinAGridPoint) {
  for (int replicates : {1, 3}) {
    const StudySpec spec = trials_study(replicates);
    ASSERT_TRUE(spec.trials);
    const std::size_t trials = spec.trials->trials.size();
    ASSERT_EQ(trials, 8u);
    ASSERT_EQ(spec.samples_per_point, trials * static_cast<std::size_t>(replicates));
    ASSERT_EQ(spec.total_samples(), 3 * spec.samples_per_point);
    std::uint64_t index = 0;
    for (std::uint64_t g = 0; g < 3; ++g) {
      for (std::size_t t = 0; t < trials; ++t) {
        for (std::uint64_t r = 0; r < static_cast<std::uint64_t>(replicates); ++r, ++index) {
          const TrialSample ts = trial_sample(spec, index);
          EXPECT_EQ(ts.trial, t) << "index " << index;
          EXPECT_EQ(ts.replicate, r) << "index " << index;
          DrawnSample s;
          draw_sample(spec, index, s);
          EXPECT_EQ(s.grid.index, g);
          EXPECT_EQ(s.trial.trial, t);
          EXPECT_EQ(s.trial.replicate, r);
        }
      }
    }
    EXPECT_EQ(index, spec.total_samples());
  }
}

TEST(StudySample, TrialMarkersAtSigmaZeroProjectTheTrialsMarkers) {
  const StudySpec spec = trials_study(2);
  DrawnSample s;
  for (std::uint64_t i = 0; i < spec.samples_per_point; ++i) {  // grid point 0: sigma 0
    draw_sample(spec, i, s);
    ASSERT_EQ(s.grid.marker_sigma, 0.0);
    const TrialRecord& trial = spec.trials->trials[s.trial.trial];
    for (std::size_t f = 0; f < spec.fingers.size(); ++f) {
      const auto p = spec.object.surface.project(trial.fingers[f].marker);
      ASSERT_TRUE(p);
      EXPECT_EQ(s.contacts[f].point, p->point);
      EXPECT_EQ(s.contacts[f].normal, p->inward_normal);
    }
  }
  // The two replicates of a trial differ only where there is noise: at sigma 0 they are equal.
  DrawnSample a, b;
  draw_sample(spec, 4, a);
  draw_sample(spec, 5, b);
  ASSERT_EQ(a.trial.trial, b.trial.trial);
  for (std::size_t f = 0; f < a.contacts.size(); ++f)
    EXPECT_EQ(a.contacts[f].point, b.contacts[f].point);
}

}  // namespace
}  // namespace gwsweep
