#pragma once
// The hulls' structural and tuning constants, named once: sizes, hash multipliers, how far ahead
// a loop prefetches. None of them changes a result (the tolerances, which do, are in
// kernels/tolerances.hpp); each was chosen by measurement (bench/README.md).

#include <cstddef>
#include <cstdint>

namespace gwsweep::hull_constants {

// ConvexHull<D> (kernels/quickhull.hpp).

/// Facet slots of the first allocation; the per-facet arrays then double.
inline constexpr std::size_t kFirstFacetCapacity = 64;
/// With at most this many points each point's ridge-key code is its own bit (exact keys);
/// beyond, a 64-bit hash of its index (every key pair is then verified).
inline constexpr int kMaxExactKeyPoints = 64;
/// The ridge table has at least 2^kRidgeTableMinBits slots and at least kRidgeTableSlotsPerRidge
/// slots per ridge occurrence (each pair fills one slot: at most 1/8 full).
inline constexpr int kRidgeTableMinBits = 6;
inline constexpr std::size_t kRidgeTableSlotsPerRidge = 4;
/// Fibonacci hashing: 2^64 / golden ratio (the ridge table's home slots, SplitMix64's increment).
inline constexpr std::uint64_t kGoldenRatio64 = 0x9E3779B97F4A7C15ULL;
/// SplitMix64's two multipliers (the hashed ridge-key codes).
inline constexpr std::uint64_t kSplitMix64Mul1 = 0xBF58476D1CE4E5B9ULL;
inline constexpr std::uint64_t kSplitMix64Mul2 = 0x94D049BB133111EBULL;
/// merged_facet_count fetches the neighbour of the pair this many pairs ahead.
inline constexpr int kMergePrefetchAhead = 8;

// SmallHull3 (kernels/small_hull3.hpp).

/// Zero points past the last input point, so that the passes over the points can take up to
/// this many at a time (two AVX2 registers) without a tail loop.
inline constexpr int kPointPadding = 8;
/// The pivots' pricing cache: 2^kPricedBits entries, direct-mapped by Fibonacci hashing with
/// 2^32 / golden ratio; a tag is the build's number above the 24-bit vertex triple (8 bits per
/// vertex), and the build number wraps after 2^kPricedBuildBits builds.
inline constexpr int kPricedBits = 6;
inline constexpr std::uint32_t kGoldenRatio32 = 0x9E3779B1u;
inline constexpr int kPricedVertexBits = 8;
inline constexpr int kPricedBuildBits = 40;

}  // namespace gwsweep::hull_constants
