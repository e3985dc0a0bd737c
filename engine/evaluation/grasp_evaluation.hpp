#pragma once
// The grasp-evaluation API: contacts in, metrics out. Owns a wrench buffer and a kernel
// workspace, so one GraspEvaluator per thread evaluates grasps without allocating.

#include <span>
#include <string>
#include <vector>

#include "kernels/contact_models.hpp"
#include "kernels/grasp_quality.hpp"
#include "kernels/minkowski_gws.hpp"

namespace gwsweep {

/// A disturbance in physical units: force (N) and torque (N*mm about the torque reference point)
/// that act on the object. The grasp must apply the opposite wrench.
struct Disturbance {
  std::string name;
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
};

struct GraspEvalOptions {
  ContactModel model;
  TorqueFrame frame;
  Space space;
  QualityOptions quality;      ///< e.g. whether to count merged facets (l1 only)
  GwsNorm norm = GwsNorm::l1;  ///< linf: each contact's normal force bounded (n_facets is -1)
};

class GraspEvaluator {
 public:
  GraspEvaluator(GraspEvalOptions options, std::vector<Disturbance> disturbances);

  /// Evaluates the grasp made of `contacts` (unit inward normals, mu >= 0). q_w must have one slot
  /// per disturbance. An empty contact list gives a result with force_closure = false and every
  /// Q_w = +inf except 0 for zero disturbances.
  QualityResult evaluate(std::span<const Contact> contacts, std::span<double> q_w);

  /// Replaces disturbance `index`'s force (N) and torque (N*mm) for later evaluations; its name is
  /// kept. Allocation-free. Precondition: index < disturbances().size().
  void set_disturbance(std::size_t index, const Vec3& force, const Vec3& torque);

  const GraspEvalOptions& options() const { return options_; }
  const std::vector<Disturbance>& disturbances() const { return disturbances_; }

 private:
  GraspEvalOptions options_;
  std::vector<Disturbance> disturbances_;
  std::vector<Wrench> disturbance_wrenches_;
  std::vector<Wrench> wrench_buffer_;
  QualityWorkspace workspace_;
  LinfWorkspace linf_workspace_;
};

}  // namespace gwsweep
