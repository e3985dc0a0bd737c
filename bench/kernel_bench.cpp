// Kernel throughput against Qhull (the library GraspIt! uses) and the GLPK LP, side by side in
// one binary. Every case: a fixed-seed set of grasps on a sphere (the reference paper's setting),
// four weight disturbances per grasp, the whole metric (hull + Q_eps + 4 Q_w) per item, and once
// more with the merged facet count.
//
//   bench/kernel_bench --benchmark_out=kernel.json --benchmark_out_format=json
//   python3 bench/make_kernel_table.py kernel.json > results/kernel-benchmarks.md

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

#include "bench/qhull_baseline.hpp"
#include "bench/ring_disturbances.hpp"
#include "kernels/grasp_quality.hpp"
#include "testing/oracles/lp_oracle.hpp"
#include "testing/oracles/random_grasps.hpp"

namespace gwsweep::bench {
namespace {

constexpr int kGraspsPerCase = 64;
constexpr int kDisturbances = 4;
constexpr double kRadius = 40.0;

struct Case {
  std::string name;
  ContactModel model;
  int contacts;
  Space space;
};

// The grasps of a case, prepared once: wrenches, disturbances, and the same data flattened for
// Qhull and the LP (in the case's space: 6 coordinates, or the 3 projected ones).
struct Prepared {
  std::vector<std::vector<Wrench>> wrenches;
  std::vector<std::vector<Wrench>> disturbances;
  int dim = 6;
  std::vector<std::vector<double>> flat_points;      // row-major n x dim
  std::vector<std::vector<double>> flat_directions;  // -w, row-major k x dim
  std::vector<std::vector<Eigen::VectorXd>> lp_points;
  std::vector<std::vector<Eigen::VectorXd>> lp_disturbances;
};

Prepared prepare(const Case& c) {
  Prepared p;
  std::mt19937_64 rng(2009);  // fixed seed: every run measures the same grasps
  const TorqueFrame frame{Vec3(0, 0, -kRadius), 2 * kRadius};
  const bool projected = c.space.kind == SpaceKind::projection;
  p.dim = projected ? 3 : 6;
  std::vector<int> coords = projected ? std::vector<int>(c.space.free.begin(), c.space.free.end())
                                      : std::vector<int>{0, 1, 2, 3, 4, 5};
  for (int g = 0; g < kGraspsPerCase; ++g) {
    auto contacts = c.contacts == 3 ? oracle::random_tripod(rng, kRadius, 0.5)
                                    : oracle::random_sphere_grasp(rng, c.contacts, kRadius, 0.5);
    p.wrenches.push_back(oracle::grasp_wrenches(contacts, c.model, frame));
    // Two 100 g weights in bins on a base ring below the sphere (the reference apparatus).
    const std::vector<Wrench> d = ring_disturbances(frame, kRadius, kDisturbances);
    p.disturbances.push_back(d);
    std::vector<double> flat, dirs;
    std::vector<Eigen::VectorXd> lp_pts, lp_d;
    for (const Wrench& w : p.wrenches.back()) {
      Eigen::VectorXd v(p.dim);
      for (int j = 0; j < p.dim; ++j) v[j] = w[coords[j]];
      flat.insert(flat.end(), v.data(), v.data() + p.dim);
      lp_pts.push_back(v);
    }
    for (const Wrench& w : d) {
      Eigen::VectorXd v(p.dim);
      for (int j = 0; j < p.dim; ++j) v[j] = w[coords[j]];
      lp_d.push_back(v);
      for (int j = 0; j < p.dim; ++j) dirs.push_back(-v[j]);
    }
    p.flat_points.push_back(flat);
    p.flat_directions.push_back(dirs);
    p.lp_points.push_back(lp_pts);
    p.lp_disturbances.push_back(lp_d);
  }
  return p;
}

// "ours": the grasp as issue 3 defines it (hull + Q_eps + 4 Q_w), the same work as the Qhull
// baseline; "ours_with_facet_count": plus the merged facet count that `gwsweep eval` and `run`
// report (QualityOptions::count_facets).
void run_ours(benchmark::State& state, const Case& c, const Prepared& p, bool count_facets) {
  QualityWorkspace ws;
  std::vector<double> q_w(kDisturbances);
  std::size_t g = 0;
  const QualityOptions options{.count_facets = count_facets};
  for (auto _ : state) {
    const QualityResult r =
        evaluate_quality(p.wrenches[g], p.disturbances[g], c.space, ws, q_w, options);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(q_w.data());
    g = (g + 1) % p.wrenches.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void run_qhull(benchmark::State& state, const Prepared& p, const std::string& options) {
  state.SetLabel("options=" + options);
  std::vector<double> scratch, q_w(kDisturbances);
  std::size_t g = 0;
  int failures = 0;
  for (auto _ : state) {
    const int n = static_cast<int>(p.flat_points[g].size()) / p.dim;
    const BaselineResult r = qhull_metrics(p.flat_points[g].data(), p.dim, n, options,
                                           p.flat_directions[g], q_w, scratch);
    failures += !r.ok;
    benchmark::DoNotOptimize(r);
    g = (g + 1) % p.flat_points.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["qhull_errors"] = failures;
}

void run_lp(benchmark::State& state, const Prepared& p) {
  std::size_t g = 0;
  for (auto _ : state) {
    for (const auto& d : p.lp_disturbances[g]) {
      const oracle::LpResult r = oracle::lp_q_w(p.lp_points[g], d, false);
      benchmark::DoNotOptimize(r);
    }
    g = (g + 1) % p.lp_points.size();
  }
  state.SetItemsProcessed(state.iterations());
}

ContactModel pcwf(int m) { return {ContactModelKind::pcwf, m, 0.0, SfcSampling::parametric}; }
Space space(SpaceKind k) {
  Space s;
  s.kind = k;
  return s;
}

// Qhull options, fastest first. For each case the baseline uses the first one that, on every
// grasp of the case, runs without a Qhull error and gives the kernel's q_eps_signed (to 1e-8) and
// Q_w (to 1e-6 relative) -- the kernel itself being checked against Qhull and the exact LP by
// tests/kernels/grasp_quality_oracle_test.cpp. "Q0" turns off Qhull's merging of coplanar facets
// (facets stay simplicial, which every metric here tolerates); "QJ" joggles the input instead.
const std::vector<std::string> kQhullCandidates = {"Q0", "QJ", "Qt"};
const char* kQhullGraspit = "Pp n Qx QJ C-0.0001";

bool qhull_agrees(const Case& c, const Prepared& p, const std::string& options) {
  QualityWorkspace ws;
  std::vector<double> ours(kDisturbances), theirs(kDisturbances), scratch;
  for (std::size_t g = 0; g < p.wrenches.size(); ++g) {
    const QualityResult r = evaluate_quality(p.wrenches[g], p.disturbances[g], c.space, ws, ours);
    const int n = static_cast<int>(p.flat_points[g].size()) / p.dim;
    const BaselineResult b = qhull_metrics(p.flat_points[g].data(), p.dim, n, options,
                                           p.flat_directions[g], theirs, scratch);
    if (!b.ok) return false;
    if (c.space.kind != SpaceKind::slice && std::abs(b.q_eps_signed - r.q_eps_signed) > 1e-8)
      return false;
    for (int k = 0; k < kDisturbances; ++k) {
      if (std::isinf(ours[k]) != std::isinf(theirs[k])) return false;
      if (std::isfinite(ours[k]) && std::abs(ours[k] - theirs[k]) > 1e-6 * ours[k]) return false;
    }
  }
  return true;
}

std::string fastest_correct_qhull(const Case& c, const Prepared& p) {
  for (const std::string& o : kQhullCandidates)
    if (qhull_agrees(c, p, o)) return o;
  return "Qt";
}

std::vector<Case> cases() {
  const ContactModel sfc{ContactModelKind::sfc, 8, 8.0 * 5.0 / 15.0, SfcSampling::parametric};
  std::vector<Case> out = {
      {"tripod_pcwf8_projection", pcwf(8), 3, space(SpaceKind::projection)},
      {"tripod_pcwf4_6d", pcwf(4), 3, space(SpaceKind::full6d)},
      {"tripod_pcwf8_6d", pcwf(8), 3, space(SpaceKind::full6d)},
      {"tripod_pcwf16_6d", pcwf(16), 3, space(SpaceKind::full6d)},
      {"tripod_pcwf8_slice", pcwf(8), 3, space(SpaceKind::slice)},
      {"tripod_sfc_6d", sfc, 3, space(SpaceKind::full6d)},
      {"4contacts_pcwf8_6d", pcwf(8), 4, space(SpaceKind::full6d)},
      {"5contacts_pcwf8_6d", pcwf(8), 5, space(SpaceKind::full6d)},
      {"4contacts_pcwf8_projection", pcwf(8), 4, space(SpaceKind::projection)},
      {"5contacts_pcwf8_projection", pcwf(8), 5, space(SpaceKind::projection)},
  };
  return out;
}

// Prepared data must outlive the registered lambdas.
std::vector<Prepared>& storage() {
  static std::vector<Prepared> s;
  return s;
}

void register_all() {
  const auto all = cases();
  storage().reserve(all.size());
  for (const Case& c : all) {
    storage().push_back(prepare(c));
    const Prepared& p = storage().back();
    const std::string fast = fastest_correct_qhull(c, p);
    benchmark::RegisterBenchmark(("ours/" + c.name).c_str(),
                                 [c, &p](benchmark::State& s) { run_ours(s, c, p, false); });
    benchmark::RegisterBenchmark(("ours_with_facet_count/" + c.name).c_str(),
                                 [c, &p](benchmark::State& s) { run_ours(s, c, p, true); });
    benchmark::RegisterBenchmark(("qhull_fast/" + c.name).c_str(),
                                 [fast, &p](benchmark::State& s) { run_qhull(s, p, fast); });
    benchmark::RegisterBenchmark(("qhull_graspit/" + c.name).c_str(),
                                 [&p](benchmark::State& s) { run_qhull(s, p, kQhullGraspit); });
    if (c.space.kind != SpaceKind::slice)
      benchmark::RegisterBenchmark(("lp_glpk_qw_only/" + c.name).c_str(),
                                   [&p](benchmark::State& s) { run_lp(s, p); });
  }
}

}  // namespace
}  // namespace gwsweep::bench

int main(int argc, char** argv) {
  gwsweep::bench::register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
