#pragma once
// Basic vocabulary of the engine: SI units everywhere, z up (gravity along -z).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace pendular {

using Vec3 = Eigen::Vector3d;
using Index = std::uint32_t;

// Axis-aligned box, used for the neighbor grid and for periodic directions.
struct Box {
  Vec3 lower = Vec3::Zero();
  Vec3 upper = Vec3::Zero();
  Vec3 extent() const { return upper - lower; }
};

// The share [begin, end) of `count` items that thread `thread` of `threads` takes in a static split:
// equal blocks in thread order, so that per-thread lists joined in thread order are in item order.
inline std::pair<std::size_t, std::size_t> static_block(std::size_t count, int thread, int threads) {
  const std::size_t share = (count + static_cast<std::size_t>(threads) - 1) / static_cast<std::size_t>(threads);
  const std::size_t begin = std::min(count, static_cast<std::size_t>(thread) * share);
  return {begin, std::min(count, begin + share)};
}

}  // namespace pendular
