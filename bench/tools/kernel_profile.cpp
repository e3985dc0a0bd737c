// A plain loop over kernel_bench's kind of grasps, for profilers and A/B timing: Google Benchmark's
// start-up (which builds every case and checks Qhull's options) swamps a callgrind or perf run of
// one case, and two binaries are easiest to compare as "best of N runs, interleaved".
//
//   build/bench/kernel_profile SPACE [ITERATIONS] [EDGES] [COUNT_FACETS]
//     SPACE: 6d | projection | slice; EDGES: pcwf edges per contact (default 8);
//     COUNT_FACETS: 0 (default, the grasp) or 1 (plus n_facets)
//   build/bench/kernel_profile clock   (the core's clock, from a chain of dependent adds)
//
// Prints microseconds per grasp and a checksum of the results (equal checksums: same results).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "kernels/grasp_quality.hpp"
#include "tests/oracles/random_grasps.hpp"

namespace {

int usage() {
  std::fprintf(stderr, "usage: kernel_profile (6d|projection|slice) [iterations] [edges] [0|1] | kernel_profile clock\n");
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

}  // namespace

int main(int argc, char** argv) {
  using namespace gwsweep;
  if (argc < 2) return usage();
  if (std::strcmp(argv[1], "clock") == 0) return clock_rate();
  Space space;
  if (std::strcmp(argv[1], "projection") == 0) space.kind = SpaceKind::projection;
  else if (std::strcmp(argv[1], "slice") == 0) space.kind = SpaceKind::slice;
  else if (std::strcmp(argv[1], "6d") != 0) return usage();
  const long iterations = argc > 2 ? std::atol(argv[2]) : 20000;
  const int edges = argc > 3 ? std::atoi(argv[3]) : 8;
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
    wrenches.push_back(oracle::grasp_wrenches(oracle::random_tripod(rng, kRadius, 0.5), model, frame));
    std::vector<Wrench> d;
    for (int k = 0; k < 4; ++k) {
      Vec3 torque = Vec3::Zero(), force = Vec3::Zero();
      for (int bin : {k, k + 3 + k % 3}) {
        const double a = 2 * M_PI * bin / 10;
        const Vec3 at(60 * std::cos(a), 60 * std::sin(a), -kRadius);
        const Vec3 f(0, 0, -0.981);
        force += f;
        torque += (at - frame.reference).cross(f);
      }
      d.push_back(to_wrench(force, torque, frame));
    }
    disturbances.push_back(d);
  }

  QualityWorkspace workspace;
  std::vector<double> q_w(4);
  const QualityOptions options{.count_facets = count_facets};
  double checksum = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < iterations; ++i) {
    const QualityResult r = evaluate_quality(wrenches[i % 64], disturbances[i % 64], space, workspace, q_w, options);
    checksum += r.q_eps + q_w[0] + q_w[3] + r.n_facets;
  }
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%.3f us/grasp  checksum %.17g\n", us / iterations, checksum);
  return 0;
}
