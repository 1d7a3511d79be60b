#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "helpers.hpp"

using namespace pendular;
using namespace pendular::testing;

// The tangential laws against what is known in closed form, in the manner of the DEM verification
// benchmark of Chung & Ooi (Granular Matter 13, 2011), test 6: a sphere striking a plane obliquely,
// and a block on an incline (docs/physics.md, "Tangential force").
namespace {

constexpr double radius = 1e-3, k_n = 1e3, mu = 0.4, v_normal = 0.1, dt = 1e-7;

struct Rebound {
  double tangential_velocity;                                               // of the centre, m/s
  double spin_speed;                                                        // R omega_y, m/s
  double normal_velocity;                                                   // m/s, positive away from the plane
  double contact_slip() const { return tangential_velocity - spin_speed; }  // of the contact point
};

// A sphere with no spin approaching the floor z = 0 at v_normal, with tangential speed v_t along x;
// no gravity. Returns its velocities once it has left the plane.
Rebound oblique_impact(double v_t, const ContactLawParameters& law) {
  Particles particles;
  particles.add(Vec3(0, 0, radius + 1e-7), radius, glass_density);
  particles.velocity[0] = Vec3(v_t, 0, -v_normal);
  SimulationSettings settings;
  settings.time_step = dt;
  settings.gravity = Vec3::Zero();
  settings.skin = 0.1 * radius;
  Simulation sim(std::move(particles), InteractionTable::uniform(law),
                 {Wall::make_plane(Vec3::Zero(), Vec3::UnitZ(), law)}, settings);
  // The contact lasts pi / omega = pi sqrt(m / k_n) = 0.32 ms; run until well after it ends.
  sim.run(static_cast<std::size_t>(1e-3 / dt));
  const auto& p = sim.particles();
  REQUIRE(p.position[0].z() > radius);  // it left the plane
  return {p.velocity[0].x(), radius * p.spin[0].y(), p.velocity[0].z()};
}

ContactLawParameters undamped(TangentialLaw tangential) {
  ContactLawParameters law;
  law.normal_stiffness = k_n;
  law.restitution = 1.0;  // no normal damping
  law.friction = mu;
  law.tangential = tangential;
  law.tangential_damping_ratio = 0.0;  // a pure spring: its period equals the normal one (k_t = 2/7 k_n)
  return law;
}

}  // namespace

TEST_CASE("oblique impact, sticking: the spring law reverses the contact point's slip", "[contact_law][tangential]") {
  // Undamped, with k_t / (2/7 m) = k_n / m the tangential spring runs in phase with the normal one,
  // f_t / f_n = (2/7) v_t / v_n stays constant; below mu ((2/7) v_t / v_n = 0.2 < 0.4) the contact
  // sticks throughout and releases after half a period with the slip exactly reversed (Maw et al.'s
  // tangential rebound): slip -v_t, so the centre keeps 3/7 v_t and R omega = 10/7 v_t.
  const double v_t = 0.7 * v_normal;
  const Rebound r = oblique_impact(v_t, undamped(TangentialLaw::spring));
  // Discretization at 3200 steps a contact: well within 1 %.
  CHECK(r.contact_slip() == Approx(-v_t).epsilon(0.01));
  CHECK(r.tangential_velocity == Approx(3.0 / 7.0 * v_t).epsilon(0.01));
  CHECK(r.spin_speed == Approx(10.0 / 7.0 * v_t).epsilon(0.01));
  CHECK(r.normal_velocity == Approx(v_normal).epsilon(0.005));  // e_n = 1
}

TEST_CASE("oblique impact, sticking: the viscous law never reverses the slip", "[contact_law][tangential]") {
  // Without a spring the friction can only bring the slip towards zero (for eta < 1 without
  // overshoot), so the rebound slip keeps the sign of the incoming one: no tangential rebound.
  const double v_t = 0.7 * v_normal;
  const Rebound r = oblique_impact(v_t, undamped(TangentialLaw::viscous));
  CHECK(r.contact_slip() >= -1e-9);
  CHECK(r.contact_slip() < v_t);
}

TEST_CASE("oblique impact, gross sliding: the tangential impulse is mu times the normal one",
          "[contact_law][tangential]") {
  // Far above the sliding limit (v_t / v_n = 10 / (mu (1 + e)) keeps the contact point sliding all
  // through), f_t = mu f_e at every step. The elastic part's impulse is the whole normal impulse
  // m (1 + e) v_n (the dashpot's integrates to gamma_n [delta] = 0 over a contact that starts and ends at
  // zero overlap), so the centre loses mu (1 + e) v_n and gains R omega = (5/2) mu (1 + e) v_n, for
  // either law and with the default damping (e_n = 0.3).
  for (const TangentialLaw tangential : {TangentialLaw::spring, TangentialLaw::viscous}) {
    INFO("tangential law " << keyword_of(tangential));
    ContactLawParameters law;
    law.normal_stiffness = k_n;
    law.friction = mu;
    law.tangential = tangential;
    const double e = law.restitution;
    const double v_t = 10.0 / (mu * (1 + e)) * v_normal;
    const Rebound r = oblique_impact(v_t, law);
    CHECK(r.normal_velocity == Approx(e * v_normal).epsilon(0.01));
    CHECK(v_t - r.tangential_velocity == Approx(mu * (1 + e) * v_normal).epsilon(0.01));
    CHECK(r.spin_speed == Approx(2.5 * mu * (1 + e) * v_normal).epsilon(0.01));
  }
}

namespace {

// A block (a sphere whose rotation is locked: no rolling) resting on a plane tilted by `angle` about
// y, under gravity; returns how far it moved along the slope in `time` from rest at its equilibrium
// overlap.
double slide_on_incline(double angle, TangentialLaw tangential, double time) {
  const Vec3 normal(-std::sin(angle), 0.0, std::cos(angle));
  const double mass = sphere_mass(radius);
  const double overlap = mass * 9.81 * std::cos(angle) / k_n;
  Particles particles;
  particles.add((radius - overlap) * normal, radius, glass_density);
  particles.inverse_inertia[0] = 0.0;  // locked rotation
  ContactLawParameters law;
  law.normal_stiffness = k_n;
  law.friction = mu;
  law.tangential = tangential;
  SimulationSettings settings;
  settings.time_step = 1e-6;
  settings.skin = 0.1 * radius;
  const Vec3 start = particles.position[0];
  Simulation sim(std::move(particles), InteractionTable::uniform(law), {Wall::make_plane(Vec3::Zero(), normal, law)},
                 settings);
  sim.run(static_cast<std::size_t>(time / settings.time_step));
  const Vec3 downslope(-std::cos(angle), 0.0, -std::sin(angle));
  return (sim.particles().position[0] - start).dot(downslope);
}

}  // namespace

TEST_CASE("a block on an incline below atan(mu): the spring holds it, the viscous law lets it creep",
          "[contact_law][tangential]") {
  const double angle = 15.0 * std::numbers::pi / 180.0;  // tan 15 deg = 0.268 < mu = 0.4
  const double time = 0.2;
  const double mass = sphere_mass(radius);
  const double pull = mass * 9.81 * std::sin(angle);  // the weight along the slope, N
  // Spring: it stretches to pull / k_t and stays (the dashpot damps the settling).
  const double spring = slide_on_incline(angle, TangentialLaw::spring, time);
  CHECK(std::abs(spring) < 1.5 * pull / (2.0 / 7.0 * k_n));
  // Viscous: no static friction, so it slides at v = pull / gamma_t for good (gamma_t = eta (2/7) m / dt;
  // against a wall m_eff = m).
  const double gamma_t = ContactLawParameters{}.viscous_fraction * (2.0 / 7.0) * mass / 1e-6;
  const double creep = slide_on_incline(angle, TangentialLaw::viscous, time);
  CHECK(creep == Approx(pull / gamma_t * time).epsilon(0.02));
  CHECK(creep > 20.0 * std::abs(spring));
}

TEST_CASE("a block on an incline above atan(mu) slides at g (sin a - mu cos a) with either law",
          "[contact_law][tangential]") {
  const double angle = 30.0 * std::numbers::pi / 180.0;  // tan 30 deg = 0.577 > mu
  const double time = 0.05;
  const double acceleration = 9.81 * (std::sin(angle) - mu * std::cos(angle));
  for (const TangentialLaw tangential : {TangentialLaw::spring, TangentialLaw::viscous}) {
    INFO("tangential law " << keyword_of(tangential));
    // x = a t^2 / 2, less the spring's stretch (mu f_e / k_t, about 0.1 um) for the spring law.
    CHECK(slide_on_incline(angle, tangential, time) == Approx(0.5 * acceleration * time * time).epsilon(0.01));
  }
}
