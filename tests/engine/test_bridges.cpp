#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <vector>

#include "engine/observables.hpp"
#include "engine/scenes/deposition.hpp"
#include "helpers.hpp"

using namespace pendular;
using namespace pendular::testing;

namespace {
const ContactLawParameters glass{1e3, 0.3, 0.4};

// Two 1 mm-radius spheres just touching along x, no gravity, holding one bridge of 1e-11 m^3.
Simulation bonded_pair(Redistribution method, double skin) {
  Particles particles;
  particles.add(Vec3(0, 0, 0), 1e-3, glass_density);
  particles.add(Vec3(2e-3 - 1e-7, 0, 0), 1e-3, glass_density);
  SimulationSettings settings;
  settings.time_step = 1e-6;
  settings.gravity = Vec3::Zero();
  settings.skin = skin;
  Simulation sim(std::move(particles), InteractionTable::uniform(glass), {}, settings);
  sim.wet(1e-11, LiquidProperties{}, method);
  return sim;
}

double pair_gap(const Simulation& sim) {
  const auto& x = sim.particles().position;
  return (x[1] - x[0]).norm() - 2e-3;
}
}  // namespace

TEST_CASE("two bonded spheres pulled apart slowly separate when the load reaches f_0", "[bridges]") {
  Simulation sim = bonded_pair(Redistribution::local, 1e-4);
  REQUIRE(sim.liquid()->bond_count() == 1);
  const double f0 = 3.997766484e-4;  // Eq. cohesion-law at contact for R = 1 mm, V = 1e-11 (see test_capillary_law)
  // Load ramp from 0.9 f_0 to 1.1 f_0 over 40 ms: slow against the pair's period (0.14 ms), so the
  // pair is in equilibrium, f_e = f_0 - F, and its contact opens when F passes f_0.
  const double ramp_time = 0.04;
  double load_at_separation = 0.0;
  for (std::size_t s = 0; s < 40000 && load_at_separation == 0.0; ++s) {
    const double load = f0 * (0.9 + 0.2 * sim.time() / ramp_time);
    sim.particles().applied_force[0] = Vec3(-load, 0, 0);
    sim.particles().applied_force[1] = Vec3(load, 0, 0);
    sim.step();
    // The contact opens (gap > 0) where f_e = f_0 - F reaches zero; across a gap the bond is unstable.
    if (pair_gap(sim) > 0.0) load_at_separation = load;
  }
  CAPTURE(load_at_separation / f0);
  CHECK(load_at_separation == Approx(f0).epsilon(0.01));
}

TEST_CASE("a bond ruptures exactly at delta_max, kept across many neighbor-list rebuilds", "[bridges]") {
  for (const Redistribution method : {Redistribution::local, Redistribution::global}) {
    CAPTURE(static_cast<int>(method));
    // A skin of 5 um against a 215 um rupture distance: the list is rebuilt dozens of times while stretched.
    Simulation sim = bonded_pair(method, 5e-6);
    const double rupture = sim.liquid()->bridges.rupture_gap[0];
    REQUIRE(rupture == Approx(2.15443469e-4));
    const std::size_t builds_at_start = sim.neighbors().build_count();
    // Pull with 1.5 f_0: the pair separates steadily through the whole range of the bridge.
    sim.particles().applied_force[0] = Vec3(-6e-4, 0, 0);
    sim.particles().applied_force[1] = Vec3(6e-4, 0, 0);
    bool broke = false;
    for (int s = 0; s < 200000 && !broke; ++s) {
      sim.step();
      const double gap = pair_gap(sim);
      const bool bonded = sim.liquid()->bond_count() == 1;
      if (gap <= rupture) {
        REQUIRE(bonded);                                           // never lost early, whatever the rebuilds did
        if (gap > 0.0) REQUIRE(sim.pair_normal_force()[0] < 0.0);  // attracts across the gap
      } else {
        REQUIRE_FALSE(bonded);  // breaks on the very step the gap passes delta_max
        REQUIRE(sim.pair_normal_force()[0] == 0.0);
        broke = true;
      }
    }
    REQUIRE(broke);
    CHECK(sim.neighbors().build_count() - builds_at_start > 20);
    // Pushed back to a gap below delta_max (no contact), the broken bond does not come back by itself:
    // method 2 never re-creates it without contact; method 1 only at a rebuild, by re-attribution.
    sim.particles().applied_force[0].setZero();
    sim.particles().applied_force[1].setZero();
    sim.particles().velocity[0] = Vec3(0.01, 0, 0);
    sim.particles().velocity[1] = Vec3(-0.01, 0, 0);
    for (int s = 0; s < 200000 && pair_gap(sim) > 0.5 * rupture; ++s) {
      const std::size_t builds = sim.neighbors().build_count();
      const std::size_t bonds = sim.liquid()->bond_count();
      sim.step();
      if (sim.liquid()->bond_count() > bonds) {
        REQUIRE(method == Redistribution::global);
        REQUIRE(sim.neighbors().build_count() > builds);
      }
    }
    REQUIRE(pair_gap(sim) > 0.0);
    if (method == Redistribution::local) CHECK(sim.liquid()->bond_count() == 0);
    if (method == Redistribution::local) {
      // Method 2: the liquid waits on the grains, split by diameter (equal here).
      CHECK(sim.particles().free_liquid[0] == Approx(0.5e-11));
      CHECK(sim.particles().free_liquid[1] == Approx(0.5e-11));
    }
  }
}

TEST_CASE("method 1 from contacts: a broken bond returns only once its grains touch again", "[bridges]") {
  // The reading of "the contact list" as the contacts (Redistribution::global_from_contacts): the
  // re-attribution at a rebuild joins pairs that touch or held a bond, never a gap pair by itself.
  Simulation sim = bonded_pair(Redistribution::global_from_contacts, 5e-6);
  const double rupture = sim.liquid()->bridges.rupture_gap[0];
  sim.particles().applied_force[0] = Vec3(-6e-4, 0, 0);
  sim.particles().applied_force[1] = Vec3(6e-4, 0, 0);
  std::size_t builds_while_bonded = sim.neighbors().build_count();
  for (int s = 0; s < 200000 && pair_gap(sim) <= rupture; ++s) {
    sim.step();
    if (pair_gap(sim) <= rupture) REQUIRE(sim.liquid()->bond_count() == 1);  // kept through the rebuilds
  }
  REQUIRE(sim.liquid()->bond_count() == 0);
  CHECK(sim.neighbors().build_count() - builds_while_bonded > 20);
  // Back through the whole gap range: no bond until contact, then one at the first rebuild.
  sim.particles().applied_force[0].setZero();
  sim.particles().applied_force[1].setZero();
  sim.particles().velocity[0] = Vec3(0.01, 0, 0);
  sim.particles().velocity[1] = Vec3(-0.01, 0, 0);
  std::size_t rebuilds_across_the_gap = 0;
  for (int s = 0; s < 200000 && pair_gap(sim) > 0.0; ++s) {
    const std::size_t builds = sim.neighbors().build_count();
    sim.step();
    rebuilds_across_the_gap += sim.neighbors().build_count() - builds;
    if (pair_gap(sim) > 0.0) REQUIRE(sim.liquid()->bond_count() == 0);
  }
  CHECK(rebuilds_across_the_gap > 5);  // method 1 over all pairs would have re-bonded at these
  REQUIRE(pair_gap(sim) <= 0.0);
  sim.refresh();  // a rebuild while they touch (the bounce is shorter than the skin's travel)
  CHECK(sim.liquid()->bond_count() == 1);
  CHECK(sim.liquid()->volume_in_bonds() == Approx(1e-11));  // all the water, back in the bond
  CHECK(liquid_balance_error(sim.particles(), *sim.liquid()) < 1e-12);
}

TEST_CASE("attribution: a light pair joins the bonds after a heavier one that could not", "[bridges]") {
  // Three pairs far apart. A: 1 mm radii touching (threshold 0, weight w = d_i d_j l = 8e-9 m^3).
  // B: 1 mm radii 86.2 um apart (w 8.34e-9, threshold gap^3 / w = 7.67e-5). C: 0.5 mm radii 46.4 um
  // apart (w 1.05e-9, threshold 9.56e-5). With V_w = 1e-12 m^3, B would need V_w / (w_A + w_B) =
  // 6.12e-5 >= 7.67e-5 and stays out; C, later in threshold order but light, needs 1.105e-4 >=
  // 9.56e-5 and joins. Stopping at the first pair that cannot join would leave C dry.
  Particles particles;
  particles.add(Vec3(0, 0, 0), 1e-3, glass_density);
  particles.add(Vec3(2e-3, 0, 0), 1e-3, glass_density);
  particles.add(Vec3(0, 10e-3, 0), 1e-3, glass_density);
  particles.add(Vec3(2e-3 + 86.2e-6, 10e-3, 0), 1e-3, glass_density);
  particles.add(Vec3(0, 20e-3, 0), 0.5e-3, glass_density);
  particles.add(Vec3(1e-3 + 46.4e-6, 20e-3, 0), 0.5e-3, glass_density);
  SimulationSettings settings;
  settings.time_step = 1e-6;
  settings.gravity = Vec3::Zero();
  settings.skin = 1e-5;
  Simulation sim(std::move(particles), InteractionTable::uniform(glass), {}, settings);
  const AttributionReport report = sim.wet(1e-12, LiquidProperties{}, Redistribution::global);
  const auto bonded = [&](Index i, Index j) {
    const std::size_t q = sim.neighbors().find(i, j);
    return q != NeighborList::npos && sim.liquid()->volume[q] > 0.0;
  };
  CAPTURE(report.bonds, report.lambda);
  CHECK(bonded(0, 1));
  CHECK_FALSE(bonded(2, 3));
  CHECK(bonded(4, 5));
  CHECK(report.bonds == 2);
  CHECK(sim.liquid()->volume_in_bonds() == Approx(1e-12).epsilon(1e-12));
}

namespace {
// A bed of 1 mm and 2 mm grains (half the volume each) settled in a periodic box.
Simulation settled_bimodal_bed(std::size_t count, std::uint64_t seed) {
  const double side = 12e-3;
  SizeDistribution bimodal{{{1e-3, 0.5}, {2e-3, 0.5}}, FractionBasis::volume};
  const auto diameters = draw_diameters(bimodal, count, seed);
  std::vector<double> radii;
  for (double d : diameters) radii.push_back(0.5 * d);
  PlacementRegion region;
  region.box = {Vec3::Zero(), Vec3(side, side, 14e-3)};
  const auto centers = place_without_overlap(radii, region, seed);
  Particles particles;
  for (std::size_t i = 0; i < count; ++i) particles.add(centers[i], radii[i], glass_density);
  SimulationSettings settings = periodic_settings(side, 4e-6);
  settings.background_damping = 50;
  Simulation sim(std::move(particles), InteractionTable::uniform(glass),
                 {Wall::make_plane(Vec3::Zero(), Vec3::UnitZ(), glass)}, settings);
  settle(sim, {1e-4, 1.0, 1e-3});
  sim.settings_mut().background_damping = 0;
  sim.settings_mut().time_step = 2e-6;
  return sim;
}
}  // namespace

TEST_CASE("attribution: bond volumes span a factor 8 and rupture distances a factor 2 for 1 and 2 mm", "[bridges]") {
  Simulation sim = settled_bimodal_bed(300, 41);
  const double grain_mass = sim.particles().total_mass();
  const AttributionReport report =
      sim.wet(water_volume_for_content(0.01, grain_mass, 1000.0), LiquidProperties{}, Redistribution::global);
  CAPTURE(report.bonds, report.coordination, report.passes);
  REQUIRE(report.bonds > 100);
  const auto& bonds = *sim.liquid();
  const auto& list = sim.neighbors();
  const auto& p = sim.particles();
  double small_volume = 0, large_volume = 0, small_rupture = 0, large_rupture = 0;
  for (std::size_t q = 0; q < list.pair_count(); ++q) {
    if (!(bonds.volume[q] > 0.0)) continue;
    const Index i = list.owner[q], j = list.partner[q];
    const double gap = list.frame().wrap(p.position[j] - p.position[i]).norm() - p.radius[i] - p.radius[j];
    // Every bond lies within its rupture distance (the fixed point is self-consistent).
    REQUIRE(gap <= bonds.bridges.rupture_gap[q]);
    if (gap > 0.0) continue;  // compare touching pairs, whose l_ij = d_i/2 + d_j/2 up to a tiny overlap
    if (p.radius[i] < 0.75e-3 && p.radius[j] < 0.75e-3)
      small_volume = bonds.volume[q], small_rupture = bonds.bridges.rupture_gap[q];
    if (p.radius[i] > 0.75e-3 && p.radius[j] > 0.75e-3)
      large_volume = bonds.volume[q], large_rupture = bonds.bridges.rupture_gap[q];
  }
  REQUIRE(small_volume > 0.0);
  REQUIRE(large_volume > 0.0);
  // V_b = lambda d_i d_j l_ij: (2 * 2 * 2) / (1 * 1 * 1) = 8; delta_max ~ V_b^(1/3): 2. Overlaps are
  // below 1e-4 of a diameter here, so 0.1 % covers them.
  CHECK(large_volume / small_volume == Approx(8.0).epsilon(1e-3));
  CHECK(large_rupture / small_rupture == Approx(2.0).epsilon(1e-3));
  // All the water is in the bonds.
  CHECK(bonds.volume_in_bonds() == Approx(bonds.water_volume).epsilon(1e-12));
  // No further pair could join: none of the unbonded pairs of the list is within the rupture distance
  // it would have with the lambda of the set joined by it, V_w / (W + w_q). (With this set's lambda
  // some can be: joining lowers lambda, and a pair can lie in between; this bed has one.)
  const double set_weight = bonds.water_volume / report.lambda;
  for (std::size_t q = 0; q < list.pair_count(); ++q) {
    if (bonds.volume[q] > 0.0) continue;
    const Index i = list.owner[q], j = list.partner[q];
    const double distance = list.frame().wrap(p.position[j] - p.position[i]).norm();
    const double weight = 4 * p.radius[i] * p.radius[j] * distance;
    const double would_be = rupture_distance(bonds.water_volume / (set_weight + weight) * weight, 0.0);
    REQUIRE(distance - p.radius[i] - p.radius[j] > would_be);
  }
}

namespace {
// Shears the wet bed under a lid (about 300 Pa) driven along x at 0.05 m/s; returns mean tau on the lid
// over the second half of the run, checking the liquid budget on the way.
struct ShearOutcome {
  double mean_tau = 0;
  double tau_standard_error = 0;
  std::size_t broken_or_formed = 0;
};

ShearOutcome shear_wet_bed(Redistribution method, std::size_t steps, std::uint64_t seed) {
  Simulation bed = settled_bimodal_bed(300, seed);
  double top = 0;
  for (std::size_t i = 0; i < bed.particles().size(); ++i)
    top = std::max(top, bed.particles().position[i].z() + bed.particles().radius[i]);
  const double side = 12e-3, area = side * side;
  Wall lid = Wall::make_plane(Vec3(0, 0, top), -Vec3::UnitZ(), {1e3, 0.3, 0.8});
  lid.drive = WallDrive::force_controlled;
  lid.mass = 2e-3;
  lid.applied_load = 300.0 * area;
  lid.load_damping = 0.5;
  lid.velocity = Vec3(0.05, 0, 0);
  Particles grains = bed.particles();
  std::vector<Wall> walls = bed.walls();
  walls[0].law_parameters.friction = 0.8;  // rough floor and lid so the bed shears rather than slides
  walls.push_back(lid);
  SimulationSettings settings = bed.settings();
  settings.liquid_check_interval = 1;  // the invariant is checked after every step, in any build
  Simulation sim(std::move(grains), bed.interactions(), walls, settings);
  sim.wet(water_volume_for_content(0.01, sim.particles().total_mass(), 1000.0), LiquidProperties{}, method);
  ShearOutcome out;
  std::vector<double> tau;
  std::size_t bonds_before = sim.liquid()->bond_count();
  for (std::size_t s = 0; s < steps; ++s) {
    sim.step();
    if (s % 1000 == 0) {
      const std::size_t bonds_now = sim.liquid()->bond_count();
      out.broken_or_formed += bonds_now > bonds_before ? bonds_now - bonds_before : bonds_before - bonds_now;
      bonds_before = bonds_now;
    }
    // The grains resist the lid's motion along +x: the driving shear stress is minus their force on it.
    if (s >= steps / 2) tau.push_back(-sim.walls().back().force_from_grains.x() / area);
  }
  REQUIRE(liquid_balance_error(sim.particles(), *sim.liquid()) < 1e-12);
  // Mean and a standard error from 20 block means (tau is strongly correlated step to step).
  const std::size_t blocks = 20, per_block = tau.size() / blocks;
  std::vector<double> means;
  for (std::size_t b = 0; b < blocks; ++b) {
    double sum = 0;
    for (std::size_t k = 0; k < per_block; ++k) sum += tau[b * per_block + k];
    means.push_back(sum / static_cast<double>(per_block));
  }
  for (double m : means) out.mean_tau += m / blocks;
  double variance = 0;
  for (double m : means) variance += (m - out.mean_tau) * (m - out.mean_tau) / (blocks - 1);
  out.tau_standard_error = std::sqrt(variance / blocks);
  return out;
}
}  // namespace

TEST_CASE("liquid is conserved under shear, both methods, and they give nearly the same tau", "[bridges][shear]") {
  // 30,000 steps of 2 us: the lid travels 3 mm, 2 grain diameters, past the initial rise. One bed
  // is one realization: the block errors within a run (0.4-2.6 Pa) understate how much tau moves
  // from bed to bed (measured over six beds: the methods' difference spreads by 3.3 Pa), so the
  // methods are compared bed by bed over five beds, against the spread of those differences.
  std::vector<double> differences;
  double tau_sum = 0;
  for (std::uint64_t seed = 41; seed < 46; ++seed) {
    const ShearOutcome global = shear_wet_bed(Redistribution::global, 30000, seed);
    const ShearOutcome local = shear_wet_bed(Redistribution::local, 30000, seed);
    CAPTURE(seed, global.mean_tau, global.tau_standard_error, local.mean_tau, local.tau_standard_error);
    CHECK(global.broken_or_formed > 0);
    CHECK(local.broken_or_formed > 0);
    CHECK(global.mean_tau > 0.0);
    differences.push_back(global.mean_tau - local.mean_tau);
    tau_sum += global.mean_tau + local.mean_tau;
  }
  double mean = 0;
  for (const double d : differences) mean += d / static_cast<double>(differences.size());
  double variance = 0;
  for (const double d : differences) variance += (d - mean) * (d - mean) / static_cast<double>(differences.size() - 1);
  const double standard_error = std::sqrt(variance / static_cast<double>(differences.size()));
  CAPTURE(differences, mean, standard_error);
  // "Nearly identical" (paper): the mean difference is within 4 standard errors of zero (Student's
  // t with 4 degrees of freedom: a true zero passes 98 % of the time), and small against tau itself.
  CHECK(std::abs(mean) < 4.0 * standard_error);
  const double mean_tau = tau_sum / static_cast<double>(2 * differences.size());
  CHECK(std::abs(mean) < 0.1 * mean_tau);
}

TEST_CASE("half the bonds removed at random keeps the water on the grains", "[bridges]") {
  Simulation sim = settled_bimodal_bed(300, 41);
  sim.wet(water_volume_for_content(0.01, sim.particles().total_mass(), 1000.0), LiquidProperties{},
          Redistribution::local);
  const std::size_t before = sim.liquid()->bond_count();
  const std::size_t removed = sim.remove_bonds_at_random(0.5, 7);
  CHECK(removed == (before + 1) / 2);
  CHECK(sim.liquid()->bond_count() == before - removed);
  CHECK(liquid_balance_error(sim.particles(), *sim.liquid()) < 1e-12);
  double free = 0;
  for (double f : sim.particles().free_liquid) free += f;
  CHECK(free > 0.3 * sim.liquid()->water_volume);
}

TEST_CASE("bond classes: z = z^{c+} + z^{c-} + z^- counts every bond once", "[bridges]") {
  Simulation sim = settled_bimodal_bed(300, 41);
  sim.wet(water_volume_for_content(0.01, sim.particles().total_mass(), 1000.0), LiquidProperties{},
          Redistribution::global);
  sim.run(200);
  const BondCounts counts = bond_counts(sim);
  CHECK(counts.bonds() == sim.liquid()->bond_count());
  CHECK(counts.z() == Approx(2.0 * static_cast<double>(counts.bonds()) / 300.0));
  CHECK(counts.compressive_contacts > 0);
  CHECK(counts.gap_bonds > 0);
}

TEST_CASE("liquid lost between steps stops the run, naming the step and the grain", "[bridges][faults]") {
  Simulation sim = settled_bimodal_bed(300, 41);
  sim.wet(water_volume_for_content(0.01, sim.particles().total_mass(), 1000.0), LiquidProperties{},
          Redistribution::local);
  for (int s = 0; s < 150; ++s) sim.step();  // a healthy run passes its checks
  // Liquid that vanished from grain 17 (as a corrupted restart or a redistribution bug would lose it).
  sim.particles().free_liquid[17] = -1e-3 * sim.liquid()->water_volume;
  try {
    for (int s = 0; s < 100; ++s) sim.step();
    FAIL("the loss was not detected within the check interval");
  } catch (const SimulationFault& fault) {
    CHECK_THAT(fault.what(), Catch::Contains("liquid not conserved"));
    CHECK_THAT(fault.what(), Catch::Contains("grain 17"));
    CHECK(fault.particles() == std::vector<Index>{17});
    CHECK(fault.step() % sim.settings().liquid_check_interval == 0);
  }
}
