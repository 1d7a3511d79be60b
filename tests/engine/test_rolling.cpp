#include <catch2/catch.hpp>

#include "helpers.hpp"

using namespace pendular;
using namespace pendular::testing;

TEST_CASE("a sphere launched sliding decelerates at mu g, then rolls at 5/7 of its speed", "[friction]") {
  const double radius = 1e-3, mu = 0.4, g = 9.81, v0 = 0.1, k = 1e3;
  const double mass = sphere_mass(radius);
  Particles particles;
  // Resting at its equilibrium overlap m g / k_n, so the normal force starts steady at m g.
  particles.add(Vec3(0, 0, radius - mass * g / k), radius, glass_density);
  particles.velocity[0] = Vec3(v0, 0, 0);
  ContactLawParameters law{k, 0.3, mu};
  SimulationSettings settings;
  settings.time_step = 1e-6;
  settings.skin = 1e-4;
  Simulation sim(std::move(particles), InteractionTable::uniform(law),
                 {Wall::make_plane(Vec3::Zero(), Vec3::UnitZ(), law)}, settings);
  // Sliding lasts t = 2 v0 / (7 mu g) = 7.28 ms: v(t) = v0 - mu g t and R omega = (5/2) mu g t meet at 5/7 v0.
  const double sliding_time = 2 * v0 / (7 * mu * g);
  const auto steps_to = [&](double t) { return static_cast<std::size_t>(t / settings.time_step); };
  sim.run(steps_to(0.2 * sliding_time));
  const double v_a = sim.particles().velocity[0].x(), t_a = sim.time();
  sim.run(steps_to(0.6 * sliding_time));
  const double v_b = sim.particles().velocity[0].x(), t_b = sim.time();
  // Mid-slide deceleration: mu g = 3.924 m/s^2; 0.5 % allows the normal force's weak oscillation.
  CHECK(-(v_b - v_a) / (t_b - t_a) == Approx(mu * g).epsilon(0.005));
  sim.run(steps_to(2.0 * sliding_time));  // well past the onset of rolling
  const auto& p = sim.particles();
  CHECK(p.velocity[0].x() == Approx(5.0 / 7.0 * v0).epsilon(0.005));
  // Rolling without slip: v = omega_y R (omega along +y for motion along +x on a floor below).
  CHECK(p.spin[0].y() * radius == Approx(p.velocity[0].x()).epsilon(1e-3));
}
