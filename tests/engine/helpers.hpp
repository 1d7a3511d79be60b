#pragma once
// Small scenes shared by the engine tests.
#include <numbers>

#include "engine/scenes/placement.hpp"
#include "engine/scenes/size_distribution.hpp"
#include "engine/simulation.hpp"

namespace pendular::testing {

inline constexpr double glass_density = 2500.0;

inline double sphere_mass(double radius, double density = glass_density) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

// Two equal spheres on the x axis, closing at `closing_speed`, no gravity, no walls.
inline Simulation head_on_pair(double radius, double closing_speed, const ContactLawParameters& law, double dt) {
  Particles particles;
  particles.add(Vec3(0, 0, 0), radius, glass_density);
  particles.add(Vec3(2.0 * radius + 1e-5, 0, 0), radius, glass_density);
  particles.velocity[0] = Vec3(0.5 * closing_speed, 0, 0);
  particles.velocity[1] = Vec3(-0.5 * closing_speed, 0, 0);
  SimulationSettings settings;
  settings.time_step = dt;
  settings.gravity = Vec3::Zero();
  settings.skin = 0.1 * radius;
  return Simulation(std::move(particles), InteractionTable::uniform(law), {}, settings);
}

// Polydisperse grains (1, 1.5, 2 mm at 20/30/50 % by volume) placed at random without overlap in a
// box [0, side]^2 x [0, height], at rest.
inline Particles random_grains(std::size_t count, double side, double height, std::uint64_t seed) {
  SizeDistribution mix{{{1.0e-3, 0.2}, {1.5e-3, 0.3}, {2.0e-3, 0.5}}, FractionBasis::volume};
  const auto diameters = draw_diameters(mix, count, seed);
  std::vector<double> radii;
  for (double d : diameters) radii.push_back(0.5 * d);
  PlacementRegion region;
  region.box = {Vec3::Zero(), Vec3(side, side, height)};
  const auto centers = place_without_overlap(radii, region, seed + 7);
  Particles particles;
  for (std::size_t i = 0; i < count; ++i) particles.add(centers[i], radii[i], glass_density);
  return particles;
}

// A bed periodic in x and y over [0, side]^2 with a floor at z = 0.
inline SimulationSettings periodic_settings(double side, double dt) {
  SimulationSettings settings;
  settings.time_step = dt;
  settings.skin = 1e-4;
  settings.periodic = {true, true};
  settings.periodic_box = {Vec3::Zero(), Vec3(side, side, 0)};
  return settings;
}

}  // namespace pendular::testing
