#pragma once
// The velocity-Verlet updates of every grain (the paper's integration scheme) as flat loops over packed
// triples that the compiler vectorizes. Compiled with -ffp-contract=off like the pair kernel: the
// vector body and the scalar remainder then give the same bits, whatever a thread's share.
#include <cstddef>

#include "engine/grain_shares.hpp"
#include "engine/neighbors.hpp"
#include "engine/types.hpp"

namespace pendular {

struct GrainColumns {
  Vec3* position = nullptr;
  Vec3* velocity = nullptr;
  Vec3* spin = nullptr;
  const Vec3* force = nullptr;
  const Vec3* torque = nullptr;
  const double* inverse_mass = nullptr;
  const double* inverse_inertia = nullptr;
  std::size_t grains = 0;
};

// v += h f / m and w += h t / I for the grains [begin, end), on the calling thread (a thread's share
// inside a parallel region).
void kick_grain_range(const GrainColumns& g, double half_dt, std::size_t begin, std::size_t end);

struct DriftOutcome {
  double largest_squared_displacement = 0.0;  // m^2, from `reference` under the frame's minimum image
  bool finite = true;                         // every position, velocity and spin is finite
};

// A half kick, then x += dt v, in one pass; with a reference (positions at the last neighbor-list
// build, or null) it also finds how far the farthest grain has moved from it. With `shares`, threads
// take their shares of grains (and record their busy time there); without, the calling thread takes all.
DriftOutcome kick_and_drift_grains(const GrainColumns& g, double dt, const Vec3* reference, const PeriodicFrame& frame,
                                   GrainShares* shares);

}  // namespace pendular
