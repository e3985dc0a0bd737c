// The in-memory batch (the Python module's evaluate_batch): every grasp gets the numbers a serial
// loop of one GraspEvaluator gives, bit for bit, on any number of threads and for grasps of
// different sizes; result spans that do not fit are refused before any work; an exception from
// the grasp source comes out after the parallel loop (not as std::terminate).

#include "jobs/grasp_batch.hpp"

#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace gwsweep {
namespace {

constexpr unsigned kSeed = 20261218;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Grasps {
  std::vector<Contact> contacts;
  std::vector<std::size_t> offsets{0};

  std::size_t size() const { return offsets.size() - 1; }
  std::span<const Contact> grasp(std::size_t g) const {
    return std::span(contacts).subspan(offsets[g], offsets[g + 1] - offsets[g]);
  }
  FillGrasp filler() const {
    return [this](std::size_t g, std::vector<Contact>& out) {
      out.assign(grasp(g).begin(), grasp(g).end());
    };
  }
};

// Random grasps of 1 to 5 contacts on a sphere of radius 40 mm, inward normals.
Grasps random_grasps(int count) {
  std::mt19937_64 rng(kSeed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_int_distribution<int> sizes(1, 5);
  std::uniform_real_distribution<double> mu(0.0, 1.0);
  Grasps g;
  for (int i = 0; i < count; ++i) {
    for (int c = sizes(rng); c > 0; --c) {
      const Vec3 u = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
      g.contacts.push_back(Contact{40.0 * u, -u, mu(rng)});
    }
    g.offsets.push_back(g.contacts.size());
  }
  return g;
}

struct Results {
  explicit Results(std::size_t n, std::size_t k)
      : fc(n), q_eps(n), q_eps_signed(n), n_facets(n), q_w(n * k) {}
  GraspBatchResults spans() { return {fc, q_eps, q_eps_signed, n_facets, q_w}; }
  std::vector<std::uint8_t> fc;
  std::vector<double> q_eps, q_eps_signed;
  std::vector<std::int64_t> n_facets;
  std::vector<double> q_w;
};

GraspEvalOptions options() {
  GraspEvalOptions o;
  o.frame.torque_scale = 40.0;
  return o;
}

const std::vector<Disturbance> kLoads = {{"0", Vec3(0, 0, -1.962), Vec3::Zero()},
                                         {"1", Vec3(0.5, 0, 0), Vec3(0, 0, 30)}};

TEST(GraspBatch, EqualsASerialEvaluatorLoopOnAnyThreadCount) {
  const Grasps grasps = random_grasps(500);
  const std::size_t n = grasps.size(), k = kLoads.size();
  GraspEvaluator serial(options(), kLoads);
  Results expected(n, k);
  int closures = 0;
  for (std::size_t g = 0; g < n; ++g) {
    const QualityResult r =
        serial.evaluate(grasps.grasp(g), std::span(expected.q_w).subspan(g * k, k));
    expected.fc[g] = r.force_closure;
    expected.q_eps[g] = r.q_eps;
    expected.q_eps_signed[g] = r.q_eps_signed;
    expected.n_facets[g] = r.n_facets;
    closures += r.force_closure;
  }
  ASSERT_GT(closures, 0);
  ASSERT_LT(closures, static_cast<int>(n));  // both outcomes are exercised
  for (int threads : {1, 2, 3}) {
    Results got(n, k);
    evaluate_grasp_batch(n, grasps.filler(), options(), kLoads, got.spans(), threads);
    for (std::size_t g = 0; g < n; ++g) {
      EXPECT_EQ(got.fc[g], expected.fc[g]) << g;
      EXPECT_TRUE(same_bits(got.q_eps[g], expected.q_eps[g])) << g;
      EXPECT_TRUE(same_bits(got.q_eps_signed[g], expected.q_eps_signed[g])) << g;
      EXPECT_EQ(got.n_facets[g], expected.n_facets[g]) << g;
    }
    for (std::size_t i = 0; i < n * k; ++i)
      EXPECT_TRUE(same_bits(got.q_w[i], expected.q_w[i])) << i;
  }
}

TEST(GraspBatch, RefusesResultSpansThatDoNotFit) {
  const Grasps grasps = random_grasps(4);
  Results wrong(3, kLoads.size());
  EXPECT_THROW(evaluate_grasp_batch(4, grasps.filler(), options(), kLoads, wrong.spans()),
               std::invalid_argument);
  Results no_q_w(4, 0);
  EXPECT_THROW(evaluate_grasp_batch(4, grasps.filler(), options(), kLoads, no_q_w.spans()),
               std::invalid_argument);
  // An empty batch is valid and does nothing.
  Results empty(0, kLoads.size());
  EXPECT_NO_THROW(evaluate_grasp_batch(0, grasps.filler(), options(), kLoads, empty.spans()));
}

TEST(GraspBatch, AnErrorOfTheGraspSourceComesOutAfterTheLoop) {
  const Grasps grasps = random_grasps(300);
  const FillGrasp failing = [&](std::size_t g, std::vector<Contact>& out) {
    if (g == 123) throw std::runtime_error("grasp " + std::to_string(g));
    grasps.filler()(g, out);
  };
  Results got(300, kLoads.size());
  for (int threads : {1, 2}) {
    try {
      evaluate_grasp_batch(300, failing, options(), kLoads, got.spans(), threads);
      ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "grasp 123");
    }
  }
}

}  // namespace
}  // namespace gwsweep
