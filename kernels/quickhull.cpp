#include "kernels/quickhull.hpp"

#include <bit>
#include <cmath>
#include <limits>

namespace gwsweep {
namespace {
// Bits set in a 6-bit mask (std::popcount is a library call without -mpopcnt).
constexpr std::array<std::uint8_t, 64> kBitCount = [] {
  std::array<std::uint8_t, 64> t{};
  for (int m = 0; m < 64; ++m) t[m] = static_cast<std::uint8_t>((m & 1) + t[m >> 1]);
  return t;
}();
// Grow-only scratch: the vector's size is its capacity, and callers keep their own counts.
template <class T>
[[gnu::noinline]] void grow_to(std::vector<T>& v, std::size_t n) {
  v.resize(std::max(n, 2 * v.size()));
}
template <class T>
inline T* at_least(std::vector<T>& v, std::size_t n) {
  if (v.size() < n) [[unlikely]] grow_to(v, n);
  return v.data();
}
}  // namespace

// The per-facet arrays keep their size between builds; they only grow, geometrically.
template <int D>
[[gnu::noinline]] void ConvexHull<D>::grow_facet_arrays() {
  const std::size_t size = std::max<std::size_t>(64, 2 * facets_.size());
  facets_.resize(size);
  planes_.resize(size);
  mark_.resize(size, 0);
  visible_flag_.resize(size, 0);
  alive_.resize(size, 0);
  final_.resize(size, 0);
  depth_.resize(size, std::numeric_limits<double>::infinity());
  apex_distance_.resize(size, 0.0);
  plane_error_.resize(size, 0.0);
  cone_.resize(size);
  horizon_mask_.resize(size, 0);
}

template <int D>
inline int ConvexHull<D>::allocate_facet() {
  int id;
  if (n_free_ > 0) {
    id = free_facets_[--n_free_];
  } else {
    id = used_facets_++;
    if (id >= static_cast<int>(facets_.size())) grow_facet_arrays();
  }
  // mark_ and visible_flag_ need no reset: a freed facet's flag was cleared when it was freed,
  // and its mark is from an earlier step (stamps only grow; a wrap clears every mark).
  Facet& f = facets_[id];
  f.outside_head = -1;
  f.furthest = -1;
  f.furthest_distance = 0.0;
  alive_[id] = 1;
  final_[id] = 0;
  return id;
}

// The hyperplane through the facet's D vertices: the null vector of the (D-1) x D matrix of edge
// vectors, by Gaussian elimination with full pivoting (no allocation, stable for the thin
// simplices that coplanar input produces), oriented away from the interior point.
template <int D>
[[gnu::noinline]] bool ConvexHull<D>::compute_plane(int facet) {
  const Facet& f = facets_[facet];
  if constexpr (D == 3) {
    // In 3-D the null vector is the cross product of two edges, taken from the vertex opposite
    // the longest edge (the two shorter edges: smaller rounding).
    const Point& p0 = points_[f.vertex[0]];
    const Point& p1 = points_[f.vertex[1]];
    const Point& p2 = points_[f.vertex[2]];
    const double l0 = (p2 - p1).squaredNorm(), l1 = (p2 - p0).squaredNorm(), l2 = (p1 - p0).squaredNorm();
    const Point& o = (l0 >= l1 && l0 >= l2) ? p0 : (l1 >= l2 ? p1 : p2);
    const Point& u = (&o == &p0) ? p1 : p0;
    const Point& w = (&o == &p2) ? p1 : p2;
    const Point e1 = u - o, e2 = w - o;
    Point a;
    a << e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0];
    return finish_plane(facet, a);
  }
  constexpr int R = D - 1;
  double m[R][D];
  const Point& p0 = points_[f.vertex[0]];
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < D; ++c) m[r][c] = points_[f.vertex[r + 1]][c] - p0[c];

  int col[D];
  for (int c = 0; c < D; ++c) col[c] = c;
  for (int k = 0; k < R; ++k) {
    int pr = k, pc = k;
    double best = -1.0;
    for (int r = k; r < R; ++r)
      for (int c = k; c < D; ++c) {
        const double v = std::abs(m[r][col[c]]);
        if (v > best) { best = v; pr = r; pc = c; }
      }
    if (!(best > 0.0)) return false;
    if (pr != k)
      for (int c = 0; c < D; ++c) std::swap(m[k][c], m[pr][c]);
    std::swap(col[k], col[pc]);
    const double inv = 1.0 / m[k][col[k]];
    for (int r = k + 1; r < R; ++r) {
      const double factor = m[r][col[k]] * inv;
      if (factor == 0.0) continue;
      for (int c = k; c < D; ++c) m[r][col[c]] -= factor * m[k][col[c]];
    }
  }
  // Free variable: the last pivot column; back-substitute the others.
  Point a;
  a[col[D - 1]] = 1.0;
  for (int k = R - 1; k >= 0; --k) {
    double s = 0.0;
    for (int c = k + 1; c < D; ++c) s += m[k][col[c]] * a[col[c]];
    a[col[k]] = -s / m[k][col[k]];
  }
  return finish_plane(facet, a);
}

// Normalises the plane normal `a` of facet's vertices, sets the offset from their centroid and
// orients the plane away from the interior point.
template <int D>
bool ConvexHull<D>::finish_plane(int facet, Point a) {
  const Facet& f = facets_[facet];
  const double norm = a.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) return false;
  a /= norm;

  // Offset from the vertex centroid: smaller rounding than from one vertex.
  Point centroid = Point::Zero();
  for (int v : f.vertex) centroid += points_[v];
  centroid /= D;
  double offset = -a.dot(centroid);
  if (a.dot(interior_) + offset > 0.0) {
    a = -a;
    offset = -offset;
  }
  planes_[facet].normal = a;
  planes_[facet].offset = offset;
  depth_[facet] = -offset;
  plane_error_[facet] = vertex_residual(facet);
  return true;
}

// The largest distance of the facet's vertices from its plane: how far the plane is off.
template <int D>
double ConvexHull<D>::vertex_residual(int facet) const {
  double worst = 0.0;
  for (int v : facets_[facet].vertex) worst = std::max(worst, std::abs(distance(facet, v)));
  return worst;
}

template <int D>
void ConvexHull<D>::add_outside(int facet, int point, double dist) {
  Facet& f = facets_[facet];
  if (f.outside_head < 0) pending_.push_back(facet);
  next_point_[point] = f.outside_head;
  f.outside_head = point;
  if (dist > f.furthest_distance) {
    f.furthest_distance = dist;
    f.furthest = point;
  }
}

// True when facet f without vertex[f_slot] and facet g without vertex[g_slot] have the same
// vertices (the ridge they would share).
template <int D>
bool ConvexHull<D>::same_ridge(int f, int f_slot, int g, int g_slot) const {
  const Facet& a = facets_[f];
  const Facet& b = facets_[g];
  for (int i = 0; i < D; ++i) {
    if (i == f_slot) continue;
    bool found = false;
    for (int j = 0; j < D; ++j) found |= j != g_slot && b.vertex[j] == a.vertex[i];
    if (!found) return false;
  }
  return true;
}

// Links the cone's facets to each other. Every new facet contains the apex, so its ridge
// opposite slot j (j != the horizon slot) is identified by its vertex set without vertex[j].
// - When slot j of the visible facet v is also on the horizon, the neighbour is cone(v, j): a
//   direct link (about a third of them in 6-D).
// - Otherwise by key: a facet's key is the sum of its vertices' codes, so the ridge's key is
//   key - code(vertex[j]); on a horizon that is a (D-2)-sphere every such key occurs exactly
//   twice, and an open-addressing table pairs them without touching an old facet. With n <= 64
//   points the codes are distinct bits and equal keys are equal sets; otherwise codes are 64-bit
//   hashes and each pair is verified.
// - In 3-D the ridge is the edge from the apex to one horizon vertex, and a table indexed by that
//   vertex pairs them.
// Returns false, with the links possibly half made, when some key does not occur exactly twice
// (a horizon that is not a manifold, possible with eps-thick visibility) or a hash collision is
// found; the caller then links by walking (link_cone_by_walks).
template <int D>
bool ConvexHull<D>::link_cone_by_keys() {
  if constexpr (D == 3) {
    // In 3-D a cone ridge is the edge from the apex to one horizon vertex: a table indexed by
    // that vertex replaces the hash.
    if (edge_table_.size() < points_.size()) edge_table_.resize(points_.size());
    if (++ridge_generation_ == 0) {
      for (RidgeSlot& e : edge_table_) e.generation = 0;
      ridge_generation_ = 1;
    }
    const std::uint16_t gen = ridge_generation_;
    RidgeSlot* const table = edge_table_.data();
    Facet* const facets = facets_.data();
    std::size_t matched = 0;
    bool anomaly = false;
    for (int i = 0; i < n_horizon_; ++i) {
      const int nf = new_facets_[i];
      const int s = horizon_[i][1];
      Facet& f = facets[nf];
      for (int j = 0; j < 3; ++j) {
        if (j == s) continue;
        const int other = f.vertex[3 - s - j];  // the edge's end that is not the apex
        RidgeSlot& e = table[other];
        const bool seen = e.generation == gen;
        const int partner = e.facet;
        anomaly |= seen & (partner < 0);
        const bool pair = seen & (partner >= 0);
        int* const back = pair ? &facets[partner].neighbor[e.slot] : &ridge_sink_;
        *back = nf;
        f.neighbor[j] = pair ? partner : -1;
        e.facet = pair ? -1 : nf;
        e.slot = static_cast<std::uint16_t>(j);
        e.generation = gen;
        matched += pair;
      }
    }
    return !anomaly && matched == static_cast<std::size_t>(n_horizon_);
  }
  // A table at most 1/8 full keeps the probe loop almost always at one step; entries of older
  // steps count as empty (generation), so nothing is cleared between steps.
  const std::size_t n_new = static_cast<std::size_t>(n_horizon_);
  const std::size_t occurrences = n_new * (D - 1);
  std::size_t cap = 64;
  int bits = 6;
  while (cap < 4 * occurrences) { cap *= 2; ++bits; }
  if (ridge_table_.size() < cap) ridge_table_.resize(cap);
  if (++ridge_generation_ == 0) {  // wrapped: forget every old entry
    for (RidgeSlot& e : ridge_table_) e.generation = 0;
    ridge_generation_ = 1;
  }
  const std::uint16_t gen = ridge_generation_;
  const std::size_t mask = cap - 1;
  const int shift = 64 - bits;
  RidgeSlot* const table = ridge_table_.data();
  Facet* const facets = facets_.data();
  const std::uint64_t* const code = code_.data();
  int* const sink = &ridge_sink_;
  std::size_t matched = 0;
  bool anomaly = false;
  std::size_t direct = 0;
  Lookup* const lookups = at_least(ridge_lookups_, occurrences);
  std::size_t n_lookups = 0;
  // Pass 1: direct links, and the keys and home slots of the ridges that need the table.
  for (std::size_t i = 0; i < n_new; ++i) {
    const int nf = new_facets_[i];
    const auto [v, s] = horizon_[i];
    Facet& f = facets[nf];
    const std::uint64_t fkey = f.key;
    // Ridges shared with the cone facets of the same visible facet need no lookup: across slot
    // j (another horizon slot of v) the neighbour is cone(v, j), whose slot s faces back.
    const unsigned own = horizon_mask_[v];
    for (unsigned m = own & ~(1u << s); m != 0; m &= m - 1) {
      const int j = std::countr_zero(m);
      f.neighbor[j] = cone_[v][j];
    }
    direct += static_cast<std::size_t>(kBitCount[own] - 1);
    for (unsigned m = ~own & ((1u << D) - 1); m != 0; m &= m - 1) {
      const int j = std::countr_zero(m);
      const std::uint64_t key = fkey - code[f.vertex[j]];
      const std::size_t h = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> shift);
      lookups[n_lookups++] = {key, static_cast<std::uint32_t>(h), nf, j};
    }
  }
  // Pass 2: the table. Every address is known before the loop, so the loads and stores of one
  // lookup do not wait on the hashing of the previous one.
  for (std::size_t o = 0; o < n_lookups; ++o) {
    const Lookup& l = lookups[o];
    const std::uint64_t key = l.key;
    std::size_t h = l.table_slot;
    while (table[h].generation == gen && table[h].key != key) h = (h + 1) & mask;
    RidgeSlot& e = table[h];
    const bool seen = e.generation == gen;
    const int partner = e.facet;
    const int partner_slot = e.slot;
    anomaly |= seen & (partner < 0);  // a third facet on this ridge
    const bool pair = seen & (partner >= 0);
    int* const back = pair ? &facets[partner].neighbor[partner_slot] : sink;
    *back = l.facet;
    facets[l.facet].neighbor[l.slot] = pair ? partner : -1;
    e.key = key;
    e.facet = pair ? -1 : l.facet;
    e.slot = static_cast<std::uint16_t>(l.slot);
    e.generation = gen;
    matched += pair;
  }
  if (anomaly || 2 * matched + direct != occurrences) return false;
  if (!exact_keys_) {
    // Hashed codes: equal keys are equal vertex sets only with overwhelming probability; check.
    for (std::size_t i = 0; i < n_new; ++i) {
      const int nf = new_facets_[i];
      const int s = horizon_[i][1];
      for (int j = 0; j < D; ++j) {
        if (j == s) continue;
        const int g = facets[nf].neighbor[j];
        int g_slot = -1;
        for (int k = 0; k < D; ++k) g_slot = facets[g].neighbor[k] == nf ? k : g_slot;
        if (g_slot < 0 || !same_ridge(nf, j, g, g_slot)) return false;
      }
    }
  }
  return true;
}

// 3-D: the horizon is a closed chain of edges (edge i of a facet runs from vertex[i + 1] to
// vertex[i + 2], and the surface is consistently oriented: the initial simplex is made
// counter-clockwise seen from outside and new facets inherit their visible facet's order), so
// the cone facet on the horizon edge ending at vertex u shares its edge (u, apex) with the cone
// facet on the edge starting at u. A table indexed by vertex finds that facet. Returns false,
// linking nothing that link_cone_by_keys would not overwrite, when some vertex starts two
// horizon edges or ends one that none starts (a visible region that is not a disc).
template <int D>
bool ConvexHull<D>::link_cone_in_order() {
  if constexpr (D != 3) {
    return false;
  } else {
    constexpr int kNext[3] = {1, 2, 0}, kPrev[3] = {2, 0, 1};
    const int h = n_horizon_;
    if (h < 3) return false;
    Facet* const facets = facets_.data();
    const int* const created = new_facets_.data();
    const std::array<int, 2>* const horizon = horizon_.data();
    int* const starting = chain_start_.data();  // vertex -> horizon edge starting there
    for (int k = 0; k < h; ++k) starting[facets[created[k]].vertex[kNext[horizon[k][1]]]] = k;
    bool ok = true;
    for (int k = 0; k < h; ++k) ok &= starting[facets[created[k]].vertex[kNext[horizon[k][1]]]] == k;
    if (!ok) return false;
    for (int k = 0; k < h; ++k) {
      const int i = horizon[k][1];
      const int end = facets[created[k]].vertex[kPrev[i]];
      const int next = starting[end];  // may be left from an earlier step: checked
      if (next < 0 || next >= h || next == k) return false;
      const int in = horizon[next][1];
      if (facets[created[next]].vertex[kNext[in]] != end) return false;
      facets[created[k]].neighbor[kNext[i]] = created[next];
      facets[created[next]].neighbor[kPrev[in]] = created[k];
    }
    return true;
  }
}

// Links new facet `facet` (built on horizon ridge (visible, s)) across its ridge opposite `slot`.
// That ridge is the apex plus sigma = the visible facet's vertices without vertex[s] and
// vertex[slot]. The facets containing the (D-2)-face sigma form a cycle; walking it from the
// visible facet away from the horizon ridge (V, s) through visible facets ends at the other
// horizon ridge that contains sigma, whose cone facet is the neighbour. This pairs the ridges
// correctly even when the horizon is not a manifold.
template <int D>
bool ConvexHull<D>::link_cone_ridge(int facet, int visible, int s, int slot) {
  // Branch-free search of a vertex's slot (the compiler turns it into compares and moves).
  auto slot_of = [](const Facet& f, int vertex) {
    int j = -1;
    for (int k = 0; k < D; ++k) j = f.vertex[k] == vertex ? k : j;
    return j;
  };
  int cur_id = visible;
  int drop = facets_[cur_id].vertex[slot];
  int other = facets_[cur_id].vertex[s];
  for (std::size_t steps = 0; steps <= facets_.size(); ++steps) {
    const Facet& cur = facets_[cur_id];
    const int j = slot_of(cur, drop);
    if (j < 0) return false;
    const int next_id = cur.neighbor[j];
    if (!visible_flag_[next_id]) {
      const int g = cone_[cur_id][j];
      const int g_slot = slot_of(cur, other);
      if (g < 0 || g_slot < 0) return false;
      facets_[facet].neighbor[slot] = g;
      facets_[g].neighbor[g_slot] = facet;
      return true;
    }
    const Facet& next = facets_[next_id];
    int z = -1;
    for (int k = 0; k < D; ++k) z = next.neighbor[k] == cur_id ? next.vertex[k] : z;
    if (z < 0) return false;
    drop = other;
    other = z;
    cur_id = next_id;
  }
  return false;
}

template <int D>
bool ConvexHull<D>::link_cone_by_walks() {
  for (int i = 0; i < n_horizon_; ++i) {
    const int s = horizon_[i][1];
    Facet& f = facets_[new_facets_[i]];
    for (int j = 0; j < D; ++j)
      if (j != s) f.neighbor[j] = -1;
  }
  for (int i = 0; i < n_horizon_; ++i) {
    const auto [v, s] = horizon_[i];
    const int nf = new_facets_[i];
    for (int j = 0; j < D; ++j)
      if (facets_[nf].neighbor[j] < 0 && !link_cone_ridge(nf, v, s, j)) return false;
  }
  return true;
}

// The new facet's plane by rotating about the horizon ridge: every hyperplane through the ridge is
// a combination of the visible facet's plane hA and the outside neighbour's plane hB, and the one
// through the apex p is hA(p) hB - hB(p) hA. Both distances were computed by the visibility
// search, so this costs a few vector operations instead of a D x D elimination.
// Rounding must not accumulate over generations of rotated planes, so every facet carries a bound
// on how far its vertices are from its plane (plane_error). The rotated plane's bound follows from
// its parents' (their combination, divided by the normal's length) plus the rounding of the
// combination itself; only when that bound exceeds kPlaneCheck * eps are the vertices measured,
// and the plane is recomputed from them when they are off by more.
template <int D>
[[gnu::always_inline]] inline bool ConvexHull<D>::rotate_plane(int facet, int visible, int outside) {
  constexpr double kPlaneCheck = 1e-3;
  constexpr double kRounding = 32 * std::numeric_limits<double>::epsilon();
  const double ha = apex_distance_[visible], hb = apex_distance_[outside];
  const Plane& pv = planes_[visible];
  const Plane& po = planes_[outside];
  Point a = ha * po.normal - hb * pv.normal;
  double d = ha * po.offset - hb * pv.offset;
  const double norm = a.norm();
  if (!(norm > 0.0)) return compute_plane(facet);
  const double inv = 1.0 / norm;
  a *= inv;
  d *= inv;
  if (a.dot(interior_) + d > 0.0) return compute_plane(facet);
  planes_[facet].normal = a;
  planes_[facet].offset = d;
  depth_[facet] = -d;
  const double limit = kPlaneCheck * eps_;
  const double weight = (ha + std::abs(hb)) * inv;
  double& error = plane_error_[facet];
  error = weight * (std::max(plane_error_[visible], plane_error_[outside]) + kRounding * scale_);
  if (error > limit) {
    error = vertex_residual(facet);
    if (error > limit) return compute_plane(facet);
  }
  return true;
}

// One quickhull step: adds outside point `apex`, which is above `start_facet` by apex_dist > eps.
template <int D>
bool ConvexHull<D>::add_point(int start_facet, int apex, double apex_dist) {
  if (++stamp_ == 0) {  // wrapped: forget every old mark
    std::fill(mark_.begin(), mark_.end(), 0u);
    stamp_ = 1;
  }

  // Visible facets: breadth-first from the start facet through neighbours with the apex
  // strictly above their plane (by more than eps). Connected by construction. The same pass
  // collects the horizon ridges: a visible facet's ridge whose neighbour is not visible (each
  // neighbour is classified before its flag is read). Appends are branch-free (write, then
  // advance the count by the condition).
  const std::size_t bound = static_cast<std::size_t>(used_facets_);
  int* const visible = at_least(visible_, bound);
  std::array<int, 2>* const horizon = at_least(horizon_, D * bound);
  Facet* const facets = facets_.data();
  std::uint32_t* const mark = mark_.data();
  unsigned char* const flag = visible_flag_.data();
  double* const apex_distance = apex_distance_.data();
  const std::uint32_t stamp = stamp_;
  const Point apex_point = points_[apex];
  const double eps = eps_;
  mark[start_facet] = stamp;
  flag[start_facet] = 1;
  apex_distance[start_facet] = apex_dist;
  visible[0] = start_facet;
  int n_visible = 1, n_horizon = 0;
  unsigned char* const own_horizon = horizon_mask_.data();
  for (int q = 0; q < n_visible; ++q) {
    const int v = visible[q];
    unsigned own = 0;
    for (int s = 0; s < D; ++s) {
      // Whether the neighbour was classified already is a coin flip, so it is classified again
      // (same distance, same answer) instead of branching; it joins the queue only once.
      const int nb = facets[v].neighbor[s];
      const bool fresh = mark[nb] != stamp;
      mark[nb] = stamp;
      const double dist = planes_[nb].normal.dot(apex_point) + planes_[nb].offset;
      apex_distance[nb] = dist;
      const bool vis = dist > eps;
      flag[nb] = vis;
      visible[n_visible] = nb;
      n_visible += fresh & vis;
      horizon[n_horizon] = {v, s};
      n_horizon += !flag[nb];
      own |= static_cast<unsigned>(!flag[nb]) << s;
    }
    own_horizon[v] = static_cast<unsigned char>(own);
  }
  n_horizon_ = n_horizon;
  created_ += n_horizon;

  // Cone from the apex over the horizon. The new facet keeps the visible facet's vertex order
  // with the apex in the slot of the vertex it replaces, so neighbour slots stay aligned.
  int* const created = at_least(new_facets_, static_cast<std::size_t>(n_horizon));
  const std::uint64_t apex_code = code_[apex];
  for (int i = 0; i < n_horizon; ++i) {
    const auto [v, s] = horizon[i];
    const int nf = allocate_facet();
    Facet& f = facets_[nf];  // allocate_facet may have grown the arrays
    const Facet& vis = facets_[v];
    f.vertex = vis.vertex;
    f.vertex[s] = apex;
    f.key = vis.key - code_[vis.vertex[s]] + apex_code;
    const int outside = vis.neighbor[s];
    f.neighbor[s] = outside;
    Facet& out = facets_[outside];
    int back = 0;
    for (int j = 0; j < D; ++j) back = out.neighbor[j] == v ? j : back;
    out.neighbor[back] = nf;
    cone_[v][s] = nf;
    if (!rotate_plane(nf, v, outside)) return false;
    created[i] = nf;
  }
  const bool linked = linking_ == Linking::walks ? link_cone_by_walks()
                     : (linking_ == Linking::automatic && link_cone_in_order()) || link_cone_by_keys() ||
                           link_cone_by_walks();
  if (!linked) return false;

  // Reassign the visible facets' outside points: a point above a removed facet and outside the
  // new hull is above one of the new facets (Barber, Dobkin & Huhdanpaa 1996), so only new
  // facets are tested. Points above none are inside and are dropped.
  point_pending_[apex] = 0;
  // While targeting (build_targets) no outside sets are kept: the targets' checks test every
  // pending point, so the reassignment is skipped.
  for (int q = 0; q < n_visible && !targeting_; ++q) {
    int p = facets_[visible[q]].outside_head;
    while (p >= 0) {
      const int next = next_point_[p];
      if (p != apex) {
        for (int i = 0; i < n_horizon; ++i) {
          const double dist = distance(created[i], p);
          if (dist > eps) { add_outside(created[i], p, dist); break; }
        }
      }
      p = next;
    }
  }
  int* const free_list = at_least(free_facets_, static_cast<std::size_t>(used_facets_));
  for (int q = 0; q < n_visible; ++q) {
    const int v = visible[q];
    alive_[v] = 0;
    depth_[v] = std::numeric_limits<double>::infinity();  // never the nearest facet
    visible_flag_[v] = 0;
    facets_[v].outside_head = -1;
    free_list[n_free_++] = v;
  }
  return true;
}

template <int D>
HullStatus ConvexHull<D>::build(std::span<const Point> points, double eps) {
  return build_impl(points, eps, {}, false);
}

template <int D>
HullStatus ConvexHull<D>::build_for_metrics(std::span<const Point> points, double eps, std::span<const Point> rays) {
  return build_impl(points, eps, rays, true);
}

template <int D>
HullStatus ConvexHull<D>::build_impl(std::span<const Point> points, double eps, std::span<const Point> rays,
                                     bool targeted) {
  small_active_ = false;
  partial_ = false;
  targeting_ = false;
  if constexpr (D == 3) {
    if (linking_ == Linking::automatic && static_cast<int>(points.size()) <= SmallHull3::kMaxPoints &&
        points.size() >= 4) {
      if (!small_) small_ = std::make_unique<SmallHull3>();
      if (targeted ? small_->build_for_metrics(points, eps, rays) : small_->build(points, eps)) {
        small_active_ = true;
        partial_ = !small_->complete();
        basis_.dim = 3;
        return status_ = HullStatus::ok;
      }
    }
  }
  points_ = points;
  eps_ = eps;
  scale_ = 0.0;
  for (const Point& p : points) scale_ = std::max(scale_, p.cwiseAbs().maxCoeff());
  used_facets_ = 0;
  n_free_ = 0;
  created_ = D + 1;
  pending_.clear();
  packed_count_ = 0;

  if (static_cast<long long>(points.size()) > kMaxPoints) return status_ = HullStatus::too_many_points;
  compute_affine_basis<D>(points, eps, residual_, basis_);
  if (basis_.dim < 0) return status_ = HullStatus::empty;
  if (basis_.dim < D) return status_ = HullStatus::not_full_dimensional;

  // Ridge-key codes: distinct bits when they fit in 64, else a fixed 64-bit mix of the index.
  const int n = static_cast<int>(points.size());
  exact_keys_ = n <= 64 && linking_ != Linking::hashed_codes;
  if constexpr (D == 3) at_least(chain_start_, static_cast<std::size_t>(n));
  code_.resize(n);
  for (int i = 0; i < n; ++i) {
    if (exact_keys_) {
      code_[i] = std::uint64_t{1} << i;
    } else {
      std::uint64_t z = static_cast<std::uint64_t>(i) + 0x9E3779B97F4A7C15ULL;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
      code_[i] = z ^ (z >> 31);
    }
  }

  // Initial simplex: facet j omits simplex vertex j; its neighbour opposite simplex vertex k is
  // facet k (they share every vertex but j and k).
  interior_ = Point::Zero();
  for (int v : basis_.simplex) interior_ += points[v];
  interior_ /= (D + 1);
  for (int j = 0; j <= D; ++j) {
    const int id = allocate_facet();
    Facet& f = facets_[id];
    int slot = 0;
    f.key = 0;
    for (int k = 0; k <= D; ++k) {
      if (k == j) continue;
      f.vertex[slot] = basis_.simplex[k];
      f.neighbor[slot] = k;
      f.key += code_[basis_.simplex[k]];
      ++slot;
    }
    if (!compute_plane(id)) return status_ = HullStatus::numerical_failure;
    if constexpr (D == 3) {
      // Counter-clockwise seen from outside, so that every facet is (new ones inherit the order),
      // which the depth-first horizon search relies on.
      const Point e1 = points[f.vertex[1]] - points[f.vertex[0]];
      const Point e2 = points[f.vertex[2]] - points[f.vertex[0]];
      const Point c(e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]);
      if (c.dot(planes_[id].normal) < 0.0) {
        std::swap(f.vertex[1], f.vertex[2]);
        std::swap(f.neighbor[1], f.neighbor[2]);
      }
    }
  }

  // Assign every other point to the first initial facet it is above.
  next_point_.assign(n, -1);
  point_pending_.assign(n, 0);
  for (int v : basis_.simplex) next_point_[v] = -2;  // the simplex's own points are not assigned
  for (int i = 0; i < n; ++i) {
    if (next_point_[i] == -2) continue;
    for (int f = 0; f <= D; ++f) {
      const double dist = distance(f, i);
      if (dist > eps_) {
        add_outside(f, i, dist);
        point_pending_[i] = 1;
        break;
      }
    }
  }

  // Targeting needs finite rays (a ray with an infinite or NaN coordinate has no exit facet to
  // aim at); otherwise, and beyond kMaxTargetedPoints, the whole hull.
  if (targeted) {
    for (const Point& u : rays) targeted &= u.allFinite();
  }
  if (targeted && n <= kMaxTargetedPoints) {
    const int outcome = build_targets(rays);
    if (outcome < 0) return status_ = HullStatus::numerical_failure;
    if (outcome == 0) {
      partial_ = true;
      pack();
      return status_ = HullStatus::ok;
    }
  }

  // Each step adds the point furthest above its facet over all pending facets (dead ones are
  // dropped on the way): far points first make the intermediate hulls large early, so fewer
  // facets are built only to be deleted.
  while (!pending_.empty()) {
    std::size_t best = 0, kept = 0;
    double best_distance = -1.0;
    for (std::size_t k = 0; k < pending_.size(); ++k) {
      const int f = pending_[k];
      if (!alive_[f] || facets_[f].outside_head < 0) continue;
      const double d = facets_[f].furthest_distance;
      if (d > best_distance) {
        best_distance = d;
        best = kept;
      }
      pending_[kept++] = f;
    }
    pending_.resize(kept);
    if (kept == 0) break;
    const int f = pending_[best];
    pending_[best] = pending_.back();
    pending_.pop_back();
    if (!add_point(f, facets_[f].furthest, facets_[f].furthest_distance)) return status_ = HullStatus::numerical_failure;
  }
  pack();
  return status_ = HullStatus::ok;
}

// The pending point furthest above `facet` by more than eps (-1 when none): the next apex that
// makes the facet final, as quickhull would choose it for that facet. Branch-free: a maximum,
// then the first point that has it (whether a point is pending, and whether it beats the best so
// far, are coin flips).
template <int D>
int ConvexHull<D>::furthest_pending_above(int facet, double& distance_out) {
  const int n = static_cast<int>(points_.size());
  const unsigned char* const pending = point_pending_.data();
  const Plane& plane = planes_[facet];
  double* const d = at_least(point_scratch_, static_cast<std::size_t>(n));
  double best = eps_;
  for (int p = 0; p < n; ++p) {
    d[p] = pending[p] ? plane.normal.dot(points_[p]) + plane.offset : -1.0;
    best = std::max(best, d[p]);
  }
  distance_out = best;
  if (!(best > eps_)) return -1;
  for (int p = 0; p < n; ++p)
    if (d[p] == best) return p;
  return -1;
}

// The live facet nearest the origin (smallest depth; a dead facet's depth is +inf), by a minimum
// and then the first facet that has it.
template <int D>
int ConvexHull<D>::nearest_facet() const {
  const double* const depth = depth_.data();
  double m = std::numeric_limits<double>::infinity();
  for (int id = 0; id < used_facets_; ++id) m = std::min(m, depth[id]);
  for (int id = 0; id < used_facets_; ++id)
    if (depth[id] == m) return alive_[id] ? id : -1;
  return -1;
}

// The facet among `ids` (live ones) through which the ray from the origin along u leaves the
// hull, when the origin is inside it: the largest (a . u) / depth. A maximum, then the first.
template <int D>
int ConvexHull<D>::ray_facet(const int* ids, int count, const Point& u) {
  double* const q = at_least(point_scratch_, static_cast<std::size_t>(count));
  double best = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < count; ++k) {
    const int id = ids[k];
    q[k] = planes_[id].normal.dot(u) / depth_[id];
    best = std::max(best, q[k]);
  }
  for (int k = 0; k < count; ++k)
    if (q[k] == best) return ids[k];
  return -1;
}

// Builds only the part of the hull that Q_eps and the rays need, when the origin is inside.
// Returns 0 when every target facet is final (the hull built so far gives exact metrics: see
// build_for_metrics), 1 when the full build must go on (the origin is not strictly inside), -1 on
// a numerical failure.
template <int D>
int ConvexHull<D>::build_targets(std::span<const Point> rays) {
  targeting_ = true;
  const int n_rays = static_cast<int>(rays.size());
  ray_target_.assign(n_rays, -1);
  int* const ray_target = ray_target_.data();
  live_ray_.resize(n_rays);
  for (int k = 0; k < n_rays; ++k) live_ray_[k] = rays[k].squaredNorm() > 0.0;  // zero rays have no exit
  const unsigned char* const live_ray = live_ray_.data();
  int nearest = nearest_facet();
  int last_created = 0;  // facets created by the last step: new_facets_[0, last_created)
  for (;;) {
    // The nearest facet: the old one if it survived, unless a new facet is nearer.
    if (nearest < 0 || !alive_[nearest]) {
      nearest = nearest_facet();
    } else {
      for (int k = 0; k < last_created; ++k) {
        const int id = new_facets_[k];
        nearest = depth_[id] < depth_[nearest] ? id : nearest;
      }
    }
    if (nearest < 0) return -1;
    int apex = -1, target = -1;
    double apex_dist = 0.0;
    if (!(depth_[nearest] > eps_)) {
      // The origin is not strictly inside yet: grow towards it, or stop targeting when the
      // facet that keeps it out is final (no force closure: the full build follows). The rays'
      // exit facets are found afresh once it is inside.
      for (int k = 0; k < n_rays; ++k) ray_target[k] = -1;
      apex = furthest_pending_above(nearest, apex_dist);
      target = nearest;
      if (apex < 0) {
        rebuild_outside_sets();
        return 1;
      }
    } else {
      // Ray targets: a ray's exit facet changes only when it is removed, and then the new one is
      // among the facets just created (the old exit point is now inside the hull).
      int n_live = -1;  // live facets listed in target_scratch_ (-1: not listed this step)
      for (int k = 0; k < n_rays; ++k) {
        if (!live_ray[k]) continue;
        const int t = ray_target[k];
        if (t < 0) {
          // First time inside: the exit facet among all live facets.
          if (n_live < 0) {
            n_live = 0;
            int* const ids = at_least(target_scratch_, static_cast<std::size_t>(used_facets_));
            for (int id = 0; id < used_facets_; ++id) { ids[n_live] = id; n_live += alive_[id]; }
          }
          ray_target[k] = ray_facet(target_scratch_.data(), n_live, rays[k]);
        } else if (!alive_[t]) {
          ray_target[k] = ray_facet(new_facets_.data(), last_created, rays[k]);
        }
        if (ray_target[k] < 0) return -1;
      }
      // The first target facet that is not final yet gets its furthest pending point.
      for (int k = -1; k < n_rays && apex < 0; ++k) {
        if (k >= 0 && !live_ray[k]) continue;
        const int t = k < 0 ? nearest : ray_target[k];
        if (final_[t]) continue;
        apex = furthest_pending_above(t, apex_dist);
        target = t;
        if (apex < 0) final_[t] = 1;
      }
      if (apex < 0) {
        // Every target is final: the metrics are read off them.
        nearest_depth_ = depth_[nearest];
        ray_ratio_.resize(n_rays);
        for (int k = 0; k < n_rays; ++k)
          ray_ratio_[k] = live_ray[k] ? planes_[ray_target[k]].normal.dot(rays[k]) / depth_[ray_target[k]] : 0.0;
        return 0;
      }
    }
    // The visibility search starts at the target, which the apex is above by more than eps.
    if (!add_point(target, apex, apex_dist)) return -1;
    last_created = n_horizon_;
  }
}

// Leaving the targeted build for the full one: every pending point to the first live facet it
// is above (the targeted steps kept no outside sets); the others are inside.
template <int D>
void ConvexHull<D>::rebuild_outside_sets() {
  targeting_ = false;
  pending_.clear();
  for (int id = 0; id < used_facets_; ++id) {
    facets_[id].outside_head = -1;
    facets_[id].furthest = -1;
    facets_[id].furthest_distance = 0.0;
  }
  const int n = static_cast<int>(points_.size());
  for (int p = 0; p < n; ++p) {
    if (!point_pending_[p]) continue;
    point_pending_[p] = 0;
    for (int id = 0; id < used_facets_; ++id) {
      if (!alive_[id]) continue;
      const double d = distance(id, p);
      if (d > eps_) {
        add_outside(id, p, d);
        break;
      }
    }
  }
}

// Copies the live facets' planes into structure-of-arrays storage for the metric loops.
template <int D>
void ConvexHull<D>::pack() {
  const int live = used_facets_ - n_free_;
  packed_count_ = live;
  // Written for every facet and kept only when alive (a branch on it would be a coin flip); the
  // arrays have room for one record past the live ones.
  if (static_cast<int>(packed_offset_.size()) < live + 1) {
    packed_facet_.resize(live + 1);
    packed_offset_.resize(live + 1);
    for (auto& c : packed_normal_) c.resize(live + 1);
  }
  int* const ids = packed_facet_.data();
  double* const offsets = packed_offset_.data();
  double* normals[D];
  for (int c = 0; c < D; ++c) normals[c] = packed_normal_[c].data();
  int k = 0;
  for (int id = 0; id < used_facets_ && k < live; ++id) {
    ids[k] = id;
    offsets[k] = planes_[id].offset;
    for (int c = 0; c < D; ++c) normals[c][k] = planes_[id].normal[c];
    k += alive_[id];
  }
}

template <int D>
int ConvexHull<D>::merged_facet_count() {
  if (status_ != HullStatus::ok) return 0;
  if (partial_) return -1;
  if (small_active_) return small_->merged_facet_count();
  const int n = static_cast<int>(facets_.size());
  union_parent_.resize(n);
  for (int k = 0; k < packed_count_; ++k) union_parent_[packed_facet_[k]] = packed_facet_[k];
  auto root = [&](int i) {
    while (union_parent_[i] != i) i = union_parent_[i] = union_parent_[union_parent_[i]];
    return i;
  };
  // Two adjacent simplices are one facet when each one's vertex off the shared ridge lies on the
  // other's plane (within eps). First the adjacent pairs are listed once each (f < g, appended
  // without a branch: which side is smaller is a coin flip); then both tests run on every pair.
  std::array<int, 2>* const pairs = at_least(merge_pairs_, static_cast<std::size_t>(D) * packed_count_);
  int n_pairs = 0;
  for (int k = 0; k < packed_count_; ++k) {
    const int id = packed_facet_[k];
    const Facet& f = facets_[id];
    for (int s = 0; s < D; ++s) {
      pairs[n_pairs] = {id, s};
      n_pairs += f.neighbor[s] > id;
    }
  }
  int n_coplanar = 0;  // coplanar pairs overwrite the list's front as it is consumed
  for (int p = 0; p < n_pairs; ++p) {
    // The neighbours' planes are scattered over the facet arrays: fetch a few pairs ahead so
    // that the cache misses overlap.
    constexpr int kAhead = 8;
    if (p + kAhead < n_pairs) {
      const auto [ahead, ahead_slot] = pairs[p + kAhead];
      const int neighbor_ahead = facets_[ahead].neighbor[ahead_slot];
      __builtin_prefetch(&planes_[neighbor_ahead]);
      __builtin_prefetch(&facets_[neighbor_ahead].key);
    }
    // Both tests run for every pair and coplanar pairs are appended without a branch: about
    // one pair in five passes the first test, too many to predict.
    const auto [id, s] = pairs[p];
    const Facet& f = facets_[id];
    const int g_id = f.neighbor[s];
    const Facet& g = facets_[g_id];
    // g's vertex off the shared ridge: with point bits for codes it is the one bit of g's key
    // that f's lacks; otherwise found by g's slot that points back at f.
    int g_vertex;
    if (exact_keys_) {
      g_vertex = std::countr_zero(g.key & ~f.key);
    } else {
      int g_slot = 0;
      for (int k = 0; k < D; ++k) g_slot = g.neighbor[k] == id ? k : g_slot;
      g_vertex = g.vertex[g_slot];
    }
    const bool coplanar = (std::abs(distance(g_id, f.vertex[s])) <= eps_) &
                          (std::abs(distance(id, g_vertex)) <= eps_);
    pairs[n_coplanar] = {id, g_id};
    n_coplanar += coplanar;
  }
  int groups = packed_count_;
  for (int p = 0; p < n_coplanar; ++p) {
    const int a = root(pairs[p][0]), b = root(pairs[p][1]);
    if (a != b) {
      union_parent_[a] = b;
      --groups;
    }
  }
  return groups;
}

template class ConvexHull<2>;
template class ConvexHull<3>;
template class ConvexHull<4>;
template class ConvexHull<5>;
template class ConvexHull<6>;

}  // namespace gwsweep
