// Evaluates a hand-built grasp through gwsweep's engine, prints its Q_eps, and exits non-zero when
// a number is not the known one: an equatorial tripod on a 40 mm sphere (inward normals, mu 0.5,
// pcwf with 8 edges, 6-D wrench space, torque scale 40 mm) holding a 200 g weight.
#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/evaluation/grasp_evaluation.hpp"

namespace {

bool near(double value, double expected, double relative_tolerance) {
  return std::abs(value - expected) <= relative_tolerance * std::abs(expected);
}

}  // namespace

int main() {
  using namespace gwsweep;
  GraspEvalOptions options;
  options.frame.torque_scale = 40.0;
  const std::vector<Disturbance> weight = {{"200g", Vec3(0, 0, -1.962), Vec3::Zero()}};
  GraspEvaluator evaluator(options, weight);
  const double s = std::sqrt(3.0) / 2;
  const std::vector<Contact> tripod = {{Vec3(40, 0, 0), Vec3(-1, 0, 0), 0.5},
                                       {Vec3(-20, 40 * s, 0), Vec3(0.5, -s, 0), 0.5},
                                       {Vec3(-20, -40 * s, 0), Vec3(0.5, s, 0), 0.5}};
  std::vector<double> q_w(weight.size());
  const QualityResult r = evaluator.evaluate(tripod, q_w);
  std::printf("force closure %d, Q_eps %.16g N, Q_w %.16g N\n", r.force_closure ? 1 : 0, r.q_eps,
              q_w[0]);

  // Q_eps as `gwsweep eval examples/grasps/tripod_sphere.csv --torque-scale 40` prints it; Q_w is
  // exact: the three fingers push tangentially, so holding 1.962 N takes 1.962 / mu of normal force.
  const double known_q_eps = 0.2759251556860989;
  const double exact_q_w = 1.962 / 0.5;
  bool ok = true;
  if (!r.force_closure) {
    std::fprintf(stderr, "tripod_q_eps: the tripod should be in force closure\n");
    ok = false;
  }
  if (!near(r.q_eps, known_q_eps, 1e-9)) {
    std::fprintf(stderr, "tripod_q_eps: Q_eps %.17g, expected %.17g\n", r.q_eps, known_q_eps);
    ok = false;
  }
  if (!near(q_w[0], exact_q_w, 1e-9)) {
    std::fprintf(stderr, "tripod_q_eps: Q_w %.17g, expected %.17g\n", q_w[0], exact_q_w);
    ok = false;
  }
  return ok ? 0 : 1;
}
