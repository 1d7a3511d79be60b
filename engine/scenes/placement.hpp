#pragma once
// Random placement without overlap (docs/physics.md, sample preparation step 1).
#include <cstdint>
#include <vector>

#include "engine/types.hpp"

namespace pendular {

// Where grains may be placed: an axis-aligned box, or a vertical cylinder when radius > 0.
struct PlacementRegion {
  Box box;                   // for a cylinder: z range from box.lower.z to box.upper.z
  Vec3 axis = Vec3::Zero();  // cylinder axis (x, y)
  double cylinder_radius = 0;
};

// Random sequential addition, largest grains first so that the small ones fill the holes. Returns the
// centers in the order of `radii`. Throws std::runtime_error naming the grain when one cannot be placed.
std::vector<Vec3> place_without_overlap(const std::vector<double>& radii, const PlacementRegion& region,
                                        std::uint64_t seed, int attempts_per_grain = 20000);

}  // namespace pendular
