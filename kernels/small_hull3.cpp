#include "kernels/small_hull3.hpp"

#include <bit>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "kernels/hull/union_find.hpp"
#include "kernels/tolerances.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace gwsweep {
namespace {

constexpr int kNext[3] = {1, 2, 0};
constexpr int kPrev[3] = {2, 0, 1};

// The general hull decides full dimension by its own greedy simplex (affine_basis.hpp). This one
// accepts only when its initial tetrahedron is thicker than kMargin * eps in every direction: then
// no plane has every point within eps of it, so the general hull would find the input full-
// dimensional too, and the two never disagree about whether a hull exists.
constexpr double kMargin = tol::kSmallHullMargin;
using hull_constants::kPointPadding;

int lowest_bit(std::uint64_t m) { return __builtin_ctzll(m); }

// The initial tetrahedron's facets (positions in its four points) and the facet across each of
// their edges; an edge reference is facet * 4 + slot, so kBack has the slot of each edge back.
constexpr int kFaces[4][3] = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {0, 2, 3}};
constexpr int kNeighbors[4][3] = {{2, 3, 1}, {2, 0, 3}, {3, 0, 1}, {2, 1, 0}};
constexpr auto kBack = [] {
  std::array<std::array<int, 3>, 4> back{};
  for (int f = 0; f < 4; ++f)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (kNeighbors[kNeighbors[f][i]][j] == f) back[f][i] = j;
  return back;
}();

// The passes over the points are written once, over the lane width: Lanes<W> has the same
// operations for W = 4 (AVX2), 2 (SSE2) and 1 (plain doubles), so every width computes each
// point's distance by the same operations in the same order and gives the same bits.
template <int W>
struct Lanes;
#if defined(__AVX2__)
template <>
struct Lanes<4> {
  using V = __m256d;
  static V set1(double x) { return _mm256_set1_pd(x); }
  static V load(const double* p) { return _mm256_load_pd(p); }  // 32-byte aligned
  static void store(double* p, V v) { _mm256_store_pd(p, v); }
  static V add(V a, V b) { return _mm256_add_pd(a, b); }
  static V mul(V a, V b) { return _mm256_mul_pd(a, b); }
  static V max(V a, V b) { return _mm256_max_pd(a, b); }
  static double max_lane(V v) {
    const __m128d half = _mm_max_pd(_mm256_castpd256_pd128(v), _mm256_extractf128_pd(v, 1));
    return std::max(_mm_cvtsd_f64(half), _mm_cvtsd_f64(_mm_unpackhi_pd(half, half)));
  }
};
#endif
#if defined(__SSE2__)
template <>
struct Lanes<2> {
  using V = __m128d;
  static V set1(double x) { return _mm_set1_pd(x); }
  static V load(const double* p) { return _mm_load_pd(p); }  // 16-byte aligned
  static void store(double* p, V v) { _mm_store_pd(p, v); }
  static V add(V a, V b) { return _mm_add_pd(a, b); }
  static V mul(V a, V b) { return _mm_mul_pd(a, b); }
  static V max(V a, V b) { return _mm_max_pd(a, b); }
  static double max_lane(V v) {
    return std::max(_mm_cvtsd_f64(v), _mm_cvtsd_f64(_mm_unpackhi_pd(v, v)));
  }
};
#endif
template <>
struct Lanes<1> {
  using V = double;
  static V set1(double x) { return x; }
  static V load(const double* p) { return *p; }
  static void store(double* p, V v) { *p = v; }
  static V add(V a, V b) { return a + b; }
  static V mul(V a, V b) { return a * b; }
  static V max(V a, V b) { return std::max(a, b); }
  static double max_lane(V v) { return v; }
};
#if defined(__AVX2__)
constexpr int kPointLanes = 4;
#elif defined(__SSE2__)
constexpr int kPointLanes = 2;
#else
constexpr int kPointLanes = 1;
#endif
static_assert(2 * kPointLanes <= hull_constants::kPointPadding,
              "the passes read past the last point");

}  // namespace

bool SmallHull3::build(std::span<const Eigen::Vector3d> points, double eps) {
  return build_impl(points, eps, {}, false);
}

bool SmallHull3::build_targeted(std::span<const Eigen::Vector3d> points, double eps,
                                std::span<const Eigen::Vector3d> rays) {
  return build_impl(points, eps, rays, true);
}

bool SmallHull3::build_impl(std::span<const Eigen::Vector3d> points, double eps,
                            std::span<const Eigen::Vector3d> rays, bool targeted) {
  const int n = static_cast<int>(points.size());
  n_packed_ = 0;
  packed_ = true;
  whole_ = true;
  targeting_ = false;
  if (n < 4 || n > kMaxPoints || !(eps > 0.0)) return false;
  eps2_ = eps * eps;
  n_points_ = n;
  // The lanes past the last point (the passes take up to eight at a time): zero points, never pending.
  for (int i = n; i < n + kPointPadding; ++i) px_[i] = py_[i] = pz_[i] = 0.0;
  for (int i = 0; i < n; ++i) {
    px_[i] = points[i][0];
    py_[i] = points[i][1];
    pz_[i] = points[i][2];
  }

  used_ = 0;
  n_outside_facets_ = 0;
  step_ = 0;
  // Targeting needs every ray finite, and at most kMaxRays of them; otherwise the whole hull.
  if (targeted) {
    targeted = rays.size() <= static_cast<std::size_t>(kMaxRays);
    for (const Eigen::Vector3d& u : rays) targeted &= u.allFinite();
  }
  targeting_ = targeted;  // before initial_simplex: the targeted build keeps no outside sets
  if (!initial_simplex(n, eps)) return false;
  if (targeted) {
    const int outcome = build_targets(rays);
    if (outcome < 0) return false;
    if (outcome == 0) {
      whole_ = false;
      packed_ = false;  // packed on first use
      return true;
    }
  }

  // Each step adds the point furthest above its facet, over all facets (as the general hull).
  for (;;) {
    // A dead facet's distance is -1 and an empty one's 0, so only live facets with outside
    // points can win or stay.
    // The comparisons are on the distances' bits as signed integers (the same order for these
    // values: -1, 0 and positive doubles), which the compiler turns into conditional moves
    // where a double comparison became a mispredicted jump.
    int best = -1;
    std::int64_t best_key = 0;
    int kept = 0;
    for (int k = 0; k < n_outside_facets_; ++k) {
      const int f = outside_facets_[k];
      const std::int64_t key = std::bit_cast<std::int64_t>(furthest_distance_[f]);
      outside_facets_[kept] = static_cast<std::uint16_t>(f);
      kept += key > 0;
      best = key > best_key ? f : best;
      best_key = std::max(best_key, key);
    }
    n_outside_facets_ = kept;
    if (best < 0) break;
    if (!add_point(best, furthest_[best])) return false;
  }
  pack();
  return true;
}

// The width of the tetrahedron (its smallest extent over all directions): the smallest of its
// four heights and its three distances between opposite edges, 6V / |face cross product| and
// 6V / |edge cross product| (the narrowest direction is normal to a face or to two opposite
// edges).
double SmallHull3::tetrahedron_width(const std::array<int, 4>& t) const {
  auto vec = [&](int from, int to) {
    return Eigen::Vector3d(px_[to] - px_[from], py_[to] - py_[from], pz_[to] - pz_[from]);
  };
  const Eigen::Vector3d ab = vec(t[0], t[1]), ac = vec(t[0], t[2]), ad = vec(t[0], t[3]);
  const Eigen::Vector3d bc = vec(t[1], t[2]), bd = vec(t[1], t[3]), cd = vec(t[2], t[3]);
  const double six_volume = std::abs(ab.dot(ac.cross(ad)));
  const double widest2 =
      std::max({ab.cross(ac).squaredNorm(), ab.cross(ad).squaredNorm(), ac.cross(ad).squaredNorm(),
                bc.cross(bd).squaredNorm(), ab.cross(cd).squaredNorm(), ac.cross(bd).squaredNorm(),
                ad.cross(bc).squaredNorm()});
  return widest2 > 0.0 ? six_volume / std::sqrt(widest2) : 0.0;
}

// The general hull's greedy simplex (see initial_simplex). Returns false when it is not clearly
// full-dimensional either.
bool SmallHull3::greedy_simplex(int n, double eps, const std::array<int, 3>& lo,
                                const std::array<double, 3>& lo_v,
                                const std::array<double, 3>& hi_v, std::array<int, 4>& t) const {
  int first = 0;
  double best_extent = -1.0;
  for (int axis = 0; axis < 3; ++axis) {
    if (hi_v[axis] - lo_v[axis] > best_extent) {
      best_extent = hi_v[axis] - lo_v[axis];
      first = lo[axis];
    }
  }
  const double ox = px_[first], oy = py_[first], oz = pz_[first];

  int second = first;
  double length2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double dx = px_[i] - ox, dy = py_[i] - oy, dz = pz_[i] - oz;
    const double d2 = dx * dx + dy * dy + dz * dz;
    second = d2 > length2 ? i : second;
    length2 = std::max(length2, d2);
  }
  const double length = std::sqrt(length2);
  if (!(length > kMargin * eps)) return false;
  const double ux = (px_[second] - ox) / length, uy = (py_[second] - oy) / length,
               uz = (pz_[second] - oz) / length;

  // Distance from the line by a cross product (no cancellation for points near the line).
  int third = first;
  double height2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double dx = px_[i] - ox, dy = py_[i] - oy, dz = pz_[i] - oz;
    const double cx = dy * uz - dz * uy, cy = dz * ux - dx * uz, cz = dx * uy - dy * ux;
    const double h2 = cx * cx + cy * cy + cz * cz;
    third = h2 > height2 ? i : third;
    height2 = std::max(height2, h2);
  }
  if (!(std::sqrt(height2) > kMargin * eps)) return false;

  const double ex = px_[second] - ox, ey = py_[second] - oy, ez = pz_[second] - oz;
  const double fx = px_[third] - ox, fy = py_[third] - oy, fz = pz_[third] - oz;
  const double nx = ey * fz - ez * fy, ny = ez * fx - ex * fz, nz = ex * fy - ey * fx;
  int fourth = first;
  double depth = 0.0;
  for (int i = 0; i < n; ++i) {
    const double d = std::abs((px_[i] - ox) * nx + (py_[i] - oy) * ny + (pz_[i] - oz) * nz);
    fourth = d > depth ? i : fourth;
    depth = std::max(depth, d);
  }
  t = {first, second, third, fourth};
  return tetrahedron_width(t) > kMargin * eps;
}

// Six times the signed volume of the tetrahedron: (t1 - t0) . ((t2 - t0) x (t3 - t0)).
[[gnu::always_inline]] inline double SmallHull3::six_volume(const std::array<int, 4>& t) const {
  const double ax = px_[t[1]] - px_[t[0]], ay = py_[t[1]] - py_[t[0]], az = pz_[t[1]] - pz_[t[0]];
  const double bx = px_[t[2]] - px_[t[0]], by = py_[t[2]] - py_[t[0]], bz = pz_[t[2]] - pz_[t[0]];
  const double cx = px_[t[3]] - px_[t[0]], cy = py_[t[3]] - py_[t[0]], cz = pz_[t[3]] - pz_[t[0]];
  return ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
}

// The initial tetrahedron, then its four facets counter-clockwise seen from outside and the
// points above each. First try: the extremes of the axis of largest extent and the two of the
// other four axis extremes that make the largest tetrahedron with them (one pass over the
// points). When that is not clearly full-dimensional, the general hull's
// greedy simplex (affine_basis.hpp): the minimum along the axis of largest extent, the point
// farthest from it, the point farthest from their line, the point farthest from their plane.
bool SmallHull3::initial_simplex(int n, double eps) {
  // The extremes of the three axes in one pass.
  std::array<int, 3> lo = {0, 0, 0}, hi = {0, 0, 0};
  std::array<double, 3> lo_v = {px_[0], py_[0], pz_[0]}, hi_v = lo_v;
#if defined(__SSE2__)
  {
    // Two points per instruction (even and odd lanes), each axis's minimum and maximum with
    // their indices (as doubles) kept by masks; the lanes are combined at the end, and the last
    // point of an odd count is taken after them.
    const double* const coord[3] = {px_.data(), py_.data(), pz_.data()};
    __m128d lov[3], hiv[3], loi[3], hii[3];
    for (int a = 0; a < 3; ++a) {
      lov[a] = hiv[a] = _mm_set1_pd(coord[a][0]);
      loi[a] = hii[a] = _mm_setzero_pd();
    }
    __m128d index = _mm_set_pd(1.0, 0.0);
    const __m128d two = _mm_set1_pd(2.0);
    const int pairs = n / 2;
    for (int k = 0; k < pairs; ++k) {
      for (int a = 0; a < 3; ++a) {
        const __m128d c = _mm_loadu_pd(coord[a] + 2 * k);
        const __m128d below = _mm_cmplt_pd(c, lov[a]), above = _mm_cmpgt_pd(c, hiv[a]);
        lov[a] = _mm_min_pd(lov[a], c);
        hiv[a] = _mm_max_pd(hiv[a], c);
        loi[a] = _mm_or_pd(_mm_and_pd(below, index), _mm_andnot_pd(below, loi[a]));
        hii[a] = _mm_or_pd(_mm_and_pd(above, index), _mm_andnot_pd(above, hii[a]));
      }
      index = _mm_add_pd(index, two);
    }
    for (int a = 0; a < 3; ++a) {
      double lv[2], hv[2], li[2], hj[2];
      _mm_storeu_pd(lv, lov[a]);
      _mm_storeu_pd(hv, hiv[a]);
      _mm_storeu_pd(li, loi[a]);
      _mm_storeu_pd(hj, hii[a]);
      const bool low1 = lv[1]<lv[0], high1 = hv[1]> hv[0];
      lo_v[a] = low1 ? lv[1] : lv[0];
      lo[a] = static_cast<int>(low1 ? li[1] : li[0]);
      hi_v[a] = high1 ? hv[1] : hv[0];
      hi[a] = static_cast<int>(high1 ? hj[1] : hj[0]);
      if (n % 2) {
        const double c = coord[a][n - 1];
        if (c < lo_v[a]) {
          lo_v[a] = c;
          lo[a] = n - 1;
        }
        if (c > hi_v[a]) {
          hi_v[a] = c;
          hi[a] = n - 1;
        }
      }
    }
  }
#else
  for (int i = 1; i < n; ++i) {
    const double c[3] = {px_[i], py_[i], pz_[i]};
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis] = c[axis] < lo_v[axis] ? i : lo[axis];
      hi[axis] = c[axis] > hi_v[axis] ? i : hi[axis];
      lo_v[axis] = std::min(lo_v[axis], c[axis]);
      hi_v[axis] = std::max(hi_v[axis], c[axis]);
    }
  }
#endif
  std::array<int, 4> t{};
  {
    // The axis of largest extent gives the first edge; the largest of the six tetrahedra on it
    // and two of the other four extremes is the start.
    int axis = 0;
    for (int a = 1; a < 3; ++a) axis = hi_v[a] - lo_v[a] > hi_v[axis] - lo_v[axis] ? a : axis;
    int others[4], k = 0;
    for (int a = 0; a < 3; ++a)
      if (a != axis) {
        others[k++] = lo[a];
        others[k++] = hi[a];
      }
    double best = -1.0;
    for (int c = 0; c < 4; ++c)
      for (int d = c + 1; d < 4; ++d) {
        const std::array<int, 4> q = {lo[axis], hi[axis], others[c], others[d]};
        const double v = std::abs(six_volume(q));
        if (v > best) {
          best = v;
          t = q;
        }
      }
  }
  {
    // Clearly full-dimensional when its width (tetrahedron_width) exceeds kMargin * eps. Every
    // cross product there is of two edges no longer than the points' bounding-box diagonal, so
    // 6V > kMargin * eps * diagonal^2 implies it without the seven cross products.
    const double dx = hi_v[0] - lo_v[0], dy = hi_v[1] - lo_v[1], dz = hi_v[2] - lo_v[2];
    const bool wide = std::abs(six_volume(t)) > kMargin * eps * (dx * dx + dy * dy + dz * dz) ||
                      tetrahedron_width(t) > kMargin * eps;
    if (!wide && !greedy_simplex(n, eps, lo, lo_v, hi_v, t)) return false;
  }

  // The fourth point's side of the plane (t0, t1, t2), taken along (t1 - t0) x (t2 - t0).
  const double depth = six_volume(t);
  // With the fourth point below the plane of (t0, t1, t2), the facets (0,1,2), (0,3,1), (1,3,2)
  // and (0,2,3) are counter-clockwise seen from outside.
  if (depth > 0.0) std::swap(t[1], t[2]);
  interior_[0] = (px_[t[0]] + px_[t[1]] + px_[t[2]] + px_[t[3]]) / 4;
  interior_[1] = (py_[t[0]] + py_[t[1]] + py_[t[2]] + py_[t[3]]) / 4;
  interior_[2] = (pz_[t[0]] + pz_[t[1]] + pz_[t[2]] + pz_[t[3]]) / 4;
  for (int f = 0; f < 4; ++f) {
    for (int i = 0; i < 3; ++i) {
      topo_[f].vertex[i] = static_cast<std::uint8_t>(t[kFaces[f][i]]);
      topo_[f].neighbor[i] = kNeighbors[f][i] << 2 | kBack[f][i];
    }
    new_facet(f);
    if (!make_facet_plane(f)) return false;
  }
  used_ = 4;
  // Every other point to the first facet it is above.
  std::uint64_t rest = n == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
  for (int v : t) rest &= ~(std::uint64_t{1} << v);
  // The targeted build keeps no outside sets: every other point is pending (its checks pass
  // over all points anyway; rebuild_outside_sets assigns them if it falls back).
  if (targeting_) {
    pending_points_ = rest;
    for (int i = 0; i < n; ++i) pending_bias_[i] = 0.0;
    for (int v : t) pending_bias_[v] = -std::numeric_limits<double>::infinity();
    for (int i = n; i < n + kPointPadding; ++i)
      pending_bias_[i] = -std::numeric_limits<double>::infinity();  // past the last point
  } else {
    distribute(rest, 0, 4);
    for (int f = 0; f < 4; ++f) {
      furthest_distance_[f] = furthest_raw_[f] * inv_length_[f];
      outside_facets_[n_outside_facets_] = static_cast<std::uint16_t>(f);
      n_outside_facets_ += outside_[f] != 0;
    }
  }
  return true;
}

// The facet's plane through its three points, unnormalised: n = (v1 - v0) x (v2 - v0), outward
// because the facet is counter-clockwise seen from outside, offset from the centroid (smaller
// rounding than from one vertex). Declines a zero or non-finite normal, and a plane that does not
// have the interior point strictly inside (the orientation comes from the topology, so this only
// fails when rounding has broken it).
[[gnu::always_inline]] inline bool SmallHull3::make_facet_plane(int facet) {
  const auto& v = topo_[facet].vertex;
  const int i0 = v[0], i1 = v[1], i2 = v[2];
  const double x0 = px_[i0], y0 = py_[i0], z0 = pz_[i0];
  const double ux = px_[i1] - x0, uy = py_[i1] - y0, uz = pz_[i1] - z0;
  const double wx = px_[i2] - x0, wy = py_[i2] - y0, wz = pz_[i2] - z0;
  const double ax = uy * wz - uz * wy, ay = uz * wx - ux * wz, az = ux * wy - uy * wx;
  const double len2 = ax * ax + ay * ay + az * az;
  const double cx = x0 + px_[i1] + px_[i2], cy = y0 + py_[i1] + py_[i2],
               cz = z0 + pz_[i1] + pz_[i2];
  const double offset = -(ax * cx + ay * cy + az * cz) / 3;
  nx_[facet] = ax;
  ny_[facet] = ay;
  nz_[facet] = az;
  off_[facet] = offset;
  threshold2_[facet] = eps2_ * len2;
  inv_length_[facet] = 1.0 / std::sqrt(len2);
  depth_[facet] = -offset * inv_length_[facet];
  inv_neg_offset_[facet] = 1.0 / -offset;
  const double inside = ax * interior_[0] + ay * interior_[1] + az * interior_[2] + offset;
  return (len2 > 0.0) & (len2 <= std::numeric_limits<double>::max()) & (inside < 0.0);
}

[[gnu::always_inline]] inline void SmallHull3::new_facet(int facet) {
  alive_[facet] = 1;
  final_[facet] = 0;
  mark_[facet] = 0;
  if (targeting_) return;  // no outside sets (rebuild_outside_sets clears them if it falls back)
  outside_[facet] = 0;
  furthest_raw_[facet] = 0.0;
  furthest_[facet] = 0;
}

[[gnu::always_inline]] inline void SmallHull3::assign(int point, int facet, double raw_distance) {
  outside_[facet] |= std::uint64_t{1} << point;
  // Both distances are positive (or the initial 0), so their bits compare as integers: a
  // conditional move instead of a jump.
  const std::int64_t current = std::bit_cast<std::int64_t>(furthest_raw_[facet]);
  const std::int64_t candidate = std::bit_cast<std::int64_t>(raw_distance);
  const int current_point = furthest_[facet];
  furthest_raw_[facet] = std::bit_cast<double>(std::max(current, candidate));
  furthest_[facet] = static_cast<std::uint8_t>(candidate > current ? point : current_point);
}

// The planes of the new facets [base, base + count), all of the form (p, a, b): as
// make_facet_plane, the same operations in the same order, two facets per SSE2 instruction (the
// lane past an odd count repeats the last facet and writes the unused slot base + count).
template <int kCount>
[[gnu::always_inline]] inline bool SmallHull3::cone_planes(int base, int n, int p) {
  const int count = kCount > 0 ? kCount : n;
#if defined(__SSE2__)
  const __m128d x0 = _mm_set1_pd(px_[p]), y0 = _mm_set1_pd(py_[p]), z0 = _mm_set1_pd(pz_[p]);
  const __m128d eps2 = _mm_set1_pd(eps2_), third = _mm_set1_pd(3.0), one = _mm_set1_pd(1.0);
  const __m128d zero = _mm_setzero_pd(), largest = _mm_set1_pd(std::numeric_limits<double>::max());
  const __m128d ix = _mm_set1_pd(interior_[0]), iy = _mm_set1_pd(interior_[1]),
                iz = _mm_set1_pd(interior_[2]);
  int good = 3;
  for (int k = 0; k < count; k += 2) {
    const int f = base + k;
    const int g = k + 1 < count ? f + 1 : f;
    const int a0 = topo_[f].vertex[1], b0 = topo_[f].vertex[2];
    const int a1 = topo_[g].vertex[1], b1 = topo_[g].vertex[2];
    const __m128d ax = _mm_set_pd(px_[a1], px_[a0]), ay = _mm_set_pd(py_[a1], py_[a0]),
                  az = _mm_set_pd(pz_[a1], pz_[a0]);
    const __m128d bx = _mm_set_pd(px_[b1], px_[b0]), by = _mm_set_pd(py_[b1], py_[b0]),
                  bz = _mm_set_pd(pz_[b1], pz_[b0]);
    const __m128d ux = _mm_sub_pd(ax, x0), uy = _mm_sub_pd(ay, y0), uz = _mm_sub_pd(az, z0);
    const __m128d wx = _mm_sub_pd(bx, x0), wy = _mm_sub_pd(by, y0), wz = _mm_sub_pd(bz, z0);
    const __m128d nx = _mm_sub_pd(_mm_mul_pd(uy, wz), _mm_mul_pd(uz, wy));
    const __m128d ny = _mm_sub_pd(_mm_mul_pd(uz, wx), _mm_mul_pd(ux, wz));
    const __m128d nz = _mm_sub_pd(_mm_mul_pd(ux, wy), _mm_mul_pd(uy, wx));
    const __m128d len2 =
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(nx, nx), _mm_mul_pd(ny, ny)), _mm_mul_pd(nz, nz));
    const __m128d cx = _mm_add_pd(_mm_add_pd(x0, ax), bx), cy = _mm_add_pd(_mm_add_pd(y0, ay), by),
                  cz = _mm_add_pd(_mm_add_pd(z0, az), bz);
    const __m128d dot =
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(nx, cx), _mm_mul_pd(ny, cy)), _mm_mul_pd(nz, cz));
    const __m128d offset = _mm_div_pd(_mm_sub_pd(zero, dot), third);
    _mm_storeu_pd(&nx_[f], nx);
    _mm_storeu_pd(&ny_[f], ny);
    _mm_storeu_pd(&nz_[f], nz);
    _mm_storeu_pd(&off_[f], offset);
    _mm_storeu_pd(&threshold2_[f], _mm_mul_pd(eps2, len2));
    const __m128d inv_length = _mm_div_pd(one, _mm_sqrt_pd(len2));
    _mm_storeu_pd(&inv_length_[f], inv_length);
    _mm_storeu_pd(&depth_[f], _mm_mul_pd(_mm_sub_pd(zero, offset), inv_length));
    _mm_storeu_pd(&inv_neg_offset_[f], _mm_div_pd(one, _mm_sub_pd(zero, offset)));
    const __m128d inside = _mm_add_pd(
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(nx, ix), _mm_mul_pd(ny, iy)), _mm_mul_pd(nz, iz)), offset);
    const __m128d fine =
        _mm_and_pd(_mm_and_pd(_mm_cmpgt_pd(len2, zero), _mm_cmple_pd(len2, largest)),
                   _mm_cmplt_pd(inside, zero));
    good &= _mm_movemask_pd(fine);
  }
  return good == 3;
#else
  bool ok = true;
  for (int k = 0; k < count; ++k) ok &= make_facet_plane(base + k);
  (void)p;
  return ok;
#endif
}

// Each of `points` to the first of the facets [base, base + count) it is above by more than
// eps; a point above none is inside and dropped. Every facet is tested (two per instruction),
// so the inner loop's trip count is fixed within a step and the choice is a bit scan, not a jump.
void SmallHull3::distribute(std::uint64_t points, int base, int count) {
  const std::uint64_t facets = count == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << count) - 1;
  for (; points != 0; points &= points - 1) {
    const int i = lowest_bit(points);
    std::uint64_t hits = 0;  // bit k: the point is above facet base + k
#if defined(__SSE2__)
    const __m128d x = _mm_set1_pd(px_[i]), y = _mm_set1_pd(py_[i]), z = _mm_set1_pd(pz_[i]);
    for (int k = 0; k < count; k += 2) {
      const int f = base + k;
      const __m128d d = _mm_add_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_loadu_pd(&nx_[f]), x),
                                                         _mm_mul_pd(_mm_loadu_pd(&ny_[f]), y)),
                                              _mm_mul_pd(_mm_loadu_pd(&nz_[f]), z)),
                                   _mm_loadu_pd(&off_[f]));
      const __m128d out = _mm_and_pd(_mm_cmpgt_pd(d, _mm_setzero_pd()),
                                     _mm_cmpgt_pd(_mm_mul_pd(d, d), _mm_loadu_pd(&threshold2_[f])));
      hits |= static_cast<std::uint64_t>(_mm_movemask_pd(out)) << k;
    }
#else
    for (int k = 0; k < count; ++k)
      hits |= static_cast<std::uint64_t>(above_by_eps(base + k, raw_distance(base + k, i))) << k;
#endif
    hits &= facets;  // the lane past an odd count is a slot not in use
    if (hits != 0) {
      const int f = base + lowest_bit(hits);
      assign(i, f, raw_distance(f, i));
    }
  }
}

// The cone of add_point: facet base + k is (p, a, b) on horizon edge k = a -> b of its visible
// facet, so it keeps that facet's orientation; its edge 0 is the horizon edge. kCount is the
// number of horizon edges when fixed at compile time (0: count).
template <int kCount>
[[gnu::always_inline]] inline bool SmallHull3::make_cone(int base, int n_horizon, int p) {
  const int count = kCount > 0 ? kCount : n_horizon;
  for (int k = 0; k < count; ++k) {
    const int v = horizon_facet_[k];
    const int s = horizon_slot_[k];
    const Topology& tv = topo_[v];
    const int a = tv.vertex[kNext[s]], b = tv.vertex[kPrev[s]], across = tv.neighbor[s];
    const int f = base + k;
    Topology& tf = topo_[f];
    tf.vertex = {static_cast<std::uint8_t>(p), static_cast<std::uint8_t>(a),
                 static_cast<std::uint8_t>(b)};
    tf.neighbor[0] = across;
    topo_[across >> 2].neighbor[across & 3] = f << 2;  // its edge back is the new facet's edge 0
    chain_start_[a] = static_cast<std::uint8_t>(k);
    new_facet(f);
  }
  if (!cone_planes<kCount>(base, count, p)) return false;

  // The horizon must be one simple closed chain. Each edge's successor is the edge that starts
  // where it ends (chain_start_, which may hold an index left from an earlier step: checked), and
  // the walk from edge 0 must come back to it after exactly count edges and not before. That
  // also rules out a vertex that starts two edges: only one of them is in chain_start_, so the
  // walk cannot reach the other (or, when the other is edge 0, cannot come back to it). Facet k's
  // edge 1 (b -> p) is linked to its successor's edge 2 (p -> b) along the way.
  bool ok = true;
  int j = 0;
  for (int t = 0; t < count; ++t) {
    const int b = topo_[base + j].vertex[2];
    const int next = chain_start_[b];
    const bool valid = next < count;
    const int safe = valid ? next : 0;
    ok &= valid & (topo_[base + safe].vertex[1] == b) & ((safe != 0) | (t + 1 == count));
    topo_[base + j].neighbor[1] = (base + safe) << 2 | 2;
    topo_[base + safe].neighbor[2] = (base + j) << 2 | 1;
    j = safe;
  }
  return ok && j == 0;
}

// One step: point p, above `start_facet` by more than eps, replaces the facets it sees by a cone.
bool SmallHull3::add_point(int start_facet, int p) {
  const std::uint32_t step = ++step_;

  // The visible facets (apex more than eps above), breadth-first from the start facet, and the
  // horizon: their edges whose neighbour is not visible. A neighbour is classified again when
  // met again (same answer) rather than branching on whether it was; appends are branch-free.
  const double ax = px_[p], ay = py_[p], az = pz_[p];
  visible_list_[0] = static_cast<std::uint16_t>(start_facet);
  mark_[start_facet] = step;
  int n_visible = 1, n_horizon = 0;
  for (int q = 0; q < n_visible; ++q) {
    const int v = visible_list_[q];
    for (int s = 0; s < 3; ++s) {
      const int nb = topo_[v].neighbor[s] >> 2;
      const bool fresh = mark_[nb] != step;
      mark_[nb] = step;
      const double d = nx_[nb] * ax + ny_[nb] * ay + nz_[nb] * az + off_[nb];
      const bool vis = above_by_eps(nb, d);
      visible_list_[n_visible] = static_cast<std::uint16_t>(nb);
      n_visible += fresh & vis;
      horizon_facet_[n_horizon] = static_cast<std::uint16_t>(v);
      horizon_slot_[n_horizon] = static_cast<std::uint8_t>(s);
      n_horizon += !vis;
    }
  }
  // (One slot of room past the new facets: the two-lane plane pass may write it.)
  if (n_horizon < 3 || n_horizon > kMaxPoints || used_ + n_horizon + 1 > kMaxFacets) return false;

  // The cone (make_cone). The usual horizons, of 3 and 4 edges (one or two visible facets: 87% of
  // the targeted build's steps on grasp projections), get unrolled code.
  const int base = used_;
  const bool linked = n_horizon == 3   ? make_cone<3>(base, n_horizon, p)
                      : n_horizon == 4 ? make_cone<4>(base, n_horizon, p)
                                       : make_cone<0>(base, n_horizon, p);
  if (!linked) return false;

  if (targeting_) {
    // No outside sets while targeting: the targets' checks test every pending point.
    for (int q = 0; q < n_visible; ++q) {
      const int v = visible_list_[q];
      alive_[v] = 0;
      depth_[v] = std::numeric_limits<double>::infinity();  // never the nearest
      inv_neg_offset_[v] = 0.0;                             // never a ray's exit (ray_facet)
    }
    pending_points_ &= ~(std::uint64_t{1} << p);
    pending_bias_[p] = -std::numeric_limits<double>::infinity();
    used_ += n_horizon;
    return true;
  }

  // The visible facets' outside points go to the first new facet they are above (a point above a
  // removed facet and outside the new hull is above one of the new facets); the rest are inside.
  std::uint64_t points = 0;
  for (int q = 0; q < n_visible; ++q) {
    const int v = visible_list_[q];
    points |= outside_[v];
    alive_[v] = 0;
    furthest_distance_[v] = -1.0;                         // never chosen again
    depth_[v] = std::numeric_limits<double>::infinity();  // never the nearest
    inv_neg_offset_[v] = 0.0;                             // never a ray's exit (ray_facet)
  }
  points &= ~(std::uint64_t{1} << p);
  distribute(points, base, n_horizon);
  for (int k = 0; k < n_horizon; ++k) {
    const int f = base + k;
    furthest_distance_[f] = furthest_raw_[f] * inv_length_[f];
    outside_facets_[n_outside_facets_] = static_cast<std::uint16_t>(f);
    n_outside_facets_ += outside_[f] != 0;
  }
  used_ += n_horizon;
  return true;
}

// The live facet nearest the origin (smallest depth; dead facets' depth is +inf). A minimum in
// one branch-free pass, then the last facet that has it: no coin-flip jumps.
int SmallHull3::nearest_facet() const {
  double m = std::numeric_limits<double>::infinity();
  int f = 0;
#if defined(__SSE2__)
  // Four running minima, two per instruction: one chain of dependent minimums would cost their
  // latency per facet.
  __m128d m0 = _mm_set1_pd(m), m1 = m0;
  for (; f + 4 <= used_; f += 4) {
    m0 = _mm_min_pd(m0, _mm_loadu_pd(&depth_[f]));
    m1 = _mm_min_pd(m1, _mm_loadu_pd(&depth_[f + 2]));
  }
  m0 = _mm_min_pd(m0, m1);
  m = std::min(_mm_cvtsd_f64(m0), _mm_cvtsd_f64(_mm_unpackhi_pd(m0, m0)));
#endif
  for (; f < used_; ++f) m = std::min(m, depth_[f]);
  // From the newest facet back: the nearest is usually in the cone just built.
  for (int f = used_ - 1; f >= 0; --f)
    if (depth_[f] == m) return alive_[f] ? f : -1;
  return -1;
}

// The live facet among [first, end) through which the ray from the origin along u leaves, when
// the origin is inside: the largest (n . u) / -offset (the plane's scale cancels), which is
// positive. A dead facet's 1 / -offset is 0, so it scores 0 and the pass needs no test of
// alive_: two facets per SSE2 instruction, then the first facet with the maximum.
[[gnu::always_inline]] inline int SmallHull3::ray_facet(int first, int end,
                                                        const Eigen::Vector3d& u) const {
  std::array<double, kMaxFacets> q;
  double m = 0.0;
  int f = first;
#if defined(__SSE2__)
  const __m128d ux = _mm_set1_pd(u[0]), uy = _mm_set1_pd(u[1]), uz = _mm_set1_pd(u[2]);
  __m128d best = _mm_setzero_pd();
  for (; f + 2 <= end; f += 2) {
    const __m128d v = _mm_mul_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_loadu_pd(&nx_[f]), ux),
                                                       _mm_mul_pd(_mm_loadu_pd(&ny_[f]), uy)),
                                            _mm_mul_pd(_mm_loadu_pd(&nz_[f]), uz)),
                                 _mm_loadu_pd(&inv_neg_offset_[f]));
    _mm_storeu_pd(&q[f - first], v);
    best = _mm_max_pd(best, v);
  }
  m = std::max(_mm_cvtsd_f64(best), _mm_cvtsd_f64(_mm_unpackhi_pd(best, best)));
#endif
  for (; f < end; ++f) {
    q[f - first] = (nx_[f] * u[0] + ny_[f] * u[1] + nz_[f] * u[2]) * inv_neg_offset_[f];
    m = std::max(m, q[f - first]);
  }
  if (!(m > 0.0)) return -1;
  for (f = first; f < end; ++f)
    if (q[f - first] == m) return f;
  return -1;
}

// The pending point furthest above `facet` by more than eps, or -1 (the targets' checks).
int SmallHull3::furthest_pending_above(int facet) {
  return furthest_above<true>(nx_[facet], ny_[facet], nz_[facet], off_[facet], threshold2_[facet]);
}

// The point furthest above the plane n.x + offset = 0 by more than eps (threshold2 = eps^2 |n|^2),
// or -1; only pending points when kPendingOnly. Being above by eps grows with the distance, so the
// furthest point decides. Every point's distance, 2 * kPointLanes per iteration in two registers with
// their own running maxima (one chain of dependent maximums would cost their latency per
// register), plus pending_bias_ (0 for a pending point, -inf otherwise) when kPendingOnly; the
// maximum; then the first point that has it. The lanes past the last point are zero points, never
// pending, and the origin is inside every plane passed here, so they never win above the plane.
template <bool kPendingOnly>
int SmallHull3::furthest_above(double nx, double ny, double nz, double offset, double threshold2) {
  using L = Lanes<kPointLanes>;
  using V = L::V;
  const int n = n_points_;
  const V vx = L::set1(nx), vy = L::set1(ny), vz = L::set1(nz), off = L::set1(offset);
  V best0 = L::set1(-std::numeric_limits<double>::infinity()), best1 = best0;
  auto distance = [&](int i) {
    const V d = L::add(L::add(L::add(L::mul(vx, L::load(&px_[i])), L::mul(vy, L::load(&py_[i]))),
                              L::mul(vz, L::load(&pz_[i]))),
                       off);
    const V biased = kPendingOnly ? L::add(d, L::load(&pending_bias_[i])) : d;
    L::store(&point_distance_[i], biased);
    return biased;
  };
  for (int i = 0; i < n; i += 2 * kPointLanes) {
    best0 = L::max(best0, distance(i));
    best1 = L::max(best1, distance(i + kPointLanes));
  }
  const double best = L::max_lane(L::max(best0, best1));
  if (!((best > 0.0) & (best * best > threshold2))) return -1;
  if constexpr (kPendingOnly) {
    for (std::uint64_t m = pending_points_; m != 0; m &= m - 1) {
      const int i = lowest_bit(m);
      if (point_distance_[i] == best) return i;
    }
  } else {
    for (int i = 0; i < n; ++i)
      if (point_distance_[i] == best) return i;
  }
  return -1;
}

// Q_w's ray by the simplex method, from the exit facet `start` of the hull built so far (the
// origin strictly inside it). The ray along u leaves conv(points) at t u with
//   1 / t = min sum(s) over s >= 0 with sum_i s_i p_i = u,
// a linear program of three rows whose bases are triangles (a, b, c) of input points that the
// ray passes through: s = M^-1 u for M = [a b c], and sum(s) = (n . u) / det(M), n the normal of
// the plane through a, b and c (the plane {x : n . x = det(M)}). A point's reduced cost is negative
// exactly when it is above that plane, so the basis is optimal when no point is above it by more
// than eps: the plane then supports the hull and the ray crosses it inside the triangle, at the
// exit. Otherwise the furthest point above enters and the ratio test (the smallest s_j / pi_j over
// pi = M^-1 p > 0) says which vertex it replaces; the ray still crosses the new triangle and the
// sum does not grow. Compared with refining the hull around the ray's facet this creates one
// triangle per pivot, with no topology, instead of a cone of facets per step.
//
// Returns false (the caller then refines the hull as before) when a triangle degenerates, when
// the final triangle does not clearly contain the ray (rounding in the ratio test), or after
// kMaxPivots pivots (degenerate pivots can cycle).
bool SmallHull3::ray_exit_by_pivots(const Eigen::Vector3d& u, int start, double& ratio) {
  constexpr int kMaxPivots = 2 * kMaxPoints;
  constexpr double kInsideTolerance =
      tol::kPivotInside;  // relative: how far outside the triangle the ray may pass
  auto point = [&](int i) { return Eigen::Vector3d(px_[i], py_[i], pz_[i]); };
  std::array<int, 3> v = {topo_[start].vertex[0], topo_[start].vertex[1], topo_[start].vertex[2]};
  Eigen::Vector3d n(nx_[start], ny_[start], nz_[start]);
  double offset = off_[start];
  double threshold2 = threshold2_[start];
  for (int pivot = 0;; ++pivot) {
    // Rays often meet the same triangles: each one's pricing is remembered for this build.
    const int lo = std::min({v[0], v[1], v[2]}), hi = std::max({v[0], v[1], v[2]});
    using namespace hull_constants;
    const int key =
        lo | (v[0] + v[1] + v[2] - lo - hi) << kPricedVertexBits | hi << (2 * kPricedVertexBits);
    const std::uint64_t tag =
        priced_build_ << (3 * kPricedVertexBits) | static_cast<std::uint64_t>(key);
    const int slot =
        static_cast<int>((static_cast<std::uint32_t>(key) * kGoldenRatio32) >> (32 - kPricedBits));
    int p = priced_point_[slot];
    if (priced_tag_[slot] != tag) {
      p = furthest_above<false>(n[0], n[1], n[2], offset, threshold2);
      priced_tag_[slot] = tag;
      priced_point_[slot] = static_cast<std::int8_t>(p);
    }
    if (p < 0 && pivot == 0) {
      // The start is the exit facet of the hull built so far, which is inside the hull: a ray
      // meets its plane no later than it leaves the hull, and no earlier now that it supports it.
      ratio = n.dot(u) / -offset;
      return true;
    }
    const Eigen::Vector3d a = point(v[0]), b = point(v[1]), c = point(v[2]);
    // cross[j] . x is det(M) times x's coordinate j in the basis (a, b, c).
    const Eigen::Vector3d cross[3] = {b.cross(c), c.cross(a), a.cross(b)};
    const double s[3] = {cross[0].dot(u), cross[1].dot(u), cross[2].dot(u)};
    if (p < 0) {
      const double scale = std::abs(s[0]) + std::abs(s[1]) + std::abs(s[2]);
      const bool through = std::min({s[0], s[1], s[2]}) >= -kInsideTolerance * scale;
      ratio = n.dot(u) / -offset;
      return through && std::isfinite(ratio);
    }
    if (pivot == kMaxPivots) return false;
    const Eigen::Vector3d q = point(p);
    int leave = -1;
    double best_s = 0.0, best_pi = 1.0;
    for (int j = 0; j < 3; ++j) {
      // s[j] / pi < best_s / best_pi, without dividing (both denominators positive); selects,
      // not jumps (which vertex leaves is a coin flip).
      const double pi = cross[j].dot(q);
      const bool take = (pi > 0.0) & ((leave < 0) | (s[j] * best_pi < best_s * pi));
      leave = take ? j : leave;
      best_s = take ? s[j] : best_s;
      best_pi = take ? pi : best_pi;
    }
    if (leave < 0) return false;
    v[leave] = p;  // det keeps its sign: p's coordinate `leave` is positive
    const Eigen::Vector3d a2 = point(v[0]), b2 = point(v[1]), c2 = point(v[2]);
    n = (b2 - a2).cross(c2 - a2);
    const double len2 = n.squaredNorm();
    offset = -n.dot(a2 + b2 + c2) / 3;
    threshold2 = eps2_ * len2;
    // The origin must stay strictly inside the plane (it is below every plane the ray meets).
    if (!(len2 > 0.0) || !(len2 <= std::numeric_limits<double>::max()) || !(offset < 0.0))
      return false;
  }
}

// ConvexHull::build_targets for this hull: 0 when every target facet is final, 1 when the full
// build must go on (the origin is not strictly inside), -1 when it declines.
// The nearest facet is refined by hull steps first. Then each ray's exit comes from the simplex
// pivots of ray_exit_by_pivots, started at its exit facet of the hull built so far; a ray whose
// pivots give up is handled as the nearest facet was, by hull steps around its exit facet.
int SmallHull3::build_targets(std::span<const Eigen::Vector3d> rays) {
  const int n_rays = static_cast<int>(rays.size());  // at most kMaxRays, finite (build_impl)
  std::array<int, kMaxRays> ray_target;
  std::array<bool, kMaxRays> open_ray;  // not solved yet (zero rays have no exit facet)
  for (int k = 0; k < n_rays; ++k) {
    ray_target[k] = -1;
    const bool zero = !(rays[k].squaredNorm() > 0.0);
    open_ray[k] = !zero;
    if (zero) ray_ratio_[k] = 0.0;
  }
  const double eps = std::sqrt(eps2_);
  int nearest = nearest_facet();
  int first_new = used_;  // facets created by the last step: [first_new, used_)
  bool pivots_tried = false;
  rays_by_pivots_ = rays_by_steps_ = 0;
  targeting_ = true;
  for (;;) {
    int target = -1;
    if (nearest < 0 || !alive_[nearest]) {
      nearest = nearest_facet();
    } else {
      for (int f = first_new; f < used_; ++f) nearest = depth_[f] < depth_[nearest] ? f : nearest;
    }
    if (nearest < 0) return -1;
    int apex = -1;
    if (!(depth_[nearest] > eps)) {
      // Not strictly inside yet: the rays' exit facets are found afresh once it is.
      for (int k = 0; k < n_rays; ++k) ray_target[k] = -1;
      apex = furthest_pending_above(nearest);
      target = nearest;
      if (apex < 0) {
        rebuild_outside_sets();
        return 1;
      }
    } else {
      // The open rays' exit facets, followed through the steps: one changes only when it is
      // removed, and then the new one is among the facets just created.
      for (int k = 0; k < n_rays; ++k) {
        if (!open_ray[k]) continue;
        const int t = ray_target[k];
        if (t < 0)
          ray_target[k] = ray_facet(0, used_, rays[k]);
        else if (!alive_[t])
          ray_target[k] = ray_facet(first_new, used_, rays[k]);
        if (ray_target[k] < 0) return -1;
      }
      if (!final_[nearest]) {
        apex = furthest_pending_above(nearest);
        target = nearest;
        if (apex < 0) final_[nearest] = 1;
      }
      if (apex < 0 && !pivots_tried) {
        // The nearest facet is final: the rays by pivots, each from its exit facet.
        pivots_tried = true;
        // A new number forgets the pricings of earlier builds. The tags hold 40 bits of it: after
        // 2^40 builds the numbers would repeat, so the tags are cleared and counting restarts.
        if (++priced_build_ == std::uint64_t{1} << hull_constants::kPricedBuildBits) {
          priced_tag_.fill(0);
          priced_build_ = 1;
        }
        for (int k = 0; k < n_rays; ++k) {
          if (!open_ray[k]) continue;
          const int f = ray_target[k];
          double ratio = 0.0;
          if (final_[f]) {
            ray_ratio_[k] = (nx_[f] * rays[k][0] + ny_[f] * rays[k][1] + nz_[f] * rays[k][2]) *
                            inv_neg_offset_[f];
            open_ray[k] = false;
          } else if (ray_exit_by_pivots(rays[k], f, ratio)) {
            ray_ratio_[k] = ratio;
            open_ray[k] = false;
            ++rays_by_pivots_;
          } else {
            ++rays_by_steps_;
          }
        }
      }
      // Rays whose pivots gave up: hull steps around their exit facets.
      for (int k = 0; k < n_rays && apex < 0; ++k) {
        if (!open_ray[k]) continue;
        const int t = ray_target[k];
        if (final_[t]) continue;
        apex = furthest_pending_above(t);
        target = t;
        if (apex < 0) final_[t] = 1;
      }
      if (apex < 0) {
        // Every target is final: the metrics are read off them.
        nearest_depth_ = depth_[nearest];
        for (int k = 0; k < n_rays; ++k) {
          if (!open_ray[k]) continue;
          const int f = ray_target[k];
          ray_ratio_[k] =
              (nx_[f] * rays[k][0] + ny_[f] * rays[k][1] + nz_[f] * rays[k][2]) / -off_[f];
        }
        return 0;
      }
    }
    first_new = used_;
    if (!add_point(target, apex)) return -1;
  }
}

// Leaving the targeted build for the full one: every pending point to the first live facet it
// is above (the targeted steps kept no outside sets).
void SmallHull3::rebuild_outside_sets() {
  targeting_ = false;
  n_outside_facets_ = 0;
  for (int f = 0; f < used_; ++f) {
    outside_[f] = 0;
    furthest_raw_[f] = 0.0;
    furthest_[f] = 0;
  }
  for (std::uint64_t m = pending_points_; m != 0; m &= m - 1) {
    const int i = lowest_bit(m);
    for (int f = 0; f < used_; ++f) {
      const double d = raw_distance(f, i);
      if (alive_[f] && above_by_eps(f, d)) {
        assign(i, f, d);
        break;
      }
    }
  }
  for (int f = 0; f < used_; ++f) {
    furthest_distance_[f] = alive_[f] ? furthest_raw_[f] * inv_length_[f] : -1.0;
    outside_facets_[n_outside_facets_] = static_cast<std::uint16_t>(f);
    n_outside_facets_ += alive_[f] && outside_[f] != 0;
  }
}

// The live facets into the output arrays (written for every slot, kept when alive).
void SmallHull3::pack() const {
  packed_ = true;
  int k = 0;
  for (int f = 0; f < used_; ++f) {
    const double inv = inv_length_[f];
    packed_normal_[0][k] = nx_[f] * inv;
    packed_normal_[1][k] = ny_[f] * inv;
    packed_normal_[2][k] = nz_[f] * inv;
    packed_offset_[k] = off_[f] * inv;
    const auto& v = topo_[f].vertex;
    packed_vertices_[k] = {v[0], v[1], v[2]};
    packed_slot_[k] = static_cast<std::uint16_t>(f);
    k += alive_[f];
  }
  n_packed_ = k;
}

// Two adjacent simplices are one facet when each one's vertex off the shared edge lies on the
// other's plane (within eps), as ConvexHull::merged_facet_count. As there, the adjacent pairs are
// listed once each and both tests run on every pair, appending without a jump (whether a pair is
// listed, and whether it is coplanar, are coin flips).
int SmallHull3::merged_facet_count() {
  if (!whole()) return -1;  // a partial build has no whole hull to count (as ConvexHull)
  int n_pairs = 0;
  for (int k = 0; k < n_packed_; ++k) {
    const int f = packed_slot_[k];
    union_parent_[f] = static_cast<std::uint16_t>(f);
    for (int s = 0; s < 3; ++s) {
      merge_pairs_[n_pairs] = {static_cast<std::uint16_t>(f), static_cast<std::uint16_t>(s)};
      n_pairs += (topo_[f].neighbor[s] >> 2) > f;
    }
  }
  int n_coplanar = 0;  // coplanar pairs overwrite the list's front as it is consumed
  for (int p = 0; p < n_pairs; ++p) {
    const int f = merge_pairs_[p][0], s = merge_pairs_[p][1];
    const int g = topo_[f].neighbor[s] >> 2, g_slot = topo_[f].neighbor[s] & 3;
    const bool coplanar =
        within_eps(g, topo_[f].vertex[s]) & within_eps(f, topo_[g].vertex[g_slot]);
    merge_pairs_[n_coplanar] = {static_cast<std::uint16_t>(f), static_cast<std::uint16_t>(g)};
    n_coplanar += coplanar;
  }
  return hull_detail::count_merged_groups(union_parent_.data(), merge_pairs_.data(), n_coplanar,
                                          n_packed_);
}

}  // namespace gwsweep
