#include "engine/geometry/embree_scene.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/geometry/closest_point_triangle.hpp"

namespace gwsweep {

namespace {

// Embree culls BVH nodes in single precision, against bounds of float-rounded vertices, while we
// measure distances in double on the original vertices. Shrinking the query radius to our exact
// best distance could then cull a triangle that is (by a float rounding) nearer; shrinking it to
// a slightly larger radius keeps the search conservative. 1e-5 is ~100 float epsilons.
constexpr double kQueryRadiusSlack = 1e-5;

std::string embree_error_text(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
    default:
      return "unknown error";
  }
}

}  // namespace

struct EmbreeMeshScene::Impl {
  TriangleMesh mesh;
  std::vector<Vec3> inward_normals;  // per face; zero for zero-area faces
  double coordinate_scale = 0.0;     // largest |vertex coordinate|, for the radius slack
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  void check_device(const char* step) const {
    const RTCError code = rtcGetDeviceError(device);
    if (code != RTC_ERROR_NONE)
      throw std::runtime_error(std::string("Embree failed to ") + step + ": " +
                               embree_error_text(code));
  }
};

namespace {

// Per-query state on the caller's stack: the search never allocates.
struct QueryState {
  const EmbreeMeshScene::Impl* impl;
  Vec3 marker;
  double slack;  // absolute part of the radius slack, mm
  double best_d2;
  int best_face;
  Vec3 best_point;
};

// Embree calls this for every triangle whose bounds meet the current query sphere.
bool closest_point_callback(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<QueryState*>(args->userPtr);
  const int face = static_cast<int>(args->primID);
  const EmbreeMeshScene::Impl& impl = *state->impl;
  if (impl.inward_normals[face].squaredNorm() == 0.0) return false;

  const auto& t = impl.mesh.triangles[face];
  const Vec3 x = closest_point_on_triangle(state->marker, impl.mesh.vertices[t[0]],
                                           impl.mesh.vertices[t[1]], impl.mesh.vertices[t[2]]);
  const double d2 = (state->marker - x).squaredNorm();
  const bool nearer = d2 < state->best_d2 || (d2 == state->best_d2 && face < state->best_face);
  if (!nearer) return false;
  state->best_d2 = d2;
  state->best_face = face;
  state->best_point = x;

  // Shrink the search sphere (never grow it: Embree forbids that).
  const double padded = std::sqrt(d2) * (1.0 + kQueryRadiusSlack) + state->slack;
  const float radius = static_cast<float>(padded);
  if (radius < args->query->radius) {
    args->query->radius = radius;
    return true;
  }
  return false;
}

}  // namespace

EmbreeMeshScene::EmbreeMeshScene(TriangleMesh mesh) : impl_(std::make_unique<Impl>()) {
  Impl& impl = *impl_;
  impl.mesh = std::move(mesh);
  const TriangleMesh& m = impl.mesh;

  // Face normals once, up front: a query then only reads them.
  impl.inward_normals.resize(m.triangles.size(), Vec3::Zero());
  bool any_area = false;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const Vec3 area = triangle_area_vector(m, static_cast<int>(f));
    const double len = area.norm();
    if (len > 0.0 && std::isfinite(len)) {
      impl.inward_normals[f] = -area / len;  // outward winding, so inward is the negative
      any_area = true;
    }
  }
  if (!any_area) throw std::invalid_argument("mesh has no triangle of non-zero area");
  for (const Vec3& v : m.vertices)
    impl.coordinate_scale = std::max(impl.coordinate_scale, v.cwiseAbs().maxCoeff());

  impl.device = rtcNewDevice(nullptr);
  if (!impl.device)
    throw std::runtime_error("Embree failed to create a device: " +
                             embree_error_text(rtcGetDeviceError(nullptr)));
  impl.scene = rtcNewScene(impl.device);
  impl.check_device("create a scene");
  rtcSetSceneBuildQuality(impl.scene, RTC_BUILD_QUALITY_HIGH);

  // Copy the mesh into Embree's own (padded, aligned) buffers as float.
  RTCGeometry geometry = rtcNewGeometry(impl.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  impl.check_device("create a triangle geometry");
  auto* vertex = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                             RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                             m.vertices.size()));
  auto* index = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), m.triangles.size()));
  if (!vertex || !index) {
    rtcReleaseGeometry(geometry);
    impl.check_device("allocate geometry buffers");
    throw std::runtime_error("Embree failed to allocate geometry buffers");
  }
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) vertex[3 * i + k] = static_cast<float>(m.vertices[i][k]);
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) index[3 * f + k] = static_cast<unsigned>(m.triangles[f][k]);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(impl.scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(impl.scene);
  impl.check_device("build the scene");
}

EmbreeMeshScene::~EmbreeMeshScene() = default;
EmbreeMeshScene::EmbreeMeshScene(EmbreeMeshScene&&) noexcept = default;
EmbreeMeshScene& EmbreeMeshScene::operator=(EmbreeMeshScene&&) noexcept = default;

const TriangleMesh& EmbreeMeshScene::mesh() const { return impl_->mesh; }

const Vec3& EmbreeMeshScene::inward_normal(int face) const { return impl_->inward_normals[face]; }

SurfacePoint EmbreeMeshScene::closest_point(const Vec3& marker) const {
  const Impl& impl = *impl_;
  QueryState state{&impl,
                   marker,
                   kQueryRadiusSlack * (impl.coordinate_scale + marker.cwiseAbs().maxCoeff()),
                   std::numeric_limits<double>::infinity(),
                   -1,
                   Vec3::Zero()};

  RTCPointQuery query;
  query.x = static_cast<float>(marker.x());
  query.y = static_cast<float>(marker.y());
  query.z = static_cast<float>(marker.z());
  query.time = 0.0f;
  query.radius = std::numeric_limits<float>::infinity();
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(impl.scene, &query, &context, closest_point_callback, &state);

  // Defensive: should Embree report no candidate at all, scan every face instead.
  if (state.best_face < 0) {
    RTCPointQueryFunctionArguments args{};
    args.query = &query;
    args.userPtr = &state;
    for (std::size_t f = 0; f < impl.mesh.triangles.size(); ++f) {
      args.primID = static_cast<unsigned>(f);
      closest_point_callback(&args);
    }
  }

  SurfacePoint out;
  out.point = state.best_point;
  out.face = state.best_face;
  out.inward_normal = impl.inward_normals[state.best_face];
  out.distance = std::sqrt(state.best_d2);
  return out;
}

}  // namespace gwsweep
