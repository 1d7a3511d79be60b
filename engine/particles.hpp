#pragma once
// Particle store: structure of arrays, one vector per quantity, indexed by particle.
#include <span>
#include <vector>

#include "engine/types.hpp"

namespace pendular {

struct Particles {
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> spin;  // angular velocity, rad/s
  std::vector<Vec3> force;
  std::vector<Vec3> torque;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inertia;                        // moment of inertia of a solid sphere, 2/5 m R^2
  std::vector<double> inverse_mass, inverse_inertia;  // kept with them: the kicks multiply, not divide
  std::vector<int> material;
  std::vector<double> free_liquid;  // m^3 of liquid carried by the grain outside any bond
  std::vector<Vec3> applied_force;  // N, external load on the grain (zero unless a protocol sets one)

  std::size_t size() const { return position.size(); }
  void reserve(std::size_t count);
  // Adds a grain at rest; returns its index.
  Index add(const Vec3& at, double grain_radius, double density, int material_index = 0);
  // Reorders every per-particle array: entry n of the result is old entry old_index_of_new[n].
  void permute(std::span<const Index> old_index_of_new);
  double total_mass() const;
};

// Reorders grains along cells of the given size (the longest extent first, the shortest last; z, y, x
// on ties), so that neighbors in space are
// near in memory (the pair kernel's gathers then hit nearby cache lines). Only for grains that are
// not simulating: nothing else may hold grain indices.
void sort_spatially(Particles& particles, double cell_size);

// The sort's cell for these grains: two largest diameters (the bench bed and the lab use it).
double spatial_sort_cell(const Particles& particles);

}  // namespace pendular
