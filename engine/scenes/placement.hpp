#pragma once
// Placement without overlap (docs/physics.md, sample preparation step 1): at random, or on a loose
// lattice with jitter where a random fill cannot reach the density asked of it.
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "engine/types.hpp"

namespace pendular {

// Where grains may be placed: an axis-aligned box, or a vertical cylinder when radius > 0.
struct PlacementRegion {
  Box box;                   // for a cylinder: z range from box.lower.z to box.upper.z
  Vec3 axis = Vec3::Zero();  // cylinder axis (x, y)
  double cylinder_radius = 0;
};

// Thrown when a grain finds no free spot: which grain, and how many were placed before it.
class NoFreeSpot : public std::runtime_error {
 public:
  NoFreeSpot(std::size_t grain, std::size_t placed, int attempts);
  std::size_t grain, placed;
};

// Random sequential addition, largest grains first so that the small ones fill the holes. Returns the
// centers in the order of `radii`. Throws NoFreeSpot when a grain cannot be placed, std::runtime_error
// when a grain is larger than the region.
std::vector<Vec3> place_without_overlap(const std::vector<double>& radii, const PlacementRegion& region,
                                        std::uint64_t seed, int attempts_per_grain = 20000);

// A simple cubic lattice of spacing `spacing_factor` x the largest diameter, filled from the region's
// floor up in as many layers as the grains need (the region's top is not a bound), the grains on the
// sites in a seeded random order, each moved at random within its own cube so that no two overlap and
// the fall does not keep the lattice. Returns the centers in the order of `radii`; never fails for
// a region that holds one site (std::invalid_argument otherwise).
std::vector<Vec3> place_on_lattice(const std::vector<double>& radii, const PlacementRegion& region, std::uint64_t seed,
                                   double spacing_factor = 1.25);

// Sites in one layer of that lattice, for grains of at most `largest_radius`.
std::size_t lattice_sites_per_layer(double largest_radius, const PlacementRegion& region, double spacing_factor = 1.25);

}  // namespace pendular
