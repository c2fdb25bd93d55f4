#pragma once
// The quality oracle: a greedy top-down SAH builder that evaluates every split position of
// the centroid-sorted triangles on all three axes (a "full sweep", as opposed to binning).
// Slow but exact for its cost model; the other builders' SAH is compared against it.

#include <span>

#include "bvh/build_settings.h"
#include "bvh/builder.h"

namespace reel {

// Decisions per node of N triangles, depth d (root 0), same cost model as the binned builders:
// - N <= leaf_size, or d == max_depth - 1 (the depth cap): leaf of whatever the node holds.
// - Otherwise the best split over every position of the three centroid orders (centroid =
//   aabb_centroid(triangle_bounds(t)), ties ordered by triangle index), cost
//   K_T + K_I * (A_L * N_L + A_R * N_R) / A_P (areas in double), is taken if it beats the
//   leaf cost K_I * N.
// - If no split beats the leaf: a leaf when N <= max_leaf_size, else an object-median split
//   (the first N / 2 in centroid order) along the axis of largest centroid extent, the lowest
//   axis on ties. With all centroids equal that is the median by triangle index.
// Deterministic: the same input gives a byte-identical Bvh. Children are allocated as adjacent
// pairs (right = left + 1); 0 triangles give a Bvh with no nodes.
class SweepBuilder : public Builder {
  public:
    // Throws Error if settings.validate() does.
    explicit SweepBuilder(const BuildSettings& settings);

    const char* name() const override { return "sweep"; }
    Bvh build(std::span<const Triangle> triangles) override;

  private:
    BuildSettings settings_;
};

}  // namespace reel
