#pragma once
// Part of ConvexHull<D> (kernels/quickhull.hpp), included by kernels/quickhull.cpp only, which
// holds the explicit instantiations: member definitions of one phase of the build.
//
// The initial simplex's facets (its vertices come from compute_affine_basis, affine_basis.hpp)
// and the ridge-key codes every facet's key is summed from.

#include <cstdint>

#include "kernels/hull/constants.hpp"
#include "kernels/hull/storage.hpp"
#include "kernels/quickhull.hpp"

namespace gwsweep {

namespace hull_detail {
// The hashed ridge-key code of point i: SplitMix64's finaliser of the index.
inline std::uint64_t hashed_ridge_code(int i) {
  using namespace hull_constants;
  std::uint64_t z = static_cast<std::uint64_t>(i) + kGoldenRatio64;
  z = (z ^ (z >> 30)) * kSplitMix64Mul1;
  z = (z ^ (z >> 27)) * kSplitMix64Mul2;
  return z ^ (z >> 31);
}
}  // namespace hull_detail

// Ridge-key codes: distinct bits when they fit in 64, else a fixed 64-bit mix of the index.
template <int D>
[[gnu::always_inline]] inline void ConvexHull<D>::assign_ridge_codes() {
  using namespace hull_constants;
  const int n = static_cast<int>(points_.size());
  exact_keys_ = n <= kMaxExactKeyPoints && linking_ != Linking::hashed_codes;
  if constexpr (D == 3) hull_detail::at_least(chain_start_, static_cast<std::size_t>(n));
  code_.resize(n);
  for (int i = 0; i < n; ++i) {
    code_[i] = exact_keys_ ? std::uint64_t{1} << i : hull_detail::hashed_ridge_code(i);
  }
}

// Initial simplex: facet j omits simplex vertex j; its neighbour opposite simplex vertex k is
// facet k (they share every vertex but j and k). False when a plane cannot be computed.
template <int D>
[[gnu::always_inline]] inline bool ConvexHull<D>::make_initial_simplex() {
  const std::span<const Point> points = points_;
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
    if (!compute_plane(id)) return false;
    if constexpr (D == 3) {
      // Counter-clockwise seen from outside, so that every facet is (new ones inherit the order),
      // which the depth-first horizon search relies on.
      const Point e1 = points[f.vertex[1]] - points[f.vertex[0]];
      const Point e2 = points[f.vertex[2]] - points[f.vertex[0]];
      const Point c(e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                    e1[0] * e2[1] - e1[1] * e2[0]);
      if (c.dot(planes_[id].normal) < 0.0) {
        std::swap(f.vertex[1], f.vertex[2]);
        std::swap(f.neighbor[1], f.neighbor[2]);
      }
    }
  }
  return true;
}

}  // namespace gwsweep
