#include "engine/evaluation/grasp_evaluation.hpp"

namespace gwsweep {

GraspEvaluator::GraspEvaluator(GraspEvalOptions options, std::vector<Disturbance> disturbances)
    : options_(options), disturbances_(std::move(disturbances)) {
  disturbance_wrenches_.reserve(disturbances_.size());
  for (const Disturbance& d : disturbances_)
    disturbance_wrenches_.push_back(to_wrench(d.force, d.torque, options_.frame));
}

void GraspEvaluator::set_disturbance(std::size_t index, const Vec3& force, const Vec3& torque) {
  disturbances_[index].force = force;
  disturbances_[index].torque = torque;
  disturbance_wrenches_[index] = to_wrench(force, torque, options_.frame);
}

QualityResult GraspEvaluator::evaluate(std::span<const Contact> contacts, std::span<double> q_w) {
  const int per_contact = wrenches_per_contact(options_.model);
  const std::size_t n = contacts.size() * static_cast<std::size_t>(per_contact);
  if (wrench_buffer_.size() < n) wrench_buffer_.resize(n);
  for (std::size_t i = 0; i < contacts.size(); ++i)
    contact_wrenches(contacts[i], options_.model, options_.frame,
                     std::span<Wrench>(wrench_buffer_).subspan(i * per_contact, per_contact));
  const std::span<const Wrench> wrenches(wrench_buffer_.data(), n);
  if (options_.norm == GwsNorm::linf)
    return evaluate_quality_linf(wrenches, per_contact, disturbance_wrenches_, options_.space,
                                 linf_workspace_, q_w);
  return evaluate_quality(wrenches, disturbance_wrenches_, options_.space, workspace_, q_w,
                          options_.quality);
}

}  // namespace gwsweep
