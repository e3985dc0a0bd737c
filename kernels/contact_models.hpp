#pragma once
// Linearised contact models (docs/semantics.md section 2): each contact becomes a finite set of
// unit-normal-force wrenches.

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include "kernels/wrench.hpp"

namespace gwsweep {

/// The most friction-cone edges a pcwf contact may have (the input files and the command line
/// refuse more): 256 edges approximate the circular cone within 0.008% of its radius, and more
/// only multiply the hull's size.
inline constexpr int kMaxFrictionEdges = 256;

enum class ContactModelKind { frictionless, pcwf, sfc };

/// How the sfc model maps its 20 unit directions onto the limit surface.
/// parametric (default): f = n + mu (u1 t1 + u2 t2), tau_n = mu e u3.
/// graspit: each direction scaled radially onto the ellipsoid with semi-axes (1, 1, e), as GraspIt.
enum class SfcSampling { parametric, graspit };

/// The names as every input spells them (command line, TOML, recorded eval arguments, Python,
/// provenance), in the enums' order: one table each, so the spellings cannot drift apart.
inline constexpr std::array<std::string_view, 3> kContactModelNames = {"frictionless", "pcwf",
                                                                       "sfc"};
inline constexpr std::array<std::string_view, 2> kSfcSamplingNames = {"parametric", "graspit"};

/// The enumerator whose name in `names` (in the enum's order) is `name`, or nothing.
template <typename Enum, std::size_t N>
constexpr std::optional<Enum> enum_named(const std::array<std::string_view, N>& names,
                                         std::string_view name) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == name) return static_cast<Enum>(i);
  return std::nullopt;
}

constexpr std::string_view contact_model_kind_name(ContactModelKind kind) {
  return kContactModelNames[static_cast<std::size_t>(kind)];
}
constexpr std::optional<ContactModelKind> contact_model_kind_named(std::string_view name) {
  return enum_named<ContactModelKind>(kContactModelNames, name);
}
constexpr std::string_view sfc_sampling_name(SfcSampling sampling) {
  return kSfcSamplingNames[static_cast<std::size_t>(sampling)];
}
constexpr std::optional<SfcSampling> sfc_sampling_named(std::string_view name) {
  return enum_named<SfcSampling>(kSfcSamplingNames, name);
}
static_assert(contact_model_kind_named("sfc") == ContactModelKind::sfc &&
              sfc_sampling_named("graspit") == SfcSampling::graspit &&
              !contact_model_kind_named("hard"));

struct ContactModel {
  ContactModelKind kind = ContactModelKind::pcwf;
  int edges = 8;                ///< pcwf friction-cone edges, in [3, kMaxFrictionEdges]
  double torsion_length = 0.0;  ///< sfc torsion length e (mm), >= 0
  SfcSampling sampling = SfcSampling::parametric;
};

/// A fingertip contact: point p (mm), unit inward normal n, friction coefficient mu >= 0.
struct Contact {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  double mu = 0.5;
};

/// Number of wrenches one contact yields under the model (1, edges, or 20).
int wrenches_per_contact(const ContactModel& model);

/// Tangent frame of docs/semantics.md 2: t1 = normalize(n x e_x), or normalize(n x e_z) when
/// |n . e_x| > 0.9; t2 = n x t1. Precondition: n is a unit vector.
void tangent_frame(const Vec3& n, Vec3& t1, Vec3& t2);

/// Writes the contact's wrenches_per_contact(model) wrenches into out[0..k).
/// Preconditions: out.size() >= wrenches_per_contact(model); contact.normal is unit length.
void contact_wrenches(const Contact& contact, const ContactModel& model, const TorqueFrame& frame,
                      std::span<Wrench> out);

}  // namespace gwsweep
