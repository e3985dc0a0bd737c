// The L-infinity kernel (kernels/minkowski_gws) beside the L1 kernel on the same grasps and beside
// Qhull on the enumerated Minkowski sum (GraspIt!'s route), in one run. Every case: a fixed-seed
// set of grasps on a sphere in 6-D, four weight disturbances per grasp (as kernel_bench), the whole
// metric (Q_eps + 4 Q_w) per item.
//
//   bench/linf_bench --benchmark_out=linf.json --benchmark_out_format=json
//   python3 bench/make_linf_table.py linf.json > table.md
//
// Qhull on the enumerated sum takes seconds per grasp, so it runs a fixed few iterations; with
// GWSWEEP_LINF_BENCH_SMOKE set (the ctest smoke run) it runs on the smallest case only.
//
// Counters, averaged over the case's grasps before timing (what the time follows): L-inf's
// points of the inner polytope P, support points inserted, support queries, facets of P's final
// hull and facets created building it; L1's facets created by its targeted build and the facets
// of its whole hull (simplicial, as the sum's count below); the number of
// candidate points (m+1)^k and the facets of the sum's hull as Qhull reports them.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench/qhull_baseline.hpp"
#include "bench/ring_disturbances.hpp"
#include "kernels/contact_models.hpp"
#include "kernels/grasp_quality.hpp"
#include "kernels/minkowski_gws.hpp"
#include "kernels/quickhull.hpp"
#include "kernels/tolerances.hpp"
#include "testing/oracles/minkowski_oracle.hpp"
#include "testing/oracles/random_grasps.hpp"

namespace gwsweep::bench {
namespace {

constexpr int kGraspsPerCase = 16;
constexpr int kDisturbances = 4;
constexpr double kRadius = 40.0;
// Qhull on the enumerated sum: this many iterations (one grasp each, the first ones of the case).
constexpr int kQhullIterations = 2;
const char* kQhullOptions = "Qt";  // as the tests' oracle (testing/oracles/qhull_oracle)

struct Case {
  std::string name;
  ContactModel model;
  int contacts;
};

struct Prepared {
  std::vector<std::vector<Wrench>> wrenches;
  std::vector<Wrench> disturbances;
  std::vector<double> flat_directions;  // -w, row-major
  int per_contact = 0;
};

Prepared prepare(const Case& c) {
  Prepared p;
  std::mt19937_64 rng(2016);  // fixed seed: every run measures the same grasps
  const TorqueFrame frame{Vec3(0, 0, -kRadius), 2 * kRadius};
  p.per_contact = wrenches_per_contact(c.model);
  for (int g = 0; g < kGraspsPerCase; ++g) {
    auto contacts = c.contacts == 3 ? oracle::random_tripod(rng, kRadius, 0.5)
                                    : oracle::random_sphere_grasp(rng, c.contacts, kRadius, 0.5);
    p.wrenches.push_back(oracle::grasp_wrenches(contacts, c.model, frame));
  }
  // Two 100 g weights in bins on a base ring below the sphere (the reference apparatus).
  p.disturbances = ring_disturbances(frame, kRadius, kDisturbances);
  for (const Wrench& w : p.disturbances)
    for (int j = 0; j < 6; ++j) p.flat_directions.push_back(-w[j]);
  return p;
}

Space full6d() {
  Space s;
  s.kind = SpaceKind::full6d;
  return s;
}

// `with_rays` false: Q_eps and force closure alone (no disturbance), to split the time between
// the hull (Q_eps) and the rays' LPs.
void run_linf(benchmark::State& state, const Prepared& p, bool with_rays = true) {
  LinfWorkspace ws;
  const std::span<const Wrench> disturbances =
      with_rays ? std::span<const Wrench>(p.disturbances) : std::span<const Wrench>();
  std::vector<double> q_w(disturbances.size());
  // The counters, from one untimed pass over the grasps.
  double points = 0, inserted = 0, queries = 0, facets = 0, created = 0;
  double by_lp = 0, by_hull = 0, pivots = 0;
  for (const auto& w : p.wrenches) {
    evaluate_quality_linf(w, p.per_contact, disturbances, full6d(), ws, q_w);
    points += ws.last_points();
    inserted += ws.last_rounds();
    queries += ws.last_queries();
    facets += ws.last_hull_facets();
    created += ws.last_facets_created();
    by_lp += ws.last_rays_by_lp();
    by_hull += ws.last_rays_by_hull();
    pivots += ws.last_lp_pivots();
  }
  std::size_t g = 0;
  for (auto _ : state) {
    const QualityResult r =
        evaluate_quality_linf(p.wrenches[g], p.per_contact, disturbances, full6d(), ws, q_w);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(q_w.data());
    g = (g + 1) % p.wrenches.size();
  }
  state.SetItemsProcessed(state.iterations());
  const double n = static_cast<double>(p.wrenches.size());
  state.counters["points_of_P"] = points / n;
  state.counters["inserted"] = inserted / n;
  state.counters["queries"] = queries / n;
  state.counters["hull_facets"] = facets / n;
  state.counters["facets_created"] = created / n;
  state.counters["rays_by_lp"] = by_lp / n;
  state.counters["rays_by_hull"] = by_hull / n;
  state.counters["lp_pivots"] = pivots / n;
}

// The L1 kernel's targeted build (count_facets off), as `gwsweep eval` runs it.
void run_l1(benchmark::State& state, const Prepared& p) {
  QualityWorkspace ws;
  std::vector<double> q_w(kDisturbances);
  // Facets created by the targeted build, from the hull class directly (the kernel does not
  // expose them), with the kernel's tolerance rule (tol::kRelative times the largest norm).
  ConvexHull<6> hull;
  std::vector<Wrench> rays;
  for (const Wrench& w : p.disturbances) rays.push_back(-w);
  double created = 0, whole = 0;
  for (const auto& w : p.wrenches) {
    double scale2 = 0.0;
    for (const Wrench& x : w) scale2 = std::max(scale2, x.squaredNorm());
    const double eps = tol::kRelative * std::max(std::sqrt(scale2), tol::kMinScale);
    if (hull.build_targeted(w, eps, rays) == HullStatus::ok) created += hull.facets_created();
    if (hull.build(w, eps) == HullStatus::ok) whole += hull.facet_count();
  }
  const QualityOptions options{.count_facets = false};
  std::size_t g = 0;
  for (auto _ : state) {
    const QualityResult r =
        evaluate_quality(p.wrenches[g], p.disturbances, full6d(), ws, q_w, options);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(q_w.data());
    g = (g + 1) % p.wrenches.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["facets_created"] = created / static_cast<double>(p.wrenches.size());
  state.counters["whole_hull_facets"] = whole / static_cast<double>(p.wrenches.size());
}

// Qhull on the enumerated sum, with the same Q_eps and Q_w passes over its facets.
void run_qhull_sum(benchmark::State& state, const Prepared& p) {
  state.SetLabel(std::string("options=") + kQhullOptions);
  std::vector<double> scratch, q_w(kDisturbances);
  std::vector<std::vector<double>> flat;  // the enumerated sums of the grasps timed
  double candidates = 0;
  for (int g = 0; g < kQhullIterations; ++g) {
    std::vector<Eigen::VectorXd> dyn;
    for (const Wrench& w : p.wrenches[g]) dyn.push_back(w);
    const auto sum = oracle::minkowski_sum_points(dyn, p.per_contact);
    candidates = static_cast<double>(sum.size());
    std::vector<double> f;
    for (const auto& x : sum) f.insert(f.end(), x.data(), x.data() + 6);
    flat.push_back(std::move(f));
  }
  std::size_t g = 0;
  double facets = 0;
  int failures = 0;
  for (auto _ : state) {
    const int n = static_cast<int>(flat[g].size()) / 6;
    const BaselineResult r =
        qhull_metrics(flat[g].data(), 6, n, kQhullOptions, p.flat_directions, q_w, scratch);
    failures += !r.ok;
    facets += r.n_facets;
    benchmark::DoNotOptimize(r);
    g = (g + 1) % flat.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["candidate_points"] = candidates;
  state.counters["sum_facets"] = facets / static_cast<double>(state.iterations());
  state.counters["qhull_errors"] = failures;
}

ContactModel pcwf(int m) { return {ContactModelKind::pcwf, m, 0.0, SfcSampling::parametric}; }

std::vector<Case> cases() {
  const ContactModel sfc{ContactModelKind::sfc, 8, 8.0 * 5.0 / 15.0, SfcSampling::parametric};
  return {
      {"tripod_pcwf8_6d", pcwf(8), 3},
      {"tripod_sfc_6d", sfc, 3},
      {"4contacts_pcwf8_6d", pcwf(8), 4},
  };
}

std::vector<Prepared>& storage() {
  static std::vector<Prepared> s;
  return s;
}

void register_all() {
  const bool smoke = std::getenv("GWSWEEP_LINF_BENCH_SMOKE") != nullptr;
  const auto all = cases();
  storage().reserve(all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Case& c = all[i];
    storage().push_back(prepare(c));
    const Prepared& p = storage().back();
    benchmark::RegisterBenchmark(("linf_ours/" + c.name).c_str(), [&p](benchmark::State& s) {
      run_linf(s, p);
    })->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("linf_ours_q_eps_only/" + c.name).c_str(),
                                 [&p](benchmark::State& s) { run_linf(s, p, false); })
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("l1_ours/" + c.name).c_str(), [&p](benchmark::State& s) {
      run_l1(s, p);
    })->Unit(benchmark::kMicrosecond);
    if (!smoke || i == 0)
      benchmark::RegisterBenchmark(("linf_qhull_enumerated/" + c.name).c_str(),
                                   [&p](benchmark::State& s) { run_qhull_sum(s, p); })
          ->Iterations(smoke ? 1 : kQhullIterations)
          ->Unit(benchmark::kMillisecond);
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
