#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>

#include "engine/contact/model.hpp"
#include "helpers.hpp"

using namespace pendular;
using namespace pendular::testing;

namespace {
struct CollisionOutcome {
  double restitution = 0;
  double duration = 0;
};

CollisionOutcome collide(double restitution, double dt) {
  const double radius = 1e-3, closing = 0.2;
  Simulation sim = head_on_pair(radius, closing, {1e3, restitution, 0.4}, dt);
  std::size_t contact_steps = 0;
  bool touched = false;
  for (int s = 0; s < 20000; ++s) {
    sim.step();
    const auto& x = sim.particles().position;
    const bool touching = (x[1] - x[0]).norm() < 2 * radius;
    if (touching) ++contact_steps, touched = true;
    if (touched && !touching) break;
  }
  const auto& v = sim.particles().velocity;
  return {(v[1].x() - v[0].x()) / closing, static_cast<double>(contact_steps) * dt};
}
}  // namespace

TEST_CASE("head-on collision restores e_n and lasts pi / omega_d", "[collision]") {
  const double radius = 1e-3, k = 1e3;
  const double m_eff = 0.5 * sphere_mass(radius);  // 5.236e-6 kg
  const double dt = 1e-6;                          // about 1/230 of the contact time
  for (const double e : {0.1, 0.5, 0.9}) {
    CAPTURE(e);
    const CollisionOutcome out = collide(e, dt);
    // The spring-dashpot ends its contact at zero overlap, where the rebound ratio is exactly e;
    // the 1 % band covers the O(dt / t_c) error of the step where the dashpot switches on.
    CHECK(out.restitution == Approx(e).epsilon(0.01));
    // Damped oscillator: omega_0 = sqrt(k / m_eff), zeta = |ln e| / sqrt(pi^2 + ln^2 e),
    // contact time pi / (omega_0 sqrt(1 - zeta^2)); counted in whole steps, so within 2 dt.
    const double omega0 = std::sqrt(k / m_eff);
    const double zeta = 0.5 * damping_factor_for_restitution(e);
    const double expected = std::numbers::pi / (omega0 * std::sqrt(1 - zeta * zeta));
    CHECK(std::abs(out.duration - expected) <= 2 * dt);
  }
}

TEST_CASE("an overlap beyond the bound stops the run with the culprits", "[collision][fault]") {
  // 20 m/s into a 1e3 N/m spring: the peak overlap would be v sqrt(m_eff/k) = 1.4 mm, far beyond 5 % of R.
  Simulation sim = head_on_pair(1e-3, 20.0, {1e3, 0.3, 0.4}, 1e-6);
  try {
    sim.run(2000);
    FAIL("no fault raised");
  } catch (const SimulationFault& fault) {
    CHECK(fault.particles() == std::vector<Index>{0, 1});
    CHECK_THAT(fault.what(), Catch::Contains("overlap") && Catch::Contains("bound"));
  }
}

TEST_CASE("a non-finite velocity stops the run at once", "[collision][fault]") {
  Simulation sim = head_on_pair(1e-3, 0.1, {1e3, 0.3, 0.4}, 1e-6);
  sim.particles().velocity[1].x() = std::numeric_limits<double>::quiet_NaN();
  try {
    sim.step();
    FAIL("no fault raised");
  } catch (const SimulationFault& fault) {
    CHECK(fault.particles() == std::vector<Index>{1});
    CHECK(fault.step() == 0);
    CHECK_THAT(fault.what(), Catch::Contains("non-finite"));
  }
}

TEST_CASE("a time step far above the guide is named as the likely cause", "[collision][fault]") {
  // dt = 2e-4 s is 25 times the guide (8e-6 s for 1 mm grains): the pair overshoots into deep overlap.
  Simulation sim = head_on_pair(1e-3, 0.5, {1e3, 0.3, 0.4}, 2e-4);
  REQUIRE_THROWS_WITH(sim.run(100), Catch::Contains("stability guide"));
}

TEST_CASE("a wider skin asked for between steps does not delay the next rebuild", "[collision][neighbors]") {
  // Two grains 0.3 mm apart, beyond the 0.1 mm skin: not listed at the build. The skin then asked
  // for (10 mm) applies from the next build; the rebuild must still come when a grain has moved half
  // the skin the list was built with, or the pair is listed only after the grains have passed through
  // each other (they meet after 1.5 ms, each having moved 0.15 mm).
  const double radius = 1e-3;
  Particles particles;
  particles.add(Vec3(0, 0, 0), radius, glass_density);
  particles.add(Vec3(2.0 * radius + 3e-4, 0, 0), radius, glass_density);
  particles.velocity[0] = Vec3(0.1, 0, 0);
  particles.velocity[1] = Vec3(-0.1, 0, 0);
  SimulationSettings settings;
  settings.time_step = 1e-6;
  settings.gravity = Vec3::Zero();
  settings.skin = 0.1 * radius;
  Simulation sim(std::move(particles), InteractionTable::uniform({1e3, 0.9, 0.4}), {}, settings);
  REQUIRE(sim.neighbors().pair_count() == 0);
  sim.settings_mut().skin = 10 * radius;
  sim.run(4000);
  CHECK(sim.particles().velocity[0].x() < 0.0);  // bounced back
  CHECK(sim.particles().velocity[1].x() > 0.0);
}
