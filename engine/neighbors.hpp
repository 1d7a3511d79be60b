#pragma once
// Linked cells plus a Verlet list with a skin. The list holds every pair whose surfaces are closer
// than reach + skin at build time, so it stays complete for pairs within `reach` of contact until a
// grain has moved half the skin. `reach` is how far beyond contact a pair can interact (liquid bridges
// act across a gap up to their rupture distance).
#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include "engine/particles.hpp"
#include "engine/types.hpp"

namespace pendular {

struct NeighborSettings {
  double skin = 0;                                // m
  double reach = 0;                               // m, largest interaction distance beyond contact
  std::array<bool, 2> periodic = {false, false};  // x, y
  Box periodic_box;                               // bounds of the periodic directions
  std::size_t min_parallel_grains = 1000;
};

// Displacement from a to b under the minimum-image convention in the periodic directions.
struct PeriodicFrame {
  std::array<bool, 2> periodic = {false, false};
  Vec3 length = Vec3::Zero();
  Vec3 wrap(Vec3 d) const {
    if (periodic[0]) d.x() -= length.x() * std::nearbyint(d.x() / length.x());
    if (periodic[1]) d.y() -= length.y() * std::nearbyint(d.y() / length.y());
    return d;
  }
};

// The frame as the vectorized loops use it: d -= L round(d / L), with L = 0 in a direction that is
// not periodic (so the same arithmetic runs without a branch).
struct MinimumImage {
  double length_x, inverse_x, length_y, inverse_y;
  explicit MinimumImage(const PeriodicFrame& frame)
      : length_x(frame.periodic[0] ? frame.length.x() : 0.0),
        inverse_x(frame.periodic[0] ? 1.0 / frame.length.x() : 0.0),
        length_y(frame.periodic[1] ? frame.length.y() : 0.0),
        inverse_y(frame.periodic[1] ? 1.0 / frame.length.y() : 0.0) {}
};

// The most grains a list may hold: the pair kernel addresses a grain's packed triples with a signed
// 32-bit offset, 3 i (engine/pair_kernel.cpp; with it GCC gathers, with a 64-bit one it did not).
inline constexpr std::size_t max_listed_grains = static_cast<std::size_t>(std::numeric_limits<int>::max() / 3);

// Throws std::length_error, naming both counts, when `grains` is above max_listed_grains.
void require_listable(std::size_t grains);

// Half list in compressed rows: the pairs of grain i are first[i] .. first[i+1]-1, partner j > i,
// sorted by j. incoming lists, for each grain j, the pairs where it is the partner, in pair order, so
// forces can be gathered per grain without atomics in a fixed order (deterministic for any thread count).
class NeighborList {
 public:
  void build(Particles& particles, const NeighborSettings& settings);
  // A grain or wall that moved `largest_displacement` since the build may have left the list's
  // reach: more than half the skin the list was built with (not the skin asked for since).
  bool needs_rebuild(double largest_displacement) const { return 2.0 * largest_displacement > settings_.skin; }
  double max_displacement(const Particles& particles) const;

  std::size_t pair_count() const { return partner.size(); }
  // Index of the pair (i, j), i < j, or npos when the list does not hold it (rows are sorted by j).
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  std::size_t find(Index i, Index j) const {
    const auto row_begin = partner.begin() + first[i], row_end = partner.begin() + first[i + 1];
    const auto found = std::lower_bound(row_begin, row_end, j);
    return found == row_end || *found != j ? npos : static_cast<std::size_t>(found - partner.begin());
  }
  std::size_t build_count() const { return builds_; }
  // Positions at the last build: the reference of the rebuild criterion (part of a checkpoint).
  const std::vector<Vec3>& reference_positions() const { return position_at_build_; }
  const PeriodicFrame& frame() const { return frame_; }
  const NeighborSettings& settings() const { return settings_; }

  std::vector<Index> first;
  std::vector<Index> owner;    // i of each pair
  std::vector<Index> partner;  // j of each pair
  std::vector<Index> incoming_first;
  std::vector<Index> incoming_pair;

 private:
  NeighborSettings settings_;
  PeriodicFrame frame_;
  std::vector<Vec3> position_at_build_;
  std::size_t builds_ = 0;
  // Scratch reused between builds: no allocation in steady state.
  std::vector<Index> cell_of_, cell_start_, cell_grains_;
  std::vector<std::vector<Index>> thread_partners_;
};

// Wraps positions of the periodic directions back into the periodic box.
void wrap_into_box(Particles& particles, const NeighborSettings& settings);

}  // namespace pendular
