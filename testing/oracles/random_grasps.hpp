#pragma once
// Seeded random grasps on a sphere for property tests and benchmarks: the reference paper's
// setting (fingertips on a sphere, inward normals, torque about the centre).

#include <random>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "kernels/contact_models.hpp"

namespace gwsweep::oracle {

/// A uniformly random point on the unit sphere.
Vec3 random_unit_vector(std::mt19937_64& rng);

/// `count` contacts at random points of the sphere of `radius` centred at the origin, inward
/// normals, friction `mu`. With `spread` < 1 the contacts are drawn within a cap around
/// random directions that keep a tripod-like spread (first contact opposite the others).
std::vector<Contact> random_sphere_grasp(std::mt19937_64& rng, int count, double radius, double mu);

/// A tripod in the style of the reference paper: thumb opposite two fingers, each jittered.
std::vector<Contact> random_tripod(std::mt19937_64& rng, double radius, double mu);

/// All wrenches of the contacts under `model` about `frame`.
std::vector<Wrench> grasp_wrenches(std::span<const Contact> contacts, const ContactModel& model,
                                   const TorqueFrame& frame);

/// Copies to dynamic vectors (the oracles' input), optionally keeping only coordinates `coords`.
std::vector<Eigen::VectorXd> to_dynamic(std::span<const Wrench> wrenches);
std::vector<Eigen::VectorXd> to_dynamic(std::span<const Wrench> wrenches,
                                        std::span<const int> coords);

}  // namespace gwsweep::oracle
