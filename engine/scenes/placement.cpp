#include "engine/scenes/placement.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "engine/random.hpp"

namespace pendular {

std::vector<Vec3> place_without_overlap(const std::vector<double>& radii, const PlacementRegion& region,
                                        std::uint64_t seed, int attempts_per_grain) {
  const std::size_t n = radii.size();
  std::vector<Vec3> centers(n, Vec3::Zero());
  if (n == 0) return centers;
  const double max_radius = *std::max_element(radii.begin(), radii.end());
  const double cell = 2.0 * max_radius;
  const bool cylinder = region.cylinder_radius > 0.0;

  // Spatial hash of placed grains: any overlapping grain lies in the 27 cells around a candidate.
  std::unordered_map<std::int64_t, std::vector<std::size_t>> grid;
  auto cell_index = [&](const Vec3& x, int dx, int dy, int dz) {
    const std::int64_t ix = static_cast<std::int64_t>(std::floor((x.x() - region.box.lower.x()) / cell)) + dx;
    const std::int64_t iy = static_cast<std::int64_t>(std::floor((x.y() - region.box.lower.y()) / cell)) + dy;
    const std::int64_t iz = static_cast<std::int64_t>(std::floor((x.z() - region.box.lower.z()) / cell)) + dz;
    return (iz * 1000003 + iy) * 1000003 + ix;
  };

  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return radii[a] > radii[b]; });
  Random random(seed);
  for (const std::size_t g : order) {
    const double r = radii[g];
    const Vec3 lo = region.box.lower + Vec3::Constant(r);
    const Vec3 hi = region.box.upper - Vec3::Constant(r);
    if ((hi.array() < lo.array()).any() || (cylinder && region.cylinder_radius < r))
      throw std::runtime_error("placement: grain " + std::to_string(g) + " is larger than the region");
    bool placed = false;
    for (int attempt = 0; attempt < attempts_per_grain && !placed; ++attempt) {
      Vec3 x(random.uniform(lo.x(), hi.x()), random.uniform(lo.y(), hi.y()), random.uniform(lo.z(), hi.z()));
      if (cylinder) {
        // Uniform over the disk of admissible centers.
        const double reach = region.cylinder_radius - r;
        const double rho = reach * std::sqrt(random.uniform());
        const double angle = 2.0 * 3.141592653589793 * random.uniform();
        x.x() = region.axis.x() + rho * std::cos(angle);
        x.y() = region.axis.y() + rho * std::sin(angle);
      }
      bool free = true;
      for (int dz = -1; dz <= 1 && free; ++dz)
        for (int dy = -1; dy <= 1 && free; ++dy)
          for (int dx = -1; dx <= 1 && free; ++dx) {
            const auto it = grid.find(cell_index(x, dx, dy, dz));
            if (it == grid.end()) continue;
            for (const std::size_t other : it->second) {
              const double touch = r + radii[other];
              if ((centers[other] - x).squaredNorm() < touch * touch) {
                free = false;
                break;
              }
            }
          }
      if (!free) continue;
      centers[g] = x;
      grid[cell_index(x, 0, 0, 0)].push_back(g);
      placed = true;
    }
    if (!placed)
      throw std::runtime_error("placement: no free spot for grain " + std::to_string(g) + " after " +
                               std::to_string(attempts_per_grain) + " attempts; enlarge the region");
  }
  return centers;
}

}  // namespace pendular
