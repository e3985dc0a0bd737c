#include "testing/oracles/random_grasps.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace gwsweep::oracle {

Vec3 random_unit_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  for (;;) {
    Vec3 v(g(rng), g(rng), g(rng));
    const double n = v.norm();
    if (n > 1e-6) return v / n;
  }
}

std::vector<Contact> random_sphere_grasp(std::mt19937_64& rng, int count, double radius,
                                         double mu) {
  std::vector<Contact> contacts;
  for (int i = 0; i < count; ++i) {
    const Vec3 u = random_unit_vector(rng);
    contacts.push_back({radius * u, -u, mu});
  }
  return contacts;
}

std::vector<Contact> random_tripod(std::mt19937_64& rng, double radius, double mu) {
  // Thumb at a random direction; index and middle roughly opposite, 30-50 degrees apart.
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  const Vec3 thumb = random_unit_vector(rng);
  Vec3 side = thumb.cross(random_unit_vector(rng)).normalized();
  std::vector<Contact> contacts;
  contacts.push_back({radius * thumb, -thumb, mu});
  for (int k = 0; k < 2; ++k) {
    const double a = (k == 0 ? 0.35 : -0.35) + jitter(rng);
    Vec3 d = (-thumb + std::tan(a) * side + jitter(rng) * thumb.cross(side)).normalized();
    contacts.push_back({radius * d, -d, mu});
  }
  return contacts;
}

std::vector<Wrench> grasp_wrenches(std::span<const Contact> contacts, const ContactModel& model,
                                   const TorqueFrame& frame) {
  const int k = wrenches_per_contact(model);
  std::vector<Wrench> out(contacts.size() * k);
  for (std::size_t i = 0; i < contacts.size(); ++i)
    contact_wrenches(contacts[i], model, frame, std::span<Wrench>(out).subspan(i * k, k));
  return out;
}

std::vector<Eigen::VectorXd> to_dynamic(std::span<const Wrench> wrenches) {
  std::vector<Eigen::VectorXd> out;
  for (const Wrench& w : wrenches) out.push_back(w);
  return out;
}

std::vector<Eigen::VectorXd> to_dynamic(std::span<const Wrench> wrenches,
                                        std::span<const int> coords) {
  std::vector<Eigen::VectorXd> out;
  for (const Wrench& w : wrenches) {
    Eigen::VectorXd v(coords.size());
    for (std::size_t j = 0; j < coords.size(); ++j) v[j] = w[coords[j]];
    out.push_back(v);
  }
  return out;
}

}  // namespace gwsweep::oracle
