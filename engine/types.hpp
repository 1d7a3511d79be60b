#pragma once
// Basic vocabulary of the engine: SI units everywhere, z up (gravity along -z).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace pendular {

using Vec3 = Eigen::Vector3d;
using Index = std::uint32_t;

// Axis-aligned box, used for the neighbor grid and for periodic directions.
struct Box {
  Vec3 lower = Vec3::Zero();
  Vec3 upper = Vec3::Zero();
  Vec3 extent() const { return upper - lower; }
};

}  // namespace pendular
