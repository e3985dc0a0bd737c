#pragma once
// Part of ConvexHull<D> (kernels/quickhull.hpp), included by kernels/quickhull.cpp only, which
// holds the explicit instantiations: member definitions of one phase of the build.
//
// Cone linking: pairing the new facets' ridges (along the horizon chain, by ridge keys, by walks).

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "kernels/hull/storage.hpp"
#include "kernels/quickhull.hpp"
#include "kernels/tolerances.hpp"

namespace gwsweep {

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
  using namespace hull_constants;
  int bits = kRidgeTableMinBits;
  std::size_t cap = std::size_t{1} << bits;
  while (cap < kRidgeTableSlotsPerRidge * occurrences) {
    cap *= 2;
    ++bits;
  }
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
  Lookup* const lookups = hull_detail::at_least(ridge_lookups_, occurrences);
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
    direct += static_cast<std::size_t>(hull_detail::kBitCount[own] - 1);
    for (unsigned m = ~own & ((1u << D) - 1); m != 0; m &= m - 1) {
      const int j = std::countr_zero(m);
      const std::uint64_t key = fkey - code[f.vertex[j]];
      const std::size_t h = static_cast<std::size_t>((key * kGoldenRatio64) >> shift);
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
    for (int k = 0; k < h; ++k)
      ok &= starting[facets[created[k]].vertex[kNext[horizon[k][1]]]] == k;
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

}  // namespace gwsweep
