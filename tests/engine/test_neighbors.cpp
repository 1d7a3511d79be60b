#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <limits>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "engine/neighbors.hpp"
#include "engine/random.hpp"
#include "helpers.hpp"

using namespace pendular;

namespace {
using PairSet = std::set<std::pair<Index, Index>>;

PairSet brute_force(const Particles& p, const PeriodicFrame& frame, double range) {
  PairSet pairs;
  for (Index i = 0; i < p.size(); ++i)
    for (Index j = i + 1; j < p.size(); ++j) {
      const double gap = frame.wrap(p.position[j] - p.position[i]).norm() - p.radius[i] - p.radius[j];
      if (gap < range) pairs.insert({i, j});
    }
  return pairs;
}

PairSet listed(const NeighborList& list) {
  PairSet pairs;
  for (std::size_t p = 0; p < list.pair_count(); ++p) pairs.insert({list.owner[p], list.partner[p]});
  return pairs;
}

// Random polydisperse grains (overlaps allowed: the list is geometry only) drifting ballistically.
void check_against_brute_force(bool periodic) {
  const double side = 12e-3;
  Random random(periodic ? 3 : 4);
  Particles p;
  for (int i = 0; i < 300; ++i)
    p.add(Vec3(random.uniform(0, side), random.uniform(0, side), random.uniform(0, side)),
          random.uniform(0.4e-3, 1.0e-3), 2500.0);
  for (auto& v : p.velocity) v = Vec3(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
  NeighborSettings settings;
  settings.skin = 2e-4;
  settings.reach = 3e-4;  // pairs interact up to 0.3 mm beyond contact, as a liquid bridge would
  settings.periodic = {periodic, periodic};
  settings.periodic_box = {Vec3::Zero(), Vec3(side, side, side)};
  NeighborList list;
  list.build(p, settings);
  PeriodicFrame frame = list.frame();
  int rebuilds = 0;
  for (int step = 0; step < 400; ++step) {
    for (std::size_t i = 0; i < p.size(); ++i) p.position[i] += 2e-5 * p.velocity[i];
    if (list.needs_rebuild(list.max_displacement(p))) {
      list.build(p, settings);
      ++rebuilds;
      // Right after a build the list is exactly the pairs within reach + skin.
      REQUIRE(listed(list) == brute_force(p, frame, settings.reach + settings.skin));
    }
    // At every step it holds every pair within reach: nothing that interacts is missed.
    const PairSet needed = brute_force(p, frame, settings.reach);
    const PairSet have = listed(list);
    for (const auto& pair : needed) REQUIRE(have.count(pair) == 1);
  }
  CHECK(rebuilds > 20);
  // Pairs in a row are sorted by partner and the incoming index lists each pair once.
  for (std::size_t i = 0; i < p.size(); ++i)
    for (Index q = list.first[i] + 1; q < list.first[i + 1]; ++q) REQUIRE(list.partner[q - 1] < list.partner[q]);
  std::vector<int> seen(list.pair_count(), 0);
  for (Index q : list.incoming_pair) ++seen[q];
  for (int s : seen) REQUIRE(s == 1);
}
}  // namespace

TEST_CASE("Verlet list equals brute force for a moving polydisperse system", "[neighbors]") {
  check_against_brute_force(false);
}

TEST_CASE("Verlet list equals brute force with periodic x and y", "[neighbors]") { check_against_brute_force(true); }

TEST_CASE("a short periodic direction never lists a pair twice", "[neighbors]") {
  // Box only two cells wide: the stencil must deduplicate wrapped cells.
  Random random(9);
  Particles p;
  const double side = 4.5e-3;
  for (int i = 0; i < 40; ++i)
    p.add(Vec3(random.uniform(0, side), random.uniform(0, side), random.uniform(0, 10e-3)), 0.5e-3, 2500.0);
  NeighborSettings settings;
  settings.skin = 1e-4;
  settings.periodic = {true, true};
  settings.periodic_box = {Vec3::Zero(), Vec3(side, side, 0)};
  NeighborList list;
  list.build(p, settings);
  CHECK(listed(list).size() == list.pair_count());
  CHECK(listed(list) == brute_force(p, list.frame(), settings.skin));
}

TEST_CASE("the spatial sort numbers grains cell by cell and keeps each grain whole", "[neighbors][sort]") {
  Particles grains = pendular::testing::random_grains(300, 12e-3, 24e-3, 5);
  for (std::size_t i = 0; i < grains.size(); ++i) grains.velocity[i] = Vec3(static_cast<double>(i), 0, 0);  // a tag
  const Particles before = grains;
  const double cell = 4e-3;
  sort_spatially(grains, cell);
  REQUIRE(grains.size() == before.size());
  Vec3 lo = before.position[0];
  for (const auto& x : before.position) lo = lo.cwiseMin(x);
  Vec3 hi = before.position[0];
  for (const auto& x : before.position) hi = hi.cwiseMax(x);
  // The longest extent leads, the shortest comes last (z, y, x on ties): the box is 24 mm tall.
  std::array<int, 3> axes = {2, 1, 0};
  std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) { return (hi - lo)[a] > (hi - lo)[b]; });
  REQUIRE(axes[0] == 2);
  auto key = [&](const Vec3& x) {
    const Vec3 k = ((x - lo) / cell).array().floor();
    return std::tuple(k[axes[0]], k[axes[1]], k[axes[2]]);
  };
  std::set<std::size_t> tags;
  for (std::size_t n = 0; n < grains.size(); ++n) {
    const auto old = static_cast<std::size_t>(grains.velocity[n].x());
    tags.insert(old);
    // Every array moved together: the grain at n is the old grain `old`, whole.
    CHECK(grains.position[n] == before.position[old]);
    CHECK(grains.radius[n] == before.radius[old]);
    CHECK(grains.mass[n] == before.mass[old]);
    CHECK(grains.inverse_inertia[n] == before.inverse_inertia[old]);
    if (n > 0) CHECK_FALSE(key(grains.position[n]) < key(grains.position[n - 1]));  // cells in key order
  }
  CHECK(tags.size() == grains.size());  // a permutation
  // Sorting a sorted set changes nothing (a stored bed sorted again on reuse).
  const Particles once = grains;
  sort_spatially(grains, cell);
  CHECK(grains.position == once.position);
  // Laid flat (x four times as long as z), the same grains lead by x: two threads' runs of grains then
  // meet across the smallest cross-section.
  for (auto& x : grains.position) x = Vec3(4.0 * x.z(), x.y(), 0.25 * x.x());
  sort_spatially(grains, cell);
  for (std::size_t n = 1; n < grains.size(); ++n)
    CHECK(std::floor((grains.position[n].x() - lo.z() * 4.0) / cell) >=
          std::floor((grains.position[n - 1].x() - lo.z() * 4.0) / cell));
}

// The pair kernel addresses a grain's triple with a signed 32-bit offset 3 i; a list larger than that
// must be refused before it is built, not wrap silently.
TEST_CASE("a list refuses more grains than the kernel's 32-bit offsets address", "[neighbors]") {
  CHECK(3 * max_listed_grains <= static_cast<std::size_t>(std::numeric_limits<int>::max()));
  CHECK(3 * (max_listed_grains + 1) > static_cast<std::size_t>(std::numeric_limits<int>::max()));
  CHECK_NOTHROW(require_listable(max_listed_grains));
  CHECK_THROWS_AS(require_listable(max_listed_grains + 1), std::length_error);
}
