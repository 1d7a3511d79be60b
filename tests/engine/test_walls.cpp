#include <catch2/catch.hpp>
#include <cmath>

#include "engine/observables.hpp"
#include "engine/scenes/deposition.hpp"
#include "engine/walls.hpp"
#include "helpers.hpp"

using namespace pendular;
using namespace pendular::testing;

TEST_CASE("cylinder proximity: lateral surface, end face and rim edge", "[walls]") {
  // Ring of radius 10 mm over 0 <= z <= 5 mm, axis at the origin.
  const CylinderShape ring{Vec3::Zero(), 10e-3, 0.0, 5e-3};
  SECTION("beside the lateral surface the distance is R - r, along +r") {
    const WallProximity p = cylinder_proximity(ring, Vec3(0, 6e-3, 2e-3));
    CHECK(p.distance == Approx(4e-3));
    CHECK(p.normal.isApprox(Vec3::UnitY()));
  }
  SECTION("below the ring, outside its radius: the annular end face, straight up") {
    const WallProximity p = cylinder_proximity(ring, Vec3(11e-3, 0, -0.3e-3));
    CHECK(p.distance == Approx(0.3e-3));
    CHECK(p.normal.isApprox(Vec3::UnitZ()));
  }
  SECTION("below the ring, inside its radius: the rim edge, along the diagonal") {
    // 0.3 mm in from the edge and 0.4 mm below: distance 0.5 mm, normal (0.6, 0, 0.8).
    const WallProximity p = cylinder_proximity(ring, Vec3(9.7e-3, 0, -0.4e-3));
    CHECK(p.distance == Approx(0.5e-3));
    CHECK(p.normal.isApprox(Vec3(0.6, 0, 0.8)));
  }
}

TEST_CASE("split rings: the seam is hidden until the upper ring is offset", "[walls]") {
  const CylinderShape lower{Vec3::Zero(), 10e-3, 0.0, 5e-3};
  const CylinderShape upper{Vec3::Zero(), 10e-3, 5e-3, 15e-3};
  // A grain pressed on the lower wall just below the seam: without the partner, the upper ring's rim
  // edge at 0.3 mm out and 0.1 mm up would touch it; with the partner the edge is inside the lower ring.
  const Vec3 grain(9.7e-3, 0, 4.9e-3);
  CHECK(cylinder_proximity(upper, grain).distance == Approx(std::hypot(0.3e-3, 0.1e-3)));
  CHECK(std::isinf(cylinder_proximity(upper, grain, &lower).distance));
  // Offset the upper ring by 1 mm along +x: on the trailing side (-x) its bottom face overhangs the
  // lower bore and acts on a grain below it, 0.2 mm under the face.
  CylinderShape moved = upper;
  moved.axis_point = Vec3(1e-3, 0, 0);
  const WallProximity trailing = cylinder_proximity(moved, Vec3(-9.5e-3, 0, 4.8e-3), &lower);
  CHECK(trailing.distance == Approx(0.2e-3));
  CHECK(trailing.normal.isApprox(Vec3::UnitZ()));
}

namespace {
// Grains settled on a floor in a box periodic in x and y: the floor carries all the weight.
Simulation settled_periodic_bed(std::size_t count, std::vector<Wall> extra_walls = {}) {
  const double side = 12e-3;
  Particles grains = random_grains(count, side, 14e-3, 21);
  SimulationSettings settings = periodic_settings(side, 4e-6);
  settings.background_damping = 50;
  const ContactLawParameters law{1e3, 0.3, 0.4};
  std::vector<Wall> walls{Wall::make_plane(Vec3::Zero(), Vec3::UnitZ(), law)};
  walls.insert(walls.end(), extra_walls.begin(), extra_walls.end());
  Simulation sim(std::move(grains), InteractionTable::uniform(law), walls, settings);
  // The time the kinetic energy takes to fall to 1e-5 of weight x <d> depends on the round-off of a
  // chaotic packing (measured with the viscous law: 0.4 s with one build of the kernel, 1.15 s with
  // another; with the spring law 0.3 s), so it gets 3 s.
  SettleSettings spec;
  spec.max_time = 3.0;
  REQUIRE(settle(sim, spec).settled);
  sim.settings_mut().background_damping = 0;  // measured without the preparation drag
  return sim;
}

Vec3 mean_wall_force(Simulation& sim, std::size_t wall, std::size_t steps) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t s = 0; s < steps; ++s) {
    sim.step();
    sum += sim.walls()[wall].force_from_grains;
  }
  return sum / static_cast<double>(steps);
}
}  // namespace

TEST_CASE("a packing at rest: the floor carries the total weight", "[walls]") {
  Simulation sim = settled_periodic_bed(300);
  const double weight = sim.particles().total_mass() * 9.81;
  // Averaged over 4 ms: residual jiggling of the settled bed is far below 0.5 % of the weight.
  const Vec3 load = mean_wall_force(sim, 0, 1000);
  CHECK(-load.z() == Approx(weight).epsilon(0.005));  // the grains push the floor down
  CHECK(std::abs(load.x()) < 1e-3 * weight);
}

TEST_CASE("a force-controlled lid transmits its load to the floor", "[walls]") {
  Simulation sim = settled_periodic_bed(300);
  double top = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    top = std::max(top, sim.particles().position[i].z() + sim.particles().radius[i]);
  // A lid of 1 g just above the bed, loaded with 0.05 N (347 Pa on the 12 mm x 12 mm section).
  const ContactLawParameters law{1e3, 0.3, 0.4};
  Wall lid = Wall::make_plane(Vec3(0, 0, top + 0.05e-3), -Vec3::UnitZ(), law);
  lid.drive = WallDrive::force_controlled;
  lid.mass = 1e-3;
  lid.applied_load = 0.05;
  lid.load_damping = 0.5;  // critical damping of the lid on the bed's stiffness is of this order
  Particles grains = sim.particles();
  SimulationSettings settings = sim.settings();
  std::vector<Wall> walls = sim.walls();
  walls.push_back(lid);
  settings.background_damping = 50;
  Simulation loaded(std::move(grains), sim.interactions(), walls, settings);
  // Under the lid the bed takes longer to come to rest: 2 s simulated at most, grains below ~1 mm/s.
  REQUIRE(settle(loaded, {3e-5, 2.0, 1e-3}).settled);
  loaded.settings_mut().background_damping = 0;
  const double weight = loaded.particles().total_mass() * 9.81;
  const Vec3 floor = mean_wall_force(loaded, 0, 1000);
  const Vec3 lid_load = mean_wall_force(loaded, 1, 1000);
  CHECK(-floor.z() == Approx(weight + 0.05).epsilon(0.005));
  CHECK(lid_load.z() == Approx(0.05).epsilon(0.005));  // the grains hold the lid up with its load
}
