#pragma once
// The grain-wall contact model (engine/contact/model.hpp) over one plane wall's candidate grains in one loop that the
// compiler vectorizes (candidates in SIMD lanes, touching and the Coulomb cap as masks), for the same reason
// and under the same flags as the pair kernel (engine/pair_kernel.hpp): the vector body and its scalar
// remainder give the same bits, so results do not depend on the threads. Cylinders keep the scalar
// closest-point rule (engine/walls.cpp), which branches by region.
#include <cstddef>
#include <span>
#include <utility>

#include "engine/contact/model.hpp"
#include "engine/pair_kernel.hpp"
#include "engine/particles.hpp"
#include "engine/types.hpp"
#include "engine/walls.hpp"

namespace pendular {

struct PlaneWallInput {
  const Index* candidates = nullptr;  // grains near the wall, each at most once, in grain order
  std::size_t count = 0;
  const Vec3* position = nullptr;
  const Vec3* velocity = nullptr;
  const Vec3* spin = nullptr;
  const double* radius = nullptr;
  const double* mass = nullptr;
  Vec3 point = Vec3::Zero();          // on the plane
  Vec3 normal = Vec3::UnitZ();        // unit, towards the grains
  Vec3 wall_velocity = Vec3::Zero();  // m/s
  Vec3 reference = Vec3::Zero();      // the point the wall's torque is taken about
  ContactLaw law;
  double time_step = 0;  // s (the viscous law's gamma_t)
  // Spring law: each candidate's history before and after, and the time it advances by (PairKernelInput).
  const TangentialHistory* history_before = nullptr;
  TangentialHistory* history_after = nullptr;
  double advance = 0;
};

// The input for a plane wall as it stands (point, normal, velocity now, reference point, law) over the
// given candidates among these grains, at time step dt, without history (the caller sets it).
PlaneWallInput plane_wall_input(const Wall& wall, std::span<const Index> candidates, const Particles& grains,
                                double time_step);

// Adds each touching candidate's contact force and torque to `force` and `torque` (per grain), writes what
// each candidate exerts on the wall (force and torque about the reference, zero where it does not touch) to
// `on_wall_force` / `on_wall_torque` (per candidate), and returns the largest overlap over radius (0 when
// none touches). Threads share the candidates when `parallel`.
double plane_wall_contacts(const PlaneWallInput& in, Vec3* force, Vec3* torque, Vec3* on_wall_force,
                           Vec3* on_wall_torque, bool parallel);

// The same for the candidates [begin, end) only, on the calling thread (a thread's share inside a
// parallel region: WallContacts takes every wall in one).
double plane_wall_contacts(const PlaneWallInput& in, Vec3* force, Vec3* torque, Vec3* on_wall_force,
                           Vec3* on_wall_torque, std::size_t begin, std::size_t end);

// The candidates [begin, end) that lie in the grains [first_grain, last_grain) (candidates are in grain order).
std::pair<std::size_t, std::size_t> candidates_among(std::span<const Index> candidates, std::size_t first_grain,
                                                     std::size_t last_grain);

}  // namespace pendular
