#pragma once
// Part of ConvexHull<D> (kernels/quickhull.hpp), included by kernels/quickhull.cpp only, which
// holds the explicit instantiations: member definitions of one phase of the build.
//
// Packing the live facets into structure-of-arrays storage for the metric loops.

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

}  // namespace gwsweep
