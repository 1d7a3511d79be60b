#include "engine/scenes/placement.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include "engine/random.hpp"

namespace pendular {

NoFreeSpot::NoFreeSpot(std::size_t grain_index, std::size_t placed_before, int attempts)
    : std::runtime_error("placement: no free spot for grain " + std::to_string(grain_index) + " after " +
                         std::to_string(attempts) + " attempts (" + std::to_string(placed_before) + " grains placed)"),
      grain(grain_index),
      placed(placed_before) {}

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
  std::size_t placed_count = 0;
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
    if (!placed) throw NoFreeSpot(g, placed_count, attempts_per_grain);
    ++placed_count;
  }
  return centers;
}

namespace {

// One layer's sites (x, y) of the lattice, row by row: those from which a grain of `largest_radius`
// moved by up to `jitter` along each axis stays inside the region.
std::vector<std::pair<double, double>> layer_sites(double largest_radius, const PlacementRegion& region, double spacing,
                                                   double jitter) {
  std::vector<std::pair<double, double>> sites;
  const bool cylinder = region.cylinder_radius > 0.0;
  const double margin = largest_radius + jitter;
  if (cylinder) {
    // A move of up to `jitter` along x and y reaches sqrt(2) jitter away from the site.
    const double reach = region.cylinder_radius - largest_radius - std::sqrt(2.0) * jitter;
    if (reach < 0.0) return sites;
    const auto rows = static_cast<std::int64_t>(std::floor(reach / spacing));
    for (std::int64_t iy = -rows; iy <= rows; ++iy)
      for (std::int64_t ix = -rows; ix <= rows; ++ix) {
        const double x = static_cast<double>(ix) * spacing, y = static_cast<double>(iy) * spacing;
        if (x * x + y * y <= reach * reach) sites.emplace_back(region.axis.x() + x, region.axis.y() + y);
      }
    return sites;
  }
  const double width_x = region.box.upper.x() - region.box.lower.x() - 2.0 * margin;
  const double width_y = region.box.upper.y() - region.box.lower.y() - 2.0 * margin;
  if (width_x < 0.0 || width_y < 0.0) return sites;
  const auto columns = static_cast<std::int64_t>(std::floor(width_x / spacing)) + 1;
  const auto rows = static_cast<std::int64_t>(std::floor(width_y / spacing)) + 1;
  for (std::int64_t iy = 0; iy < rows; ++iy)
    for (std::int64_t ix = 0; ix < columns; ++ix)
      sites.emplace_back(region.box.lower.x() + margin + static_cast<double>(ix) * spacing,
                         region.box.lower.y() + margin + static_cast<double>(iy) * spacing);
  return sites;
}

}  // namespace

std::size_t lattice_sites_per_layer(double largest_radius, const PlacementRegion& region, double spacing_factor) {
  const double spacing = spacing_factor * 2.0 * largest_radius;
  return layer_sites(largest_radius, region, spacing, 0.5 * spacing - largest_radius).size();
}

std::vector<Vec3> place_on_lattice(const std::vector<double>& radii, const PlacementRegion& region, std::uint64_t seed,
                                   double spacing_factor) {
  const std::size_t n = radii.size();
  std::vector<Vec3> centers(n, Vec3::Zero());
  if (n == 0) return centers;
  if (!(spacing_factor >= 1.0)) throw std::invalid_argument("lattice placement: the spacing factor must be >= 1");
  const double largest = *std::max_element(radii.begin(), radii.end());
  const double spacing = spacing_factor * 2.0 * largest;
  // Half the gap between two grains of the largest size on neighboring sites: each stays in its cube.
  const double jitter = 0.5 * spacing - largest;
  const auto sites = layer_sites(largest, region, spacing, jitter);
  if (sites.empty()) throw std::invalid_argument("lattice placement: the region is narrower than one lattice cell");
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  Random random(seed);
  for (std::size_t k = n - 1; k > 0; --k) std::swap(order[k], order[random.below(k + 1)]);  // Fisher-Yates
  const double first_layer = region.box.lower.z() + largest + jitter;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& [x, y] = sites[k % sites.size()];
    const double z = first_layer + static_cast<double>(k / sites.size()) * spacing;
    centers[order[k]] = Vec3(x + random.uniform(-jitter, jitter), y + random.uniform(-jitter, jitter),
                             z + random.uniform(-jitter, jitter));
  }
  return centers;
}

}  // namespace pendular
