#include "engine/observables.hpp"

namespace pendular {

namespace {
// Visits every touching grain pair with its overlap (> 0).
template <class Visit>
void for_each_touching_pair(const Simulation& simulation, Visit&& visit) {
  const auto& particles = simulation.particles();
  const auto& list = simulation.neighbors();
  for (std::size_t i = 0; i < particles.size(); ++i)
    for (Index p = list.first[i]; p < list.first[i + 1]; ++p) {
      const Index j = list.partner[p];
      const double gap = list.frame().wrap(particles.position[j] - particles.position[i]).norm() - particles.radius[i] -
                         particles.radius[j];
      if (gap < 0.0) visit(static_cast<Index>(i), j, -gap);
    }
}
}  // namespace

EnergyBudget kinetic_energies(const Simulation& simulation) {
  const auto& particles = simulation.particles();
  EnergyBudget e;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    e.translational += 0.5 * particles.mass[i] * particles.velocity[i].squaredNorm();
    e.rotational += 0.5 * particles.inertia[i] * particles.spin[i].squaredNorm();
  }
  for (const auto& wall : simulation.walls())
    if (wall.drive == WallDrive::force_controlled)
      e.walls += 0.5 * wall.mass * wall.normal_velocity * wall.normal_velocity;
  return e;
}

EnergyBudget energy_budget(const Simulation& simulation) {
  const auto& particles = simulation.particles();
  EnergyBudget e = kinetic_energies(simulation);
  const Vec3 g = simulation.settings().gravity;
  for (std::size_t i = 0; i < particles.size(); ++i)
    e.gravitational -= particles.mass[i] * g.dot(particles.position[i]);
  const auto& table = simulation.interactions();
  for_each_touching_pair(simulation, [&](Index i, Index j, double overlap) {
    const double k = table.between(particles.material[i], particles.material[j]).normal_stiffness;
    e.elastic += 0.5 * k * overlap * overlap;
  });
  for (const auto& wall : simulation.walls())
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const double overlap = particles.radius[i] - wall_proximity(wall, particles.position[i]).distance;
      if (overlap > 0.0) e.elastic += 0.5 * wall.law.normal_stiffness * overlap * overlap;
    }
  return e;
}

double contacts_per_particle(const Simulation& simulation) {
  std::size_t contacts = 0;
  for_each_touching_pair(simulation, [&](Index, Index, double) { ++contacts; });
  const auto n = simulation.particles().size();
  return n == 0 ? 0.0 : 2.0 * static_cast<double>(contacts) / static_cast<double>(n);
}

BondCounts bond_counts(const Simulation& simulation) {
  BondCounts counts;
  const LiquidBridges* bonds = simulation.liquid();
  if (!bonds) return counts;
  const auto& particles = simulation.particles();
  const auto& list = simulation.neighbors();
  const auto normal_force = simulation.pair_normal_force();
  for (std::size_t p = 0; p < list.pair_count(); ++p) {
    if (!(bonds->volume[p] > 0.0)) continue;
    const Index i = list.owner[p], j = list.partner[p];
    const double gap = list.frame().wrap(particles.position[j] - particles.position[i]).norm() - particles.radius[i] -
                       particles.radius[j];
    if (gap > 0.0)
      ++counts.gap_bonds;
    else if (normal_force[p] > 0.0)
      ++counts.compressive_contacts;
    else
      ++counts.tensile_contacts;
  }
  const double per_grain = particles.size() ? 2.0 / static_cast<double>(particles.size()) : 0.0;
  counts.z_contact_compressive = per_grain * static_cast<double>(counts.compressive_contacts);
  counts.z_contact_tensile = per_grain * static_cast<double>(counts.tensile_contacts);
  counts.z_gap = per_grain * static_cast<double>(counts.gap_bonds);
  return counts;
}

std::vector<PairState> touching_or_bonded_pairs(const Simulation& simulation) {
  const auto& p = simulation.particles();
  const auto& list = simulation.neighbors();
  const LiquidBridges* bonds = simulation.liquid();
  std::vector<PairState> out;
  for (std::size_t q = 0; q < list.pair_count(); ++q) {
    const Index i = list.owner[q], j = list.partner[q];
    const double gap = list.frame().wrap(p.position[j] - p.position[i]).norm() - p.radius[i] - p.radius[j];
    const double volume = bonds ? bonds->volume[q] : 0.0;
    if (gap >= 0.0 && volume <= 0.0) continue;  // neither touching nor bonded
    out.push_back({i, j, gap, volume, simulation.pair_normal_force()[q], simulation.pair_force(q)});
  }
  return out;
}

}  // namespace pendular
