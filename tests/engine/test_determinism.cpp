#include <omp.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>

#include "engine/bridges.hpp"
#include "engine/grain_shares.hpp"

#include "helpers.hpp"

using namespace pendular;
using namespace pendular::testing;

namespace {
// Grains falling into a box with walls and colliding: every force path is exercised.
std::vector<Vec3> falling_grains(int threads) {
  omp_set_num_threads(threads);
  const double side = 10e-3;
  Particles grains = random_grains(250, side, 20e-3, 33);
  const ContactLawParameters law{1e3, 0.3, 0.4};
  SimulationSettings settings;
  settings.time_step = 4e-6;
  settings.skin = 1e-4;
  std::vector<Wall> walls{
      Wall::make_plane(Vec3::Zero(), Vec3::UnitZ(), law), Wall::make_plane(Vec3::Zero(), Vec3::UnitX(), law),
      Wall::make_plane(Vec3(side, 0, 0), -Vec3::UnitX(), law), Wall::make_plane(Vec3::Zero(), Vec3::UnitY(), law),
      Wall::make_plane(Vec3(0, side, 0), -Vec3::UnitY(), law)};
  settings.background_damping = 30;
  settings.min_parallel_grains = 0;  // small scene, but every loop must really run on `threads` threads
  Simulation sim(std::move(grains), InteractionTable::uniform(law), walls, settings);
  sim.run(6000);
  std::vector<Vec3> state = sim.particles().position;
  state.insert(state.end(), sim.particles().velocity.begin(), sim.particles().velocity.end());
  state.push_back(sim.walls()[0].force_from_grains);
  return state;
}

// A box of small skin (rebuilds, and method 1's re-attributions, happen often) with a drag.
SimulationSettings often_rebuilt() {
  SimulationSettings settings;
  settings.time_step = 4e-6;
  settings.skin = 5e-5;
  settings.background_damping = 30;
  return settings;
}

bool bit_identical(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}
}  // namespace

TEST_CASE("runs are bit-identical for a given thread count, and across thread counts", "[determinism]") {
  const int saved = omp_get_max_threads();
  const auto one_a = falling_grains(1), one_b = falling_grains(1);
  const auto two_a = falling_grains(2), two_b = falling_grains(2);
  omp_set_num_threads(saved);
  CHECK(bit_identical(one_a, one_b));
  CHECK(bit_identical(two_a, two_b));
  // Forces are gathered per grain in a fixed pair order, never reduced across threads: the thread
  // count does not change a single bit either.
  CHECK(bit_identical(one_a, two_a));
}

namespace {
// A wide, low heap of more grains than three sum blocks (engine/grain_shares.hpp), wet from the middle
// on (method 2: bond events recorded per block): the threads' shares meet inside the packing, pairs
// cross from one share to the next, and the shares move as the threads' busy times differ.
// `threads` 0: the team changes between steps (1, 2, 3, 2, ...), as a case that takes idle cores does.
std::vector<Vec3> wide_heap(int threads) {
  omp_set_num_threads(std::max(threads, 1));
  const double side = 30e-3;
  Particles grains = random_grains(1600, side, 10e-3, 41);
  const ContactLawParameters law{1e3, 0.3, 0.4};
  SimulationSettings settings = often_rebuilt();
  settings.min_parallel_grains = 0;
  std::vector<Wall> walls{
      Wall::make_plane(Vec3::Zero(), Vec3::UnitZ(), law), Wall::make_plane(Vec3::Zero(), Vec3::UnitX(), law),
      Wall::make_plane(Vec3(side, 0, 0), -Vec3::UnitX(), law), Wall::make_plane(Vec3::Zero(), Vec3::UnitY(), law),
      Wall::make_plane(Vec3(0, side, 0), -Vec3::UnitY(), law)};
  sort_spatially(grains, spatial_sort_cell(grains));
  Simulation sim(std::move(grains), InteractionTable::uniform(law), walls, settings);
  const auto run = [&](std::size_t steps) {
    for (std::size_t s = 0; s < steps; s += 250) {
      if (threads == 0) omp_set_num_threads(1 + static_cast<int>((sim.step_count() / 250) % 3));
      sim.run(250);
    }
  };
  run(3000);
  sim.wet(water_volume_for_content(0.01, sim.particles().total_mass(), 1000.0), LiquidProperties{},
          Redistribution::local);
  run(3000);
  std::vector<Vec3> state = sim.particles().position;
  state.insert(state.end(), sim.particles().velocity.begin(), sim.particles().velocity.end());
  state.insert(state.end(), sim.particles().spin.begin(), sim.particles().spin.end());
  for (const auto& wall : sim.walls()) state.push_back(wall.force_from_grains);
  return state;
}
}  // namespace

TEST_CASE("the threads' shares of grains change no bit, however they are split", "[determinism]") {
  const int saved = omp_get_max_threads();
  const auto one = wide_heap(1), two = wide_heap(2), three = wide_heap(3), changing = wide_heap(0);
  omp_set_num_threads(saved);
  REQUIRE(one.size() > 3 * grain_block);
  CHECK(bit_identical(one, two));
  CHECK(bit_identical(one, three));     // three threads on fewer cores: unequal, moving shares
  CHECK(bit_identical(one, changing));  // a team that grows and shrinks between steps
}

TEST_CASE("a captured state continues bit for bit, dry and wet with either method", "[determinism][checkpoint]") {
  // Mode 3: method 2 with half the bonds removed, so that dry contacts (which must not count as new
  // ones after the restart) exist at the capture.
  for (const int mode : {0, 1, 2, 3}) {
    CAPTURE(mode);
    const double side = 10e-3;
    const ContactLawParameters law{1e3, 0.3, 0.4};
    const SimulationSettings settings = often_rebuilt();
    std::vector<Wall> walls{
        Wall::make_plane(Vec3::Zero(), Vec3::UnitZ(), law), Wall::make_plane(Vec3::Zero(), Vec3::UnitX(), law),
        Wall::make_plane(Vec3(side, 0, 0), -Vec3::UnitX(), law), Wall::make_plane(Vec3::Zero(), Vec3::UnitY(), law),
        Wall::make_plane(Vec3(0, side, 0), -Vec3::UnitY(), law)};
    Simulation original(random_grains(200, side, 20e-3, 35), InteractionTable::uniform(law), walls, settings);
    original.run(mode == 3 ? 20000 : 3000);  // a settling heap (mode 3: settled, so that many contacts exist)
    if (mode > 0)
      original.wet(water_volume_for_content(0.01, original.particles().total_mass(), 1000.0), LiquidProperties{},
                   mode == 1 ? Redistribution::global : Redistribution::local);
    if (mode == 3) original.remove_bonds_at_random(0.5, 11);
    original.run(500);
    const SimulationState state = original.capture();
    // The spring law's histories are part of the state (grain pairs and grain-wall contacts).
    if (mode == 3) {  // the settled heap (the others are still falling, with few contacts)
      CHECK(state.pair_history.size() > 100);
      CHECK(state.wall_history.size() > 10);
    }
    original.run(2000);
    Simulation resumed(state, InteractionTable::uniform(law));
    resumed.run(2000);
    CHECK(bit_identical(original.particles().position, resumed.particles().position));
    CHECK(bit_identical(original.particles().velocity, resumed.particles().velocity));
    CHECK(original.neighbors().build_count() - 1 > 0);
    if (mode > 0) CHECK(original.bond_records().size() == resumed.bond_records().size());
    if (mode == 3) {  // the case this mode is for: touching pairs without a bond at the capture
      std::size_t dry_contacts = 0;
      Simulation probe(state, InteractionTable::uniform(law));
      const auto& list = probe.neighbors();
      for (std::size_t p = 0; p < list.pair_count(); ++p) {
        const auto& x = probe.particles().position;
        const double gap = (x[list.partner[p]] - x[list.owner[p]]).norm() - probe.particles().radius[list.owner[p]] -
                           probe.particles().radius[list.partner[p]];
        if (gap < 0 && probe.liquid()->volume[p] == 0.0) ++dry_contacts;
      }
      CHECK(dry_contacts > 20);
    }
  }
}

TEST_CASE("a captured state with moving walls comes back bit for bit", "[determinism][checkpoint]") {
  // A lid under a load and a side wall driven inwards: both move between neighbor-list builds, so a
  // restore must put them back exactly where they were captured, not step them back to the build and
  // forward again ((x - s) + s is not always x in floating point).
  const double side = 10e-3;
  const ContactLawParameters law{1e3, 0.3, 0.4};
  const SimulationSettings settings = often_rebuilt();
  Wall lid = Wall::make_plane(Vec3(0, 0, 12e-3), -Vec3::UnitZ(), law);
  lid.drive = WallDrive::force_controlled;
  lid.free_across = true;  // the shear cell's lid: its sideways velocity is state too
  lid.mass = 2e-3;
  lid.applied_load = 0.05;
  Wall pusher = Wall::make_plane(Vec3(side, 0, 0), -Vec3::UnitX(), law);
  pusher.drive = WallDrive::velocity;
  pusher.velocity = Vec3(-1e-3, 0, 0);
  std::vector<Wall> walls{Wall::make_plane(Vec3::Zero(), Vec3::UnitZ(), law),
                          Wall::make_plane(Vec3::Zero(), Vec3::UnitX(), law),
                          pusher,
                          Wall::make_plane(Vec3::Zero(), Vec3::UnitY(), law),
                          Wall::make_plane(Vec3(0, side, 0), -Vec3::UnitY(), law),
                          lid};
  Simulation original(random_grains(150, side, 10e-3, 41), InteractionTable::uniform(law), walls, settings);
  original.run(1500);
  auto same_wall = [](const Wall& a, const Wall& b) {
    return std::memcmp(a.plane.point.data(), b.plane.point.data(), sizeof(Vec3)) == 0 &&
           std::memcmp(a.displacement.data(), b.displacement.data(), sizeof(Vec3)) == 0 &&
           std::memcmp(&a.normal_velocity, &b.normal_velocity, sizeof(double)) == 0 &&
           std::memcmp(a.velocity.data(), b.velocity.data(), sizeof(Vec3)) == 0;
  };
  int captures = 0, walls_back = 0;
  SimulationState last;
  for (int k = 0; k < 40; ++k) {
    original.run(37);  // captures between builds, at shifts of every size
    last = original.capture();
    const Simulation resumed(last, InteractionTable::uniform(law));
    ++captures;
    bool all = true;
    for (std::size_t w = 0; w < walls.size(); ++w) all = all && same_wall(last.walls[w], resumed.walls()[w]);
    walls_back += all ? 1 : 0;
  }
  CHECK(walls_back == captures);
  Simulation resumed(last, InteractionTable::uniform(law));
  original.run(1000);
  resumed.run(1000);
  CHECK(bit_identical(original.particles().position, resumed.particles().position));
  CHECK(same_wall(original.walls()[5], resumed.walls()[5]));
}

TEST_CASE("tangential histories belong to their contacts, not to list slots", "[determinism][tangential]") {
  // A heap at rest has many stretched springs; a neighbor-list rebuild renumbers the pairs (and the
  // wall candidates), and every history must come back on its own grain pair or wall contact, with
  // the forces they give unchanged. With the viscous law there is no history to keep.
  const double side = 10e-3;
  const ContactLawParameters law{1e3, 0.3, 0.4};
  const SimulationSettings settings = often_rebuilt();
  std::vector<Wall> walls{Wall::make_plane(Vec3::Zero(), Vec3::UnitZ(), law),
                          Wall::make_plane(Vec3::Zero(), Vec3::UnitX(), law),
                          Wall::make_plane(Vec3(side, 0, 0), -Vec3::UnitX(), law)};
  Simulation sim(random_grains(200, side, 20e-3, 35), InteractionTable::uniform(law), walls, settings);
  sim.run(40000);  // 0.16 s: the heap has landed
  const auto pairs = sim.pair_history_records();
  const auto wall_contacts = sim.wall_history_records();
  REQUIRE(pairs.size() > 100);
  REQUIRE(wall_contacts.size() > 10);
  const std::vector<Vec3> force = sim.particles().force;
  const std::size_t builds = sim.neighbors().build_count();
  // Grains nudged by a tenth of the skin and back would not force a build: ask for one.
  sim.settings_mut().skin = 6e-5;
  sim.refresh();
  CHECK(sim.neighbors().build_count() == builds + 1);
  const auto pairs_after = sim.pair_history_records();
  const auto walls_after = sim.wall_history_records();
  REQUIRE(pairs_after.size() == pairs.size());
  REQUIRE(walls_after.size() == wall_contacts.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    CHECK(pairs_after[k].i == pairs[k].i);
    CHECK(pairs_after[k].j == pairs[k].j);
    CHECK(pairs_after[k].history == pairs[k].history);
  }
  for (std::size_t k = 0; k < wall_contacts.size(); ++k) {
    CHECK(walls_after[k].wall == wall_contacts[k].wall);
    CHECK(walls_after[k].grain == wall_contacts[k].grain);
    CHECK(walls_after[k].history == wall_contacts[k].history);
  }
  // A re-evaluation does not move the histories on; the forces are those of the step before, up to
  // the velocities' half kick (the re-evaluation sees the step's end velocities).
  double largest = 0.0, largest_change = 0.0;
  for (std::size_t i = 0; i < force.size(); ++i) {
    largest = std::max(largest, force[i].norm());
    largest_change = std::max(largest_change, (sim.particles().force[i] - force[i]).norm());
  }
  CHECK(largest_change < 0.05 * largest);
  ContactLawParameters viscous = law;
  viscous.tangential = TangentialLaw::viscous;
  for (auto& wall : walls) wall.law_parameters = viscous;
  Simulation without(sim.particles(), InteractionTable::uniform(viscous), walls, settings);
  without.run(10);
  CHECK(without.pair_history_records().empty());
  CHECK(without.wall_history_records().empty());
}
