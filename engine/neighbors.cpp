#include "engine/neighbors.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pendular {

void wrap_into_box(Particles& particles, const NeighborSettings& settings) {
  for (int axis = 0; axis < 2; ++axis) {
    if (!settings.periodic[axis]) continue;
    const double lo = settings.periodic_box.lower[axis];
    const double length = settings.periodic_box.upper[axis] - lo;
    for (auto& x : particles.position) x[axis] -= length * std::floor((x[axis] - lo) / length);
  }
}

void require_listable(std::size_t grains) {
  if (grains > max_listed_grains)
    throw std::length_error("neighbor list: " + std::to_string(grains) + " grains, more than the engine's " +
                            std::to_string(max_listed_grains));
}

void NeighborList::build(Particles& particles, const NeighborSettings& settings) {
  settings_ = settings;
  const std::size_t n = particles.size();
  require_listable(n);
  frame_.periodic = settings.periodic;
  frame_.length = settings.periodic_box.extent();
  for (int axis = 0; axis < 2; ++axis)
    if (settings.periodic[axis] && !(frame_.length[axis] > 0.0))
      throw std::invalid_argument("neighbor list: periodic direction with an empty box");
  wrap_into_box(particles, settings);

  double max_radius = 0.0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = Vec3::Constant(std::numeric_limits<double>::lowest());
  for (std::size_t i = 0; i < n; ++i) {
    max_radius = std::max(max_radius, particles.radius[i]);
    lo = lo.cwiseMin(particles.position[i]);
    hi = hi.cwiseMax(particles.position[i]);
  }
  for (int axis = 0; axis < 2; ++axis) {
    if (!settings.periodic[axis]) continue;
    lo[axis] = settings.periodic_box.lower[axis];
    hi[axis] = settings.periodic_box.upper[axis];
  }
  if (n == 0) {
    lo = hi = Vec3::Zero();
  }
  const double cell_size = 2.0 * max_radius + settings.reach + settings.skin;
  // Grid: periodic directions tile the box exactly; others cover the grains' bounding box.
  std::array<int, 3> cells{};
  Vec3 cell_length;
  for (int axis = 0; axis < 3; ++axis) {
    const double extent = hi[axis] - lo[axis];
    const double fit = cell_size > 0.0 ? std::floor(extent / cell_size) : 1.0;
    const int count = static_cast<int>(std::clamp(fit, 1.0, 1024.0));
    cells[axis] = count;
    cell_length[axis] = extent > 0.0 ? extent / count : 1.0;
  }
  // A scattered system (grains flung far away) must not ask for more cells than grains.
  const std::size_t cell_limit = 8 * n + 64;
  while (static_cast<std::size_t>(cells[0]) * cells[1] * cells[2] > cell_limit) {
    const int widest = static_cast<int>(std::max_element(cells.begin(), cells.end()) - cells.begin());
    cells[widest] = std::max(1, cells[widest] / 2);
    cell_length[widest] = (hi[widest] - lo[widest]) / cells[widest];
  }
  const std::size_t cell_total = static_cast<std::size_t>(cells[0]) * cells[1] * cells[2];

  auto cell_coordinate = [&](const Vec3& x, int axis) {
    const int c = static_cast<int>(std::floor((x[axis] - lo[axis]) / cell_length[axis]));
    return std::clamp(c, 0, cells[axis] - 1);
  };
  // Counting sort of grains into cells, serial and therefore in index order within each cell.
  cell_of_.resize(n);
  cell_start_.assign(cell_total + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& x = particles.position[i];
    const std::size_t c =
        (static_cast<std::size_t>(cell_coordinate(x, 2)) * cells[1] + cell_coordinate(x, 1)) * cells[0] +
        cell_coordinate(x, 0);
    cell_of_[i] = static_cast<Index>(c);
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < cell_total; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_grains_.resize(n);
  {
    std::vector<Index> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cell_grains_[fill[cell_of_[i]]++] = static_cast<Index>(i);
  }

  // Neighbor cell offsets along each axis, deduplicated after wrapping so that a short periodic
  // direction (fewer than three cells) never visits a cell twice.
  auto axis_neighbors = [&](int c, int axis, std::array<int, 3>& out) {
    int count = 0;
    const bool wraps = axis < 2 && settings.periodic[axis];
    for (int offset = -1; offset <= 1; ++offset) {
      int k = c + offset;
      if (wraps) {
        k = (k + cells[axis]) % cells[axis];
      } else if (k < 0 || k >= cells[axis]) {
        continue;
      }
      if (std::find(out.begin(), out.begin() + count, k) == out.begin() + count) out[count++] = k;
    }
    return count;
  };

  const int threads = omp_get_max_threads();
  thread_partners_.resize(threads);
  for (auto& buffer : thread_partners_) buffer.clear();  // a serial build leaves the other buffers unused
  const double reach_and_skin = settings.reach + settings.skin;
  first.assign(n + 1, 0);
#pragma omp parallel if (n >= settings.min_parallel_grains)
  {
    const int t = omp_get_thread_num();
    auto& partners = thread_partners_[t];
    std::vector<Index> candidates;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 xi = particles.position[i];
      const double ri = particles.radius[i];
      std::array<int, 3> nx{}, ny{}, nz{};
      const int cx = cell_coordinate(xi, 0), cy = cell_coordinate(xi, 1), cz = cell_coordinate(xi, 2);
      const int kx = axis_neighbors(cx, 0, nx), ky = axis_neighbors(cy, 1, ny), kz = axis_neighbors(cz, 2, nz);
      candidates.clear();
      for (int a = 0; a < kz; ++a)
        for (int b = 0; b < ky; ++b)
          for (int c = 0; c < kx; ++c) {
            const std::size_t cell = (static_cast<std::size_t>(nz[a]) * cells[1] + ny[b]) * cells[0] + nx[c];
            for (Index s = cell_start_[cell]; s < cell_start_[cell + 1]; ++s) {
              const Index j = cell_grains_[s];
              if (j <= i) continue;
              const Vec3 d = frame_.wrap(particles.position[j] - xi);
              const double cutoff = ri + particles.radius[j] + reach_and_skin;
              if (d.squaredNorm() < cutoff * cutoff) candidates.push_back(j);
            }
          }
      std::sort(candidates.begin(), candidates.end());
      first[i + 1] = static_cast<Index>(candidates.size());
      partners.insert(partners.end(), candidates.begin(), candidates.end());
    }
  }
  for (std::size_t i = 0; i < n; ++i) first[i + 1] += first[i];
  // Static schedule: thread t handled a contiguous block, so concatenating in thread order is index order.
  partner.clear();
  for (int t = 0; t < threads; ++t)
    partner.insert(partner.end(), thread_partners_[t].begin(), thread_partners_[t].end());
  owner.resize(partner.size());
  for (std::size_t i = 0; i < n; ++i)
    for (Index p = first[i]; p < first[i + 1]; ++p) owner[p] = static_cast<Index>(i);

  incoming_first.assign(n + 1, 0);
  for (Index j : partner) ++incoming_first[j + 1];
  for (std::size_t i = 0; i < n; ++i) incoming_first[i + 1] += incoming_first[i];
  incoming_pair.resize(partner.size());
  {
    std::vector<Index> fill(incoming_first.begin(), incoming_first.end() - 1);
    for (std::size_t p = 0; p < partner.size(); ++p) incoming_pair[fill[partner[p]]++] = static_cast<Index>(p);
  }
  position_at_build_ = particles.position;
  ++builds_;
}

double NeighborList::max_displacement(const Particles& particles) const {
  if (position_at_build_.size() != particles.size()) return std::numeric_limits<double>::infinity();
  double max_sq = 0.0;
  const std::size_t n = particles.size();
#pragma omp parallel for schedule(static) reduction(max : max_sq) if (n >= settings_.min_parallel_grains)
  for (std::size_t i = 0; i < n; ++i)
    max_sq = std::max(max_sq, frame_.wrap(particles.position[i] - position_at_build_[i]).squaredNorm());
  return std::sqrt(max_sq);
}

}  // namespace pendular
