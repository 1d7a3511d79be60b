#include "engine/scenes/standard_bed.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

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
  const double height = solid_volume / (spec.placement_solid_fraction * spec.box_side * spec.box_side);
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

void sort_spatially(Particles& particles, double cell_size) {
  const std::size_t n = particles.size();
  if (n == 0) return;
  Vec3 lo = particles.position[0];
  for (const auto& x : particles.position) lo = lo.cwiseMin(x);
  std::vector<std::array<long, 3>> key(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) key[i][a] = static_cast<long>(std::floor((particles.position[i][a] - lo[a]) / cell_size));
  std::vector<Index> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) {
    return std::tie(key[a][2], key[a][1], key[a][0]) < std::tie(key[b][2], key[b][1], key[b][0]);
  });
  particles.permute(order);
}

}  // namespace pendular
