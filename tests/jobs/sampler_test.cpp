// The counter-based streams: a pure function of (seed, sample, stream), whatever the order of
// use; uniforms strictly inside (0, 1); normals with the right moments; and drawn samples that do
// not depend on the order they are drawn in.
#include "jobs/sampler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/evaluation/mass_disturbances.hpp"
#include "jobs/study_sample.hpp"

namespace gwsweep {
namespace {

std::vector<double> first_normals(std::uint64_t seed, std::uint64_t sample, const char* stream,
                                  int n) {
  SampleStream rng(seed, sample, stream);
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back(rng.normal());
  return out;
}

TEST(Sampler, SameKeySameNumbersInAnyOrder) {
  // Forward, then backward over the sample indices, with other streams used in between.
  std::vector<std::vector<double>> forward;
  for (std::uint64_t s = 0; s < 50; ++s) forward.push_back(first_normals(42, s, "marker/thumb", 7));
  for (std::uint64_t s = 50; s-- > 0;) {
    first_normals(42, s, "mu/thumb", 3);
    EXPECT_EQ(first_normals(42, s, "marker/thumb", 7), forward[s]) << "sample " << s;
  }
}

TEST(Sampler, KeysSeparateStreams) {
  const auto base = first_normals(1, 5, "a", 4);
  EXPECT_NE(first_normals(2, 5, "a", 4), base);
  EXPECT_NE(first_normals(1, 6, "a", 4), base);
  EXPECT_NE(first_normals(1, 5, "b", 4), base);
}

// A fixed value pins the construction (Philox4x64-10, key {seed, fnv1a64(name)}, counter
// {sample, block}); changing it would silently change every study's numbers.
TEST(Sampler, FirstWordIsPinned) {
  // Values recorded from this implementation on 2026-12-13 (x86-64, glibc).
  SampleStream a(20261213, 7, "marker/thumb");
  EXPECT_EQ(a.next_u64(), 0x56dcc3b4054868a5ull);
  EXPECT_NEAR(a.normal(), 0.62633882900850013, 1e-15);
  EXPECT_EQ(stream_name_hash(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(stream_name_hash("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(stream_name_hash("marker", "thumb"), stream_name_hash("marker/thumb"));
}

// Moments of 200000 draws, within 6 standard errors (a false failure rate below 1e-8).
TEST(Sampler, UniformAndNormalMoments) {
  constexpr int kN = 200000;
  SampleStream rng(3, 0, "moments");
  double su = 0, sz = 0, sz2 = 0;
  for (int i = 0; i < kN; ++i) {
    const double u = rng.uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = rng.normal();
    sz += z;
    sz2 += z * z;
  }
  EXPECT_NEAR(su / kN, 0.5, 6 * std::sqrt(1.0 / 12 / kN));
  EXPECT_NEAR(sz / kN, 0.0, 6 * std::sqrt(1.0 / kN));
  EXPECT_NEAR(sz2 / kN, 1.0, 6 * std::sqrt(2.0 / kN));
}

TEST(Sampler, DrawnSamplesDoNotDependOnOrder) {
  const std::string text =
      "seed = 11\nobject = \"" + std::string(GWSWEEP_SOURCE_DIR) +
      "/examples/objects/reference_apparatus.toml\"\nsamples_per_point = 20\n"
      "[grasp]\nmarkers = [{finger = \"thumb\", position = [-44, 0, -15]},\n"
      "  {finger = \"index\", position = [22, 38, -15]}]\n"
      "[disturbances]\nnames = [\"D1\"]\n"
      "[perturb]\nmarker_sigma = 2\nmass_rel_sd = 0.1\n"
      "mu = {dist = \"truncated_normal\", mean = 0.5, sd = 0.2, lo = 0.1, hi = 1.0}\n";
  const StudySpec spec = parse_study_spec(text, "study.toml");
  std::vector<DrawnSample> forward(20);
  for (std::uint64_t s = 0; s < 20; ++s) draw_sample(spec, s, forward[s]);
  DrawnSample reused;  // one object reused in reverse order
  for (std::uint64_t s = 20; s-- > 0;) {
    draw_sample(spec, s, reused);
    EXPECT_EQ(reused.mu, forward[s].mu);
    EXPECT_EQ(reused.masses_g, forward[s].masses_g);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(reused.contacts[i].point, forward[s].contacts[i].point);
      EXPECT_EQ(reused.contacts[i].normal, forward[s].contacts[i].normal);
    }
    for (double mu : reused.mu) {
      EXPECT_GE(mu, 0.1);
      EXPECT_LE(mu, 1.0);
    }
    // The projected point lies on the sphere of radius 40.
    EXPECT_NEAR(reused.contacts[0].point.norm(), 40.0, 1e-9);
  }
  EXPECT_NE(forward[0].mu, forward[1].mu);
}

// Random bins: distinct sites, each candidate chosen about count/n of the time (6 standard
// errors), and the drawn disturbance is the sum of the chosen sites' weights.
TEST(Sampler, RandomBinsAreDistinctAndUniform) {
  const std::string text =
      "seed = 3\nobject = \"" + std::string(GWSWEEP_SOURCE_DIR) +
      "/examples/objects/reference_apparatus.toml\"\nsamples_per_point = 4000\n"
      "[grasp]\nmarkers = [{finger = \"thumb\", position = [-44, 0, -15]}]\n"
      "[disturbances.random.R]\nsites = [\"bin0\", \"bin1\", \"bin2\", \"bin3\", \"bin4\"]\n"
      "count = 2\nmass_g = 100\n";
  const StudySpec spec = parse_study_spec(text, "study.toml");
  const RandomBins& bins = *spec.random_bins[0];
  std::vector<int> hits(5, 0);
  DrawnSample drawn;
  for (std::uint64_t s = 0; s < spec.total_samples(); ++s) {
    draw_sample(spec, s, drawn);
    const std::vector<int>& chosen = drawn.bins[0];
    ASSERT_EQ(chosen.size(), 2u);
    ASSERT_LT(chosen[0], chosen[1]);  // distinct, increasing
    for (int i : chosen) ++hits[static_cast<std::size_t>(i)];
    const Vec3 expected_torque =
        (bins.sites[chosen[0]].position - spec.object.torque_frame.reference)
            .cross(weight_force(100, spec.object.gravity)) +
        (bins.sites[chosen[1]].position - spec.object.torque_frame.reference)
            .cross(weight_force(100, spec.object.gravity));
    EXPECT_NEAR((drawn.disturbances[0].torque - expected_torque).norm(), 0.0, 1e-9);
    EXPECT_DOUBLE_EQ(drawn.masses_g[0], 200.0);
  }
  const double p = 2.0 / 5.0, n = 4000;
  for (int h : hits) EXPECT_NEAR(h / n, p, 6 * std::sqrt(p * (1 - p) / n));
}

}  // namespace
}  // namespace gwsweep
