// A plain loop over kernel_bench's kind of grasps, for profilers and A/B timing: Google Benchmark's
// start-up (which builds every case and checks Qhull's options) swamps a callgrind or perf run of
// one case, and two binaries are easiest to compare as "best of N runs, interleaved".
//
//   build/bench/kernel_profile SPACE [ITERATIONS] [EDGES] [COUNT_FACETS]
//     SPACE: 6d | projection | slice; EDGES: pcwf edges per contact (default 8);
//     COUNT_FACETS: 0 (default, the grasp) or 1 (plus n_facets)
//   build/bench/kernel_profile clock   (the core's clock, from a chain of dependent adds)
//   build/bench/kernel_profile facets [EDGES]   (facets the whole and the targeted builds create)
//
// Prints microseconds per grasp and a checksum of the results (equal checksums: same results);
// `facets` prints, per grasp on average, the facets created and kept by ConvexHull::build and by
// build_targeted (rays = the four disturbances), in 6-D and in the projection.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "bench/ring_disturbances.hpp"
#include "kernels/grasp_quality.hpp"
#include "kernels/quickhull.hpp"
#include "testing/oracles/random_grasps.hpp"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: kernel_profile (6d|projection|slice) [iterations] [edges] [0|1] | "
               "kernel_profile clock"
               " | kernel_profile facets [edges]\n");
  return 2;
}

// One dependent add per iteration: its rate is the clock the kernel runs at (turbo included).
int clock_rate() {
  unsigned long x = 1;
  constexpr long kIterations = 2000000000L;
  const auto t0 = std::chrono::steady_clock::now();
#if defined(__x86_64__)
  for (long i = 0; i < kIterations; ++i) asm volatile("add $1, %0" : "+r"(x));
#else
  for (long i = 0; i < kIterations; ++i) asm volatile("" : "+r"(x));
#endif
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%.2f GHz (one dependent add per cycle)\n", kIterations / s * 1e-9);
  return 0;
}

// Facets created and kept, per grasp on average, by the whole build and by build_targeted.
template <int D>
void facets_of(const char* label,
               const std::vector<std::vector<Eigen::Matrix<double, D, 1>>>& points,
               const std::vector<std::vector<Eigen::Matrix<double, D, 1>>>& rays) {
  gwsweep::ConvexHull<D> whole, targeted;
  double created[2] = {0, 0}, kept[2] = {0, 0};
  int early = 0;
  for (std::size_t g = 0; g < points.size(); ++g) {
    double scale = 0;
    for (const auto& p : points[g]) scale = std::max(scale, p.norm());
    const double eps = 1e-9 * scale;
    // Only hulls that built count: a failed build has no facets to report.
    if (whole.build(points[g], eps) != gwsweep::HullStatus::ok ||
        targeted.build_targeted(points[g], eps, rays[g]) != gwsweep::HullStatus::ok) {
      std::fprintf(stderr, "%s: grasp %zu: the hull did not build\n", label, g);
      std::exit(1);
    }
    created[0] += whole.facets_created();
    kept[0] += whole.facet_count();
    created[1] += targeted.facets_created();
    kept[1] += targeted.facet_count();
    early += !targeted.whole();
  }
  const double n = static_cast<double>(points.size());
  std::printf(
      "%s: whole build %.1f facets created, %.1f kept; build_targeted %.1f created, %.1f kept "
      "(stopped early on %d of %zu)\n",
      label, created[0] / n, kept[0] / n, created[1] / n, kept[1] / n, early, points.size());
}

int count_facets_built(const std::vector<std::vector<gwsweep::Wrench>>& wrenches,
                       const std::vector<std::vector<gwsweep::Wrench>>& disturbances,
                       const std::array<int, 3>& free) {
  using P6 = Eigen::Matrix<double, 6, 1>;
  using P3 = Eigen::Vector3d;
  std::vector<std::vector<P6>> p6, r6;
  std::vector<std::vector<P3>> p3, r3;
  for (std::size_t g = 0; g < wrenches.size(); ++g) {
    p6.emplace_back(wrenches[g].begin(), wrenches[g].end());
    p3.emplace_back();
    for (const auto& w : wrenches[g]) p3.back().emplace_back(w[free[0]], w[free[1]], w[free[2]]);
    r6.emplace_back();
    r3.emplace_back();
    for (const auto& w : disturbances[g]) {
      r6.back().push_back(-w);
      r3.back().emplace_back(-w[free[0]], -w[free[1]], -w[free[2]]);
    }
  }
  facets_of<6>("6d", p6, r6);
  facets_of<3>("projection", p3, r3);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gwsweep;
  if (argc < 2) return usage();
  if (std::strcmp(argv[1], "clock") == 0) return clock_rate();
  const bool facets_mode = std::strcmp(argv[1], "facets") == 0;
  Space space;
  if (std::strcmp(argv[1], "projection") == 0)
    space.kind = SpaceKind::projection;
  else if (std::strcmp(argv[1], "slice") == 0)
    space.kind = SpaceKind::slice;
  else if (std::strcmp(argv[1], "6d") != 0 && !facets_mode)
    return usage();
  const long iterations = facets_mode ? 1 : argc > 2 ? std::atol(argv[2]) : 20000;
  const int edges = facets_mode ? (argc > 2 ? std::atoi(argv[2]) : 8)
                    : argc > 3  ? std::atoi(argv[3])
                                : 8;
  const bool count_facets = argc > 4 && std::strcmp(argv[4], "1") == 0;
  if (iterations <= 0 || edges < 3 || edges > 64) return usage();

  // The grasps of bench/kernel_bench.cpp: 64 fixed-seed tripods on a 40 mm sphere, mu = 0.5, and
  // four two-weight disturbances from bins of a base ring.
  constexpr double kRadius = 40.0;
  std::mt19937_64 rng(2009);
  const TorqueFrame frame{Vec3(0, 0, -kRadius), 2 * kRadius};
  const ContactModel model{ContactModelKind::pcwf, edges, 0.0, SfcSampling::parametric};
  std::vector<std::vector<Wrench>> wrenches, disturbances;
  for (int g = 0; g < 64; ++g) {
    wrenches.push_back(
        oracle::grasp_wrenches(oracle::random_tripod(rng, kRadius, 0.5), model, frame));
    disturbances.push_back(bench::ring_disturbances(frame, kRadius, 4));
  }

  if (facets_mode) return count_facets_built(wrenches, disturbances, space.free);

  QualityWorkspace workspace;
  std::vector<double> q_w(4);
  const QualityOptions options{.count_facets = count_facets};
  double checksum = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < iterations; ++i) {
    const QualityResult r =
        evaluate_quality(wrenches[i % 64], disturbances[i % 64], space, workspace, q_w, options);
    checksum += r.q_eps + q_w[0] + q_w[3] + r.n_facets;
  }
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%.3f us/grasp  checksum %.17g\n", us / iterations, checksum);
  return 0;
}
