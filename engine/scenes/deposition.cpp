#include "engine/scenes/deposition.hpp"

#include <cmath>

#include "engine/observables.hpp"

namespace pendular {

double kinetic_energy_ratio(const Simulation& simulation) {
  const auto& particles = simulation.particles();
  if (particles.size() == 0) return 0.0;
  double diameter_sum = 0.0;
  for (const double r : particles.radius) diameter_sum += 2.0 * r;
  const double mean_diameter = diameter_sum / static_cast<double>(particles.size());
  const double weight = particles.total_mass() * simulation.settings().gravity.norm();
  // Translation (grains and lid) alone: with no twisting resistance a grain resting on one contact
  // can spin about that contact's normal indefinitely without moving the packing (seen with the spring
  // law: 11.7 rad/s about z on the floor, the ratio stuck at 1.34e-5 while every velocity decayed).
  const EnergyBudget energy = kinetic_energies(simulation);
  return (energy.translational + energy.walls) / (weight * mean_diameter);
}

SettleReport settle(Simulation& simulation, const SettleSettings& settings, const SettleProgress& progress,
                    double start) {
  SettleReport report;
  if (std::isnan(start)) start = simulation.time();
  const auto steps_per_check =
      static_cast<std::size_t>(std::max(1.0, std::round(settings.check_interval / simulation.settings().time_step)));
  const std::size_t first_step = simulation.step_count();
  while (simulation.time() - start < settings.max_time) {
    simulation.run(steps_per_check);
    report.kinetic_energy_ratio = kinetic_energy_ratio(simulation);
    if (progress) progress(simulation.time() - start, report.kinetic_energy_ratio);
    if (report.kinetic_energy_ratio < settings.kinetic_energy_ratio) {
      report.settled = true;
      break;
    }
  }
  report.time = simulation.time() - start;
  report.steps = simulation.step_count() - first_step;
  return report;
}

}  // namespace pendular
