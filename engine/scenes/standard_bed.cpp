#include "engine/scenes/standard_bed.hpp"

#include <algorithm>

#include "engine/scenes/placement.hpp"

namespace pendular {

Scene make_standard_bed(const StandardBedSpec& spec, bool place_grains) {
  Scene scene;
  scene.interactions = InteractionTable::uniform(spec.law);
  const double side = spec.box_side;
  scene.walls = {
      Wall::make_plane(Vec3::Zero(), Vec3::UnitZ(), spec.law),
      Wall::make_plane(Vec3::Zero(), Vec3::UnitX(), spec.law),
      Wall::make_plane(Vec3(side, 0, 0), -Vec3::UnitX(), spec.law),
      Wall::make_plane(Vec3::Zero(), Vec3::UnitY(), spec.law),
      Wall::make_plane(Vec3(0, side, 0), -Vec3::UnitY(), spec.law),
  };
  scene.settings.time_step = spec.time_step;
  scene.settings.skin = spec.skin_fraction * spec.mix.number_mean_diameter();
  if (!place_grains) return scene;
  const auto diameters = draw_diameters(spec.mix, spec.particles, spec.seed);
  std::vector<double> radii(diameters.size());
  std::transform(diameters.begin(), diameters.end(), radii.begin(), [](double d) { return 0.5 * d; });

  const double solid_volume = static_cast<double>(spec.particles) * spec.mix.mean_grain_volume();
  // At least two of the largest grains high: a few hundred grains spread over the box at the
  // placement's solid fraction would make a layer thinner than one grain, with no room to place them.
  const double largest = *std::max_element(diameters.begin(), diameters.end());
  const double height =
      std::max(solid_volume / (spec.placement_solid_fraction * spec.box_side * spec.box_side), 2.0 * largest);
  PlacementRegion region;
  region.box = {Vec3::Zero(), Vec3(spec.box_side, spec.box_side, height)};
  const auto centers = place_without_overlap(radii, region, spec.seed + 1);

  scene.particles.reserve(radii.size());
  for (std::size_t i = 0; i < radii.size(); ++i) scene.particles.add(centers[i], radii[i], spec.density);
  return scene;
}

SettleReport settle_standard_bed(Scene& scene, const StandardBedSpec& spec, const SettleProgress& progress) {
  SimulationSettings settling = scene.settings;
  settling.background_damping = spec.settle_drag;
  Simulation simulation(std::move(scene.particles), scene.interactions, scene.walls, settling);
  simulation.set_time_step(spec.settle_time_step_fraction * simulation.time_step_guide());
  const SettleReport report = settle(simulation, spec.settle, progress);
  scene.particles = simulation.particles();
  for (auto& v : scene.particles.velocity) v.setZero();  // the drag-free timed phase starts from rest
  for (auto& w : scene.particles.spin) w.setZero();
  return report;
}

}  // namespace pendular
