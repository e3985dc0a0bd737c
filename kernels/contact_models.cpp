#include "kernels/contact_models.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace gwsweep {
namespace {

// The 20 unit directions of the sfc linearisation (docs/semantics.md 2): latitudes 90, 45, 0, -45, -90
// degrees with 1, 5, 8, 5, 1 longitudes th = 2 pi k / count.
struct SfcDirections {
  Vec3 u[20];
  SfcDirections() {
    const double latitudes[5] = {90.0, 45.0, 0.0, -45.0, -90.0};
    const int counts[5] = {1, 5, 8, 5, 1};
    int k = 0;
    for (int band = 0; band < 5; ++band) {
      const double ph = latitudes[band] * std::numbers::pi / 180.0;
      for (int j = 0; j < counts[band]; ++j) {
        const double th = 2.0 * std::numbers::pi * j / counts[band];
        u[k++] = Vec3(std::cos(th) * std::cos(ph), std::sin(th) * std::cos(ph), std::sin(ph));
      }
    }
  }
};
const SfcDirections kSfcDirections;

constexpr int kSfcWrenches = 20;

// Below this tangential length a direction of kSfcDirections is a pole (see the graspit mapping).
constexpr double kPoleTangential = 1e-9;

// cos and sin of the pcwf edge angles th_j = 2 pi j / edges, for the last edge count this thread
// used. A study evaluates millions of contacts with one count; recomputing the same cos/sin for
// each was about a fifth of the kernel's time in projection studies. The values are those of
// std::cos/std::sin of the same th, so the wrenches are bit for bit what they were.
struct EdgeDirections {
  int edges = 0;
  double cos[kMaxFrictionEdges];
  double sin[kMaxFrictionEdges];
};

const EdgeDirections& edge_directions(int edges) {
  thread_local EdgeDirections table;
  if (table.edges != edges) {
    for (int j = 0; j < edges; ++j) {
      const double th = 2.0 * std::numbers::pi * j / edges;
      table.cos[j] = std::cos(th);
      table.sin[j] = std::sin(th);
    }
    table.edges = edges;
  }
  return table;
}

}  // namespace

int wrenches_per_contact(const ContactModel& model) {
  switch (model.kind) {
    case ContactModelKind::frictionless:
      return 1;
    case ContactModelKind::pcwf:
      return model.edges;
    case ContactModelKind::sfc:
      return kSfcWrenches;
  }
  return 0;
}

void tangent_frame(const Vec3& n, Vec3& t1, Vec3& t2) {
  const Vec3 helper = std::abs(n.x()) > 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  t1 = n.cross(helper).normalized();
  t2 = n.cross(t1);
}

void contact_wrenches(const Contact& contact, const ContactModel& model, const TorqueFrame& frame,
                      std::span<Wrench> out) {
  const Vec3& n = contact.normal;
  const Vec3 r = contact.point - frame.reference;
  const double inv_rho = 1.0 / frame.torque_scale;
  // A force f applied at p gives the wrench [f ; (p - c) x f / rho].
  auto force_wrench = [&](const Vec3& f) {
    Wrench w;
    w.head<3>() = f;  // fixed-size halves: see to_wrench
    w.tail<3>() = r.cross(f) * inv_rho;
    return w;
  };

  if (model.kind == ContactModelKind::frictionless) {
    out[0] = force_wrench(n);
    return;
  }
  Vec3 t1, t2;
  tangent_frame(n, t1, t2);
  const double mu = contact.mu;

  if (model.kind == ContactModelKind::pcwf) {
    // Inscribed polygon of the friction cone, first edge along t1.
    if (model.edges <= kMaxFrictionEdges) {
      const EdgeDirections& directions = edge_directions(model.edges);
      for (int j = 0; j < model.edges; ++j) {
        out[j] = force_wrench(n + mu * (directions.cos[j] * t1 + directions.sin[j] * t2));
      }
      return;
    }
    // More edges than any input may ask for (a library caller's own model): computed directly.
    for (int j = 0; j < model.edges; ++j) {
      const double th = 2.0 * std::numbers::pi * j / model.edges;
      out[j] = force_wrench(n + mu * (std::cos(th) * t1 + std::sin(th) * t2));
    }
    return;
  }

  // sfc: elliptic limit surface (|f_t|/mu)^2 + (tau_n/(mu e))^2 <= f_n^2 at f_n = 1.
  const double e = model.torsion_length;
  for (int k = 0; k < kSfcWrenches; ++k) {
    Vec3 u = kSfcDirections.u[k];
    if (model.sampling == SfcSampling::graspit) {
      // GraspIt: scale u radially onto the ellipsoid with semi-axes (1, 1, e), then use the
      // point's coordinates as (tangential x, tangential y, torsion) directly.
      const double denom =
          std::sqrt(u.x() * u.x() + u.y() * u.y() + (e > 0 ? u.z() * u.z() / (e * e) : 0.0));
      if (e > 0) {
        u /= denom;
      } else {
        // Zero torsion length: the ellipsoid is flat; keep the tangential part of the direction.
        // The poles (latitude +-90 degrees) give f = n: their tangential parts are cos(pi/2) =
        // 6e-17, not 0, so they are recognised by size (the other directions' are >= cos(45°)).
        const double t = std::hypot(u.x(), u.y());
        u = t > kPoleTangential ? Vec3(u.x() / t, u.y() / t, 0.0) : Vec3::Zero();
      }
      const Vec3 f = n + mu * (u.x() * t1 + u.y() * t2);
      Wrench w = force_wrench(f);
      w.tail<3>() += (mu * u.z()) * n * inv_rho;
      out[k] = w;
    } else {
      const Vec3 f = n + mu * (u.x() * t1 + u.y() * t2);
      Wrench w = force_wrench(f);
      w.tail<3>() += (mu * e * u.z()) * n * inv_rho;
      out[k] = w;
    }
  }
}

}  // namespace gwsweep
