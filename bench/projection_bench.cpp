// Marker projection throughput, single thread, beside the cost of evaluating one grasp: the
// bundled rounded box through Embree's point query, the same mesh by a brute-force scan over all
// triangles (the plain baseline), the analytic sphere of the reference apparatus (closed form),
// and GraspEvaluator::evaluate on 6-D tripod pcwf-8 grasps from the apparatus's marker example
// with its four disturbances. Items are projections, or grasp evaluations.
//
//   bench/projection_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
//   (results/projection-benchmarks.md gives the numbers and the machine)

#include <algorithm>
#include <cstddef>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "engine/geometry/closest_point_triangle.hpp"
#include "engine/evaluation/grasp_evaluation.hpp"
#include "engine/geometry/graspable_surface.hpp"
#include "engine/evaluation/marker_grasps.hpp"
#include "engine/evaluation/mass_disturbances.hpp"
#include "engine/formats/object_loader.hpp"

namespace gwsweep::bench {
namespace {

const std::string kSource = GWSWEEP_SOURCE_DIR;
const std::string kBoxFile = kSource + "/examples/objects/rounded_box.toml";
const std::string kApparatusFile = kSource + "/examples/objects/reference_apparatus.toml";
const std::string kSphereMarkersFile = kSource + "/examples/markers/tripod_markers_sphere.csv";

// Markers per batch, their distance off the surface (mm, as recorded fingernail markers), and the
// fixed seed: every run projects the same markers.
constexpr std::size_t kMarkers = 4096;
constexpr double kMinOffset = 2.0;
constexpr double kMaxOffset = 6.0;
constexpr unsigned kSeed = 2009;

// Random points on the mesh (uniform over faces, then barycentric), moved outward along the face
// normal by kMinOffset..kMaxOffset mm.
std::vector<Vec3> markers_off_mesh(const EmbreeMeshScene& scene) {
  std::mt19937_64 rng(kSeed);
  const TriangleMesh& mesh = scene.mesh();
  std::uniform_int_distribution<std::size_t> face(0, mesh.triangles.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0), offset(kMinOffset, kMaxOffset);
  std::vector<Vec3> markers;
  while (markers.size() < kMarkers) {
    const int f = static_cast<int>(face(rng));
    const Vec3& n_in = scene.inward_normal(f);
    if (n_in.isZero()) continue;  // zero-area triangle
    double u = unit(rng), v = unit(rng);
    if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
    const auto& t = mesh.triangles[f];
    const Vec3 p = mesh.vertices[t[0]] + u * (mesh.vertices[t[1]] - mesh.vertices[t[0]]) +
                   v * (mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    markers.push_back(p - offset(rng) * n_in);
  }
  return markers;
}

// Random directions from the centre, at radius r + kMinOffset..kMaxOffset.
std::vector<Vec3> markers_off_sphere(const SphereSurface& sphere) {
  std::mt19937_64 rng(kSeed);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> offset(kMinOffset, kMaxOffset);
  std::vector<Vec3> markers;
  while (markers.size() < kMarkers) {
    const Vec3 d(gauss(rng), gauss(rng), gauss(rng));
    if (d.norm() < 1e-3) continue;
    markers.push_back(sphere.center + (sphere.radius + offset(rng)) * d.normalized());
  }
  return markers;
}

void project_batch(benchmark::State& state, const GraspableSurface& surface,
                   const std::vector<Vec3>& markers) {
  std::vector<SurfacePoint> out(markers.size());
  for (auto _ : state) {
    const std::size_t projected = project_markers(surface, markers, out);
    benchmark::DoNotOptimize(projected);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(markers.size()));
}

// The baseline: every triangle's closest point, keep the nearest.
void project_brute_force(benchmark::State& state, const TriangleMesh& mesh,
                         const std::vector<Vec3>& markers) {
  std::size_t i = 0;
  for (auto _ : state) {
    const Vec3& m = markers[i];
    double best = std::numeric_limits<double>::infinity();
    Vec3 nearest = Vec3::Zero();
    for (const auto& t : mesh.triangles) {
      const Vec3 p = closest_point_on_triangle(m, mesh.vertices[t[0]], mesh.vertices[t[1]],
                                               mesh.vertices[t[2]]);
      const double d = (p - m).squaredNorm();
      if (d < best) best = d, nearest = p;
    }
    benchmark::DoNotOptimize(nearest);
    i = (i + 1) % markers.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void evaluate_grasps(benchmark::State& state, const std::vector<MarkerGrasp>& grasps,
                     GraspEvaluator& evaluator) {
  std::vector<double> q_w(evaluator.disturbances().size());
  std::size_t g = 0;
  for (auto _ : state) {
    const QualityResult r = evaluator.evaluate(grasps[g].contacts, q_w);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(q_w.data());
    g = (g + 1) % grasps.size();
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace
}  // namespace gwsweep::bench

int main(int argc, char** argv) {
  using namespace gwsweep;
  using namespace gwsweep::bench;
  benchmark::Initialize(&argc, argv);

  // Inputs built once; the benchmarks only read them.
  const ObjectSpec box = load_object_spec(kBoxFile);
  const ObjectSpec apparatus = load_object_spec(kApparatusFile);
  const std::vector<Vec3> box_markers = markers_off_mesh(*box.surface.mesh_scene());
  const std::vector<Vec3> sphere_markers = markers_off_sphere(*apparatus.surface.sphere());
  const std::vector<MarkerGrasp> tripods =
      load_marker_grasps(kSphereMarkersFile, apparatus.surface, 0.5);
  GraspEvalOptions options;  // pcwf, 8 edges, 6-D: the defaults
  options.model.kind = ContactModelKind::pcwf;
  options.model.edges = 8;
  options.space.kind = SpaceKind::full6d;
  options.frame = apparatus.torque_frame;
  GraspEvaluator with_disturbances(options, object_disturbances(apparatus));
  GraspEvaluator without_disturbances(options, {});

  benchmark::RegisterBenchmark("project/box_mesh_embree", [&](benchmark::State& s) {
    project_batch(s, box.surface, box_markers);
  });
  benchmark::RegisterBenchmark("project/box_mesh_brute_force", [&](benchmark::State& s) {
    project_brute_force(s, box.surface.mesh_scene()->mesh(), box_markers);
  });
  benchmark::RegisterBenchmark("project/sphere_closed_form", [&](benchmark::State& s) {
    project_batch(s, apparatus.surface, sphere_markers);
  });
  benchmark::RegisterBenchmark("evaluate/tripod_pcwf8_6d_4_disturbances", [&](benchmark::State& s) {
    evaluate_grasps(s, tripods, with_disturbances);
  });
  benchmark::RegisterBenchmark("evaluate/tripod_pcwf8_6d_no_disturbance", [&](benchmark::State& s) {
    evaluate_grasps(s, tripods, without_disturbances);
  });

  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
