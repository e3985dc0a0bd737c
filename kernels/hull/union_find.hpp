#pragma once
// The merged facet count's last phase, shared by both hulls (ConvexHull<D>, SmallHull3): the
// coplanar adjacent pairs joined by a union-find, and the groups left counted.

#include <array>

namespace gwsweep::hull_detail {

/// `parent[f] == f` for every one of the `n_facets` facets listed; `pairs[0, n_pairs)` are the
/// coplanar adjacent pairs (facet ids, any integer type). Returns the number of groups: n_facets
/// less one per pair that joins two groups. Path halving; the parent array is left joined.
template <class Index, class PairIndex>
int count_merged_groups(Index* parent, const std::array<PairIndex, 2>* pairs, int n_pairs,
                        int n_facets) {
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  int groups = n_facets;
  for (int p = 0; p < n_pairs; ++p) {
    const int a = root(pairs[p][0]), b = root(pairs[p][1]);
    if (a != b) {
      parent[a] = static_cast<Index>(b);
      --groups;
    }
  }
  return groups;
}

}  // namespace gwsweep::hull_detail
