#include "engine/scenes/shear_cell.hpp"

#include <optional>

#include <sstream>

#include <numeric>

#include <deque>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/observables.hpp"
#include "engine/scenes/placement.hpp"

namespace pendular {

double ShearCellGeometry::area() const { return std::numbers::pi * 0.25 * diameter * diameter; }

namespace {

// Walls in a fixed order: floor, lower ring, upper ring, lid.
enum WallIndex : std::size_t { floor_wall = 0, lower_ring = 1, upper_ring = 2, lid_wall = 3 };

// ring_top: where the upper ring ends; the cell's own (lower + upper ring height) unless given.
std::vector<Wall> cell_walls(const PreparationSpec& spec, double lid_height, double lid_mass, double load,
                             double ring_top = 0.0) {
  const ShearCellGeometry& g = spec.geometry;
  if (!(ring_top > 0.0)) ring_top = g.lower_height + g.upper_ring_height;
  ContactLawParameters wall_law = spec.material.grain_law;
  wall_law.friction = spec.material.wall_friction;
  const double radius = 0.5 * g.diameter;
  std::vector<Wall> walls{
      Wall::make_plane(Vec3::Zero(), Vec3::UnitZ(), wall_law),
      Wall::make_cylinder(Vec3::Zero(), radius, 0.0, g.lower_height, wall_law),
      Wall::make_cylinder(Vec3::Zero(), radius, g.lower_height, ring_top, wall_law),
      Wall::make_plane(Vec3(0, 0, lid_height), -Vec3::UnitZ(), wall_law),
  };
  walls[lower_ring].seam_partner = upper_ring;  // one smooth bore until the ring is offset
  walls[upper_ring].seam_partner = lower_ring;
  Wall& lid = walls[lid_wall];
  lid.drive = WallDrive::force_controlled;  // Newtonian lid: its mass under the load and the grains' reaction
  // Not driven sideways (the experiment pulls the upper ring alone): it rides on the grains, free in x
  // and y with its mass and the wall friction, as a rigid lid resting on the sample would.
  lid.free_across = true;
  lid.mass = lid_mass;
  lid.applied_load = load;
  return walls;
}

double top_of_grains(const Particles& p) {
  double top = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.position[i].z() + p.radius[i]);
  return top;
}

double solids_volume(const Particles& p) {
  double v = 0.0;
  for (const double r : p.radius) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return v;
}

double lid_height_of(const Simulation& sim) { return sim.walls()[lid_wall].plane.point.z(); }

}  // namespace

std::size_t sample_grain_count(const PreparationSpec& spec) {
  if (spec.grains > 0) return spec.grains;
  const ShearCellGeometry& g = spec.geometry;
  return static_cast<std::size_t>(
      std::llround(spec.target_solid_fraction * g.area() * (g.lower_height + g.upper_sample_height) /
                   spec.material.sizes.mean_grain_volume()));
}

PlacedGrains place_grains(const PreparationSpec& spec) {
  const ShearCellGeometry& g = spec.geometry;
  const std::size_t grains = sample_grain_count(spec);
  const auto diameters = draw_diameters(spec.material.sizes, grains, spec.seed);
  std::vector<double> radii(diameters.size());
  std::transform(diameters.begin(), diameters.end(), radii.begin(), [](double d) { return 0.5 * d; });
  PlacedGrains out;
  std::vector<Vec3> centers;
  PlacementRegion region;
  region.cylinder_radius = 0.5 * g.diameter;
  if (spec.placement != PlacementMethod::lattice) {
    // Loosely, in the cylinder above the floor, tall enough to hold the grains at placement_solid_fraction.
    const double placed = static_cast<double>(grains) * spec.material.sizes.mean_grain_volume();
    out.top = placed / (spec.placement_solid_fraction * g.area());
    region.box = {Vec3(-0.5 * g.diameter, -0.5 * g.diameter, 0.0), Vec3(0.5 * g.diameter, 0.5 * g.diameter, out.top)};
    try {
      centers = place_without_overlap(radii, region, spec.seed + 1);
    } catch (const NoFreeSpot&) {
      if (spec.placement == PlacementMethod::random) throw;
    }
  }
  if (centers.empty() && grains > 0) {  // asked for, or the random fill stopped short of its density
    region.box = {Vec3(-0.5 * g.diameter, -0.5 * g.diameter, 0.0), Vec3(0.5 * g.diameter, 0.5 * g.diameter, 0.0)};
    centers = place_on_lattice(radii, region, spec.seed + 1);
    out.used = PlacementMethod::lattice;
    out.top = 0.0;
    for (std::size_t i = 0; i < grains; ++i) out.top = std::max(out.top, centers[i].z() + radii[i]);
  }
  out.particles.reserve(grains);
  for (std::size_t i = 0; i < grains; ++i) out.particles.add(centers[i], radii[i], spec.material.density);
  return out;
}

PreparedSample prepare_sample(const PreparationSpec& spec, const PhaseProgress& progress) {
  PreparationHooks hooks;
  hooks.progress = progress;
  return prepare_sample(spec, hooks, nullptr);
}

PreparedSample prepare_sample(const PreparationSpec& spec, const PreparationHooks& hooks,
                              const PreparationProgress* resume, const DepositedBed* bed) {
  const ShearCellGeometry& g = spec.geometry;
  if (!(g.diameter > 0 && g.lower_height > 0 && g.upper_sample_height > 0 &&
        g.upper_ring_height > g.upper_sample_height))
    throw std::invalid_argument("shear cell: bad geometry");
  if (resume && resume->phase != 1 && resume->phase != 2)
    throw std::invalid_argument("prepare_sample: bad checkpoint phase");
  const double area = g.area();
  SimulationSettings settings;
  settings.time_step = spec.time_step;
  settings.skin = spec.skin_fraction * spec.material.sizes.number_mean_diameter();
  settings.background_damping = spec.deposition_drag;
  ContactLawParameters law = spec.material.grain_law;
  PreparedSample out;

  // At a check that does not end its phase: a checkpoint when due, and a stop when asked.
  auto at_check = [&](const Simulation& sim, int phase) {
    const bool stop = hooks.stop_requested && hooks.stop_requested();
    if (!hooks.checkpoint || !(stop || (hooks.checkpoint_due && hooks.checkpoint_due()))) {
      if (stop) throw PreparationInterrupted("preparation interrupted (no checkpoint kept)");
      return;
    }
    PreparationProgress p;
    p.phase = phase;
    p.simulation = sim.capture();
    p.deposition_time = out.deposition_time;
    p.attribution = out.attribution;
    hooks.checkpoint(p);
    if (stop)
      throw PreparationInterrupted(phase == 1 ? "preparation interrupted during deposition"
                                              : "preparation interrupted during consolidation");
  };

  std::optional<Simulation> sim;
  double grain_mass = 0, lid_mass = 0, solids = 0;
  if (!resume || resume->phase == 1) {
    Particles deposited;
    if (bed && !resume) {
      deposited = bed->particles;
      out.deposition_time = bed->deposition_time;
      grain_mass = deposited.total_mass();
      lid_mass = spec.lid_mass > 0 ? spec.lid_mass : 0.1 * grain_mass;
    } else {
      std::optional<Simulation> deposit;
      if (resume) {
        deposit.emplace(resume->simulation, InteractionTable::uniform(law));
        grain_mass = deposit->particles().total_mass();
        lid_mass = spec.lid_mass > 0 ? spec.lid_mass : 0.1 * grain_mass;
      } else {
        // 1. Placement without overlap above the floor, at random or on the lattice (place_grains).
        PlacedGrains placed = place_grains(spec);
        Particles particles = std::move(placed.particles);
        sort_spatially(particles, spatial_sort_cell(particles));  // neighbors in space near in memory
        grain_mass = particles.total_mass();
        lid_mass = spec.lid_mass > 0 ? spec.lid_mass : 0.1 * grain_mass;
        // 2. Dry deposition under gravity until the kinetic energy is negligible; the lid waits far above.
        // The loose placement can stand higher than the rings (the paper's cell: 43 mm of grains at
        // 0.35 against 40 mm of rings), so while the grains fall the upper ring and the lid reach the
        // placement's top (placed spheres lie inside it).
        const double deposition_top = std::max(g.lower_height + g.upper_ring_height, placed.top);
        deposit.emplace(std::move(particles), InteractionTable::uniform(law),
                        cell_walls(spec, deposition_top, lid_mass, 0.0, deposition_top), settings);
        deposit->walls()[lid_wall].drive = WallDrive::fixed;
      }
      const SettleReport settled = settle(
          *deposit, spec.deposition,
          [&](double t, double ratio) {
            if (hooks.progress) hooks.progress("deposition", t, ratio);
            if (ratio >= spec.deposition.kinetic_energy_ratio) at_check(*deposit, 1);  // not the check that ends it
          },
          0.0);
      out.deposition_time = settled.time;
      deposited = deposit->particles();
      for (auto& v : deposited.velocity) v.setZero();
      for (auto& w : deposited.spin) w.setZero();
      if (hooks.deposited) hooks.deposited(DepositedBed{deposited, out.deposition_time});
    }
    // Again on the bed at rest (the fall mixes the placement's order); a bed from the cache included.
    sort_spatially(deposited, spatial_sort_cell(deposited));

    // 3. Bonds for the case's water content on the deposited packing.
    settings.background_damping = 0.0;
    out.water_volume = water_volume_for_content(spec.water_content, grain_mass, spec.material.liquid.density);

    // 4. Frictionless consolidation under the lid until phi reaches the target, then friction on.
    law.friction = 0.0;
    const double top = top_of_grains(deposited);
    if (top > g.lower_height + g.upper_ring_height)
      throw std::invalid_argument("shear cell: the deposited grains stand " + std::to_string(top * 1e3) +
                                  " mm high, above the upper ring's top at " +
                                  std::to_string((g.lower_height + g.upper_ring_height) * 1e3) +
                                  " mm; make geometry.upper_ring_height larger");
    SimulationSettings consolidating = settings;
    consolidating.overlap_bound = spec.consolidation_overlap_bound;
    sim.emplace(std::move(deposited), InteractionTable::uniform(law),
                cell_walls(spec, top, lid_mass, spec.consolidation_stress * area),
                consolidating);  // lid resting on the top grain
    if (out.water_volume > 0.0)
      out.attribution = sim->wet(out.water_volume, spec.material.liquid, Redistribution::global);
  } else {
    law.friction = 0.0;
    sim.emplace(resume->simulation, InteractionTable::uniform(law));
    out.deposition_time = resume->deposition_time;
    out.attribution = resume->attribution;
    grain_mass = sim->particles().total_mass();
    // The checkpoint's liquid holds V_w as it was computed; summing the masses again in the grains'
    // sorted order could differ in the last bit.
    out.water_volume = sim->is_wet()
                           ? sim->liquid()->water_volume
                           : water_volume_for_content(spec.water_content, grain_mass, spec.material.liquid.density);
  }
  solids = solids_volume(sim->particles());
  const auto steps_per_check = static_cast<std::size_t>(std::max(1.0, std::round(1e-4 / spec.time_step)));
  double phi = 0.0;
  while (sim->time() < spec.max_consolidation_time) {
    sim->run(steps_per_check);
    phi = solids / (area * lid_height_of(*sim));
    if (hooks.progress) hooks.progress("consolidation", sim->time(), phi);
    if (phi >= spec.target_solid_fraction) {
      out.reached_target = true;
      break;
    }
    if (sim->time() < spec.max_consolidation_time) at_check(*sim, 2);  // not the check that ends it
  }
  out.consolidation_time = sim->time();
  sim->settings_mut().overlap_bound = settings.overlap_bound;
  sim->set_grain_friction(spec.material.grain_law.friction);
  out.solid_fraction = phi;
  out.lid_height = lid_height_of(*sim);
  out.coordination = sim->is_wet() ? bond_counts(*sim).z() : 0.0;
  out.bonds = sim->bond_records();
  out.particles = sim->particles();
  // Stored samples keep positions, radii and liquid only, so the sample handed on is that: at rest,
  // whether it comes from this call or from its file.
  for (auto& v : out.particles.velocity) v.setZero();
  for (auto& w : out.particles.spin) w.setZero();
  for (auto& f : out.particles.force) f.setZero();
  for (auto& t : out.particles.torque) t.setZero();
  return out;
}

std::array<double, 6> contact_stress(const Simulation& simulation, double z0, double half_height, double radius) {
  std::array<double, 6> s{};
  const auto& p = simulation.particles();
  const auto& list = simulation.neighbors();
  for (std::size_t q = 0; q < list.pair_count(); ++q) {
    const Vec3 f_first = simulation.pair_force(q);
    if (f_first.squaredNorm() == 0.0) continue;
    const Index i = list.owner[q], j = list.partner[q];
    const Vec3 branch = list.frame().wrap(p.position[j] - p.position[i]);
    const Vec3 middle = p.position[i] + 0.5 * branch;
    if (std::abs(middle.z() - z0) > half_height || middle.head<2>().norm() > radius) continue;
    const Vec3 f = -f_first;  // force on j, from i
    s[0] += f.x() * branch.x();
    s[1] += f.y() * branch.y();
    s[2] += f.z() * branch.z();
    s[3] += 0.5 * (f.x() * branch.y() + f.y() * branch.x());
    s[4] += 0.5 * (f.x() * branch.z() + f.z() * branch.x());
    s[5] += 0.5 * (f.y() * branch.z() + f.z() * branch.y());
  }
  const double volume = std::numbers::pi * radius * radius * 2.0 * half_height;
  for (auto& c : s) c /= volume;
  return s;
}

ShearSummary run_shear(const PreparedSample& sample, const PreparationSpec& preparation, const ShearSpec& spec,
                       const ShearHooks& hooks, const ShearProgress* resume) {
  const ShearCellGeometry& g = preparation.geometry;
  const double area = g.area();
  const double load = spec.confining_stress * area;
  const double lid_mass = preparation.lid_mass > 0 ? preparation.lid_mass : 0.1 * sample.particles.total_mass();
  SimulationSettings settings;
  settings.time_step = spec.time_step;
  settings.skin = preparation.skin_fraction * preparation.material.sizes.number_mean_diameter();
  const InteractionTable interactions = InteractionTable::uniform(preparation.material.grain_law);
  // The rest phase finishes the arrest of the lid that consolidation began (it stops while the lid
  // still sinks), so from the first force evaluation on (here, and when the liquid is restored) it
  // allows the overlaps consolidation allows; the shear then has ShearSpec::overlap_bound.
  SimulationSettings resting = settings;
  resting.overlap_bound = std::max(settings.overlap_bound, preparation.consolidation_overlap_bound);
  Simulation sim = resume ? Simulation(resume->simulation, interactions)
                          : Simulation(sample.particles, interactions,
                                       cell_walls(preparation, sample.lid_height, lid_mass, load), resting);
  ShearSummary summary = resume ? resume->summary : ShearSummary{};
  if (sample.water_volume > 0.0 && !resume) {
    sim.restore_liquid(sample.water_volume, preparation.material.liquid, spec.method, sample.bonds);
    if (spec.bond_removal_fraction > 0.0)
      summary.bonds_removed = sim.remove_bonds_at_random(spec.bond_removal_fraction, spec.seed);
  }
  const double gravity = sim.settings().gravity.norm();
  struct WallStresses {
    double sigma, plane, lid, ring;
  };
  // sigma = (N + W_above) / S as the experiments define it; the plane's load from the floor and the
  // lower ring's vertical reactions less the weight below; what the grains push the lid up with.
  auto wall_stresses = [&] {
    double weight_above = 0.0, weight_below = 0.0;
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      (p.position[i].z() > g.lower_height ? weight_above : weight_below) += p.mass[i] * gravity;
    const auto& w = sim.walls();
    return WallStresses{
        (load + weight_above) / area,
        (-w[floor_wall].force_from_grains.z() - w[lower_ring].force_from_grains.z() - weight_below) / area,
        w[lid_wall].force_from_grains.z() / area, -w[upper_ring].force_from_grains.z() / area};
  };
  if (!resume) {
    // The sample was consolidated under consolidation_stress: move the lid's load to the case's over
    // the first half of relax_time, so a light lid does not hammer the grains with a sudden step in load.
    const auto relax_steps = static_cast<std::size_t>(std::llround(spec.relax_time / spec.time_step));
    const double start_load = preparation.consolidation_stress * area;
    for (std::size_t s = 0; s < relax_steps; ++s) {
      const double ramp = std::min(1.0, 2.0 * static_cast<double>(s + 1) / static_cast<double>(relax_steps));
      sim.walls()[lid_wall].applied_load = start_load + ramp * (load - start_load);
      sim.step();
    }
    // Then on, in windows of 1 ms (at least one, whose means are the rest state), until at rest under
    // the load (see ShearSpec::max_relax_time).
    const auto window = static_cast<std::size_t>(std::max(1.0, std::round(1e-3 / spec.time_step)));
    const double load_stress = load / area;
    double relaxed = static_cast<double>(relax_steps) * spec.time_step;
    // The lid's mean speed over the window, from its height: the light lid rings, so its velocity at
    // one instant says little.
    auto at_rest = [&](double sinking_speed) {
      return std::abs(summary.rest_lid_stress - load_stress) <= 0.02 * load_stress &&
             std::abs(sinking_speed) <= 0.25 * spec.velocity;
    };
    int quiet_windows = 0;  // in a row: one window can catch the lid passing through the load
    // Upward, of every grain, kg m/s: the plane's load is read from the floor and the lower ring, so the
    // grains below the plane settle into it too.
    auto upward_momentum = [&] {
      const auto& p = sim.particles();
      double sum = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i) sum += p.mass[i] * p.velocity[i].z();
      return sum;
    };
    do {
      WallStresses sum{0, 0, 0, 0};
      const double lid_before = lid_height_of(sim);
      const double momentum_before = upward_momentum();
      for (std::size_t s = 0; s < window; ++s) {
        sim.step();
        const WallStresses now = wall_stresses();
        sum.sigma += now.sigma, sum.plane += now.plane, sum.lid += now.lid, sum.ring += now.ring;
      }
      relaxed += static_cast<double>(window) * spec.time_step;
      summary.rest_sigma = sum.sigma / static_cast<double>(window);
      summary.rest_plane_stress = sum.plane / static_cast<double>(window);
      summary.rest_lid_stress = sum.lid / static_cast<double>(window);
      summary.rest_ring_stress = sum.ring / static_cast<double>(window);
      summary.rest_momentum_rate_stress =
          (upward_momentum() - momentum_before) / (static_cast<double>(window) * spec.time_step) / area;
      quiet_windows = at_rest((lid_height_of(sim) - lid_before) / (static_cast<double>(window) * spec.time_step))
                          ? quiet_windows + 1
                          : 0;
      summary.came_to_rest = quiet_windows >= 2;
    } while (!summary.came_to_rest && relaxed < spec.max_relax_time);
    summary.relaxation_time = relaxed;
    sim.settings_mut().overlap_bound = spec.overlap_bound;
  }

  const double mean_diameter = preparation.material.sizes.volume_mean_diameter();
  summary.inertial_number = spec.velocity / (10.0 * mean_diameter) * mean_diameter *
                            std::sqrt(preparation.material.density / spec.confining_stress);
  const double half_height =
      spec.control_volume_half_height > 0 ? spec.control_volume_half_height : 2.0 * mean_diameter;
  const double volume = solids_volume(sim.particles());
  auto& walls = sim.walls();
  walls[upper_ring].drive = WallDrive::velocity;
  walls[upper_ring].velocity = Vec3(spec.velocity, 0, 0);
  const Vec3 ring_start = resume ? resume->ring_start : walls[upper_ring].displacement;
  const double start_time = resume ? resume->start_time : sim.time();
  std::size_t next_snapshot = resume ? resume->next_snapshot : 0;
  std::vector<double> snapshots = spec.snapshot_distances;
  std::sort(snapshots.begin(), snapshots.end());
  double next_record = resume ? resume->next_record : 0.0;
  const std::size_t first_step = resume ? resume->first_step : sim.step_count();
  // The lid-load check's window continues across a resume, so a resumed case stops where it would have.
  std::deque<double> lid_window;
  if (resume) lid_window.assign(resume->recent_lid_stress.begin(), resume->recent_lid_stress.end());
  auto progress_state = [&] {
    ShearProgress state;
    state.simulation = sim.capture();
    state.next_record = next_record;
    state.next_snapshot = next_snapshot;
    state.ring_start = ring_start;
    state.start_time = start_time;
    state.first_step = first_step;
    state.summary = summary;
    state.recent_lid_stress.assign(lid_window.begin(), lid_window.end());
    return state;
  };
  auto check_lid_load = [&](const ShearRecord& r) {
    lid_window.push_back(r.lid_stress);
    if (lid_window.size() > spec.lid_check_records) lid_window.pop_front();
    if (lid_window.size() < spec.lid_check_records) return;
    const double mean =
        std::accumulate(lid_window.begin(), lid_window.end(), 0.0) / static_cast<double>(lid_window.size());
    if (std::abs(mean - spec.confining_stress) <= spec.lid_stress_margin * spec.confining_stress) return;
    std::ostringstream what;
    what << "step " << sim.step_count() << ": the lid lost the confining stress: the grains push it with " << mean
         << " Pa on average over the last " << lid_window.size() << " records (to a shear distance of "
         << r.shear_distance * 1e3 << " mm) under a load of " << spec.confining_stress << " Pa, beyond the "
         << spec.lid_stress_margin * 100 << " % margin; likely cause: a shear too fast for the load (inertial number "
         << summary.inertial_number << "), grains escaping the cell, or a lid too light to follow the sample";
    throw SimulationFault(sim.step_count(), {}, what.str());
  };
  for (;;) {
    const double shear_distance = (walls[upper_ring].displacement - ring_start).x();
    if (shear_distance >= next_record - 1e-12 || shear_distance >= spec.distance) {
      ShearRecord r;
      r.time = sim.time() - start_time;
      r.shear_distance = shear_distance;
      r.tau = -walls[upper_ring].force_from_grains.x() / area;  // the pull on the upper part, T / S
      const WallStresses stresses = wall_stresses();
      r.sigma = stresses.sigma;
      r.plane_stress = stresses.plane;
      r.lid_stress = stresses.lid;
      r.lid_height = lid_height_of(sim);
      r.solid_fraction = volume / (area * r.lid_height);
      r.kinetic_energy = kinetic_energies(sim).kinetic();
      const BondCounts counts = bond_counts(sim);
      r.z_contact_compressive = counts.z_contact_compressive;
      r.z_contact_tensile = counts.z_contact_tensile;
      r.z_gap = counts.z_gap;
      r.gap_bond_fraction = counts.gap_fraction();
      r.contact_stress = contact_stress(sim, g.lower_height, half_height, 0.5 * g.diameter - mean_diameter);
      check_lid_load(r);
      if (hooks.record) hooks.record(r);
      if (hooks.progress) hooks.progress(shear_distance, r.tau);
      ++summary.records;
      next_record += spec.record_interval;
    }
    while (next_snapshot < snapshots.size() && shear_distance >= snapshots[next_snapshot]) {
      if (hooks.snapshot) hooks.snapshot(sim, shear_distance);
      ++next_snapshot;
    }
    if (shear_distance >= spec.distance) break;
    const bool stop = hooks.stop_requested && hooks.stop_requested();
    if (hooks.checkpoint && (stop || (hooks.checkpoint_due && hooks.checkpoint_due())))
      hooks.checkpoint(progress_state());
    if (stop)
      throw ShearInterrupted("interrupted at a shear distance of " + std::to_string(shear_distance * 1e3) + " mm");
    sim.step();
  }
  summary.steps = sim.step_count() - first_step;
  return summary;
}

std::vector<AttributionReport> attribute_on_dry_sample(const Particles& dry, const ContactLawParameters& grain_law,
                                                       const LiquidProperties& liquid, double skin,
                                                       const std::vector<double>& water_contents) {
  SimulationSettings settings;
  settings.skin = skin;
  std::vector<AttributionReport> reports;
  for (const double w : water_contents) {
    Simulation sim(dry, InteractionTable::uniform(grain_law), {}, settings);
    const double water = water_volume_for_content(w, sim.particles().total_mass(), liquid.density);
    reports.push_back(sim.wet(water, liquid, Redistribution::global));
  }
  return reports;
}

}  // namespace pendular
