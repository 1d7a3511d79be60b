#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "engine/contact/model.hpp"
#include "engine/wall_kernel.hpp"
#include "engine/walls.hpp"

using namespace pendular;

// The vectorized plane-wall loop is a second writing of the grain-wall contact (the scalar
// plane_proximity and evaluate_contact, which the cylinder walls still use); it must give what they
// give, candidate by candidate, apart, touching below and above the Coulomb cap, for a tilted,
// moving wall, on one thread and on several.
namespace {

struct Grains {
  Particles grains;
  std::vector<Index> candidates;
};

Grains grains_near(const Wall& wall, std::size_t n, std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), fraction(0.0, 1.0);
  Grains scene;
  Particles& g = scene.grains;
  const Vec3 n_hat = wall.plane.normal;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = 0.5e-3 + 0.5e-3 * fraction(rng);
    // Centers from 2 % of r into the wall to 10 % apart, scattered along the plane.
    const Vec3 along(unit(rng) * 20e-3, unit(rng) * 20e-3, unit(rng) * 20e-3);
    const Vec3 in_plane = along - along.dot(n_hat) * n_hat;
    g.add(wall.plane.point + in_plane + (r * (1.0 + 0.12 * fraction(rng) - 0.02)) * n_hat, r, 2500.0);
    // Slow grains (rolling, sliding: below the cap) and fast ones (above it).
    const double speed = i % 3 == 0 ? 1.0 : 1e-3;
    g.velocity[i] = Vec3(speed * unit(rng), speed * unit(rng), speed * unit(rng));
    g.spin[i] = Vec3(100.0 * speed * unit(rng), 100.0 * speed * unit(rng), 100.0 * speed * unit(rng));
    g.force[i] = Vec3(1e-3 * unit(rng), 1e-3 * unit(rng), 1e-3 * unit(rng));
    g.torque[i] = Vec3(1e-6 * unit(rng), 1e-6 * unit(rng), 1e-6 * unit(rng));
    if (i % 7 != 3) scene.candidates.push_back(static_cast<Index>(i));  // some grains are not candidates
  }
  return scene;
}

void check_against_scalar_law(bool parallel, TangentialLaw tangential) {
  ContactLawParameters law;
  law.friction = 0.4;
  law.tangential = tangential;
  law.tangential_damping_ratio = 2.0;  // so that a kernel ignoring the ratio fails
  law.tangential_stiffness_ratio = 0.4;
  law.viscous_fraction = 0.3;
  const double dt = 2e-6;
  Wall wall = Wall::make_plane(Vec3(1e-3, -2e-3, 3e-3), Vec3(0.3, -0.2, 1.0).normalized(), law);
  wall.drive = WallDrive::velocity;
  wall.velocity = Vec3(0.02, 0.0, -0.001);
  const Grains scene = grains_near(wall, 1003, 17);
  const Particles& before = scene.grains;
  Particles after = before;
  const std::size_t count = scene.candidates.size();
  std::vector<Vec3> on_wall_force(count), on_wall_torque(count);
  const Vec3 reference = wall.reference_point();
  // Histories of every size and direction (the kernel turns them into the tangent plane), some none.
  TangentialHistory history, history_after;
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (std::size_t c = 0; c < count; ++c) {
    const Vec3 h = c % 4 == 0 ? Vec3(Vec3::Zero()) : Vec3(2e-5 * Vec3(unit(rng), unit(rng), unit(rng)));
    history.x.push_back(h.x()), history.y.push_back(h.y()), history.z.push_back(h.z());
  }
  history_after.resize(count);
  PlaneWallInput in = plane_wall_input(wall, scene.candidates, before, dt);
  in.history_before = &history;
  in.history_after = &history_after;
  in.advance = dt;
  const double worst = plane_wall_contacts(in, after.force.data(), after.torque.data(), on_wall_force.data(),
                                           on_wall_torque.data(), parallel);
  double expected_worst = 0.0;
  std::size_t touching = 0, capped = 0;
  std::vector<bool> candidate(before.position.size(), false);
  for (const Index i : scene.candidates) candidate[i] = true;
  for (std::size_t c = 0; c < count; ++c) {
    const Index i = scene.candidates[c];
    const WallProximity near = plane_proximity(wall.plane, before.position[i]);
    const double r = before.radius[i], gap = near.distance - r;
    Vec3 force = before.force[i], torque = before.torque[i], on_force = Vec3::Zero(), on_torque = Vec3::Zero();
    if (gap < 0.0) {
      ++touching;
      const Vec3& n = near.normal;
      const Vec3 u = wall.velocity - (before.velocity[i] + r * before.spin[i].cross(n));
      const PairForce f = evaluate_contact(wall.law, before.mass[i], n, gap, u, 0.0, dt, dt, history.at(c));
      if (tangential == TangentialLaw::spring)
        CHECK((history_after.at(c) - f.history).norm() <= 1e-9 * (1e-12 + f.history.norm()));
      if (std::abs(f.torque_axis.norm() - wall.law.friction * f.elastic_force) < 1e-9 * f.elastic_force) ++capped;
      expected_worst = std::max(expected_worst, -gap / r);
      force += f.force_on_first;
      torque += r * f.torque_axis;
      on_force = -f.force_on_first;
      on_torque = (before.position[i] + r * n - reference).cross(-f.force_on_first);
    }
    // The test's arithmetic may contract to FMAs; 1e-9 of the forces is far below any physics.
    const double scale = 1e-3 + on_force.norm();
    CHECK((after.force[i] - force).norm() <= 1e-9 * scale);
    CHECK((after.torque[i] - torque).norm() <= 1e-9 * (1e-6 + r * on_force.norm()));
    CHECK((on_wall_force[c] - on_force).norm() <= 1e-9 * scale);
    CHECK((on_wall_torque[c] - on_torque).norm() <= 1e-9 * (1e-12 + 0.05 * on_force.norm()));
    if (gap >= 0.0) CHECK((on_wall_force[c].norm() == 0.0 && after.force[i] == before.force[i]));
    if (gap >= 0.0 && tangential == TangentialLaw::spring) CHECK(history_after.at(c).norm() == 0.0);
  }
  for (std::size_t i = 0; i < before.position.size(); ++i)
    if (!candidate[i]) CHECK((after.force[i] == before.force[i] && after.torque[i] == before.torque[i]));
  CHECK(worst == Approx(expected_worst).epsilon(1e-12));
  REQUIRE(touching > 50);  // the scene covers both sides of contact
  REQUIRE(count - touching > 50);
  CHECK(capped > 10);  // and the Coulomb cap
}

}  // namespace

TEST_CASE("the vectorized plane-wall loop gives the scalar grain-wall law grain by grain", "[walls][kernel]") {
  for (const auto& entry : tangential_laws) {  // every registered law
    SECTION(std::string(entry.keyword) + ", one thread") { check_against_scalar_law(false, entry.law); }
    SECTION(std::string(entry.keyword) + ", threads share the candidates") {
      check_against_scalar_law(true, entry.law);
    }
  }
}
