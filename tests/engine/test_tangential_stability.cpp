#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "engine/observables.hpp"
#include "engine/scenes/deposition.hpp"
#include "helpers.hpp"

using namespace pendular;
using namespace pendular::testing;

// The viscous tangential law is explicit in gamma_t: gamma_t = eta m_t / dt with m_t = (2/7) m_eff.
// For one pair the slip obeys u' = u (1 - eta) per step: it reverses sign every step beyond eta = 1
// and grows beyond 2. In a packing the Coulomb cap bounds what grows, so nothing blows up (a kicked
// bed calms down at every eta up to 2.5, measured), and what eta sets is how still a loaded bed can
// be: too small and it creeps (no static friction: the slip is f_t / gamma_t), beyond about 1 the
// sticking contacts chatter. Measured on this bed (kinetic energy over weight x <d>, mean of the
// last 1000 of 5000 steps): eta 0.05: 1.4e-4, 0.1: 3.9e-5, 0.25: 7.9e-6, 0.5: 2.1e-6, 0.75: 1.16e-6,
// 1: 1.17e-6, 1.5: 1.56e-6, 2.5: 1.56e-6. The default (0.5, engine/contact/parameters.hpp) is half the
// chatter's onset, within a factor 2 of the stillest.
namespace {

// A frictional bed of 250 grains settled at rest in a periodic box (with the spring law, which comes
// to rest), once for all calls.
const Particles& resting_bed() {
  static const Particles bed = [] {
    const double side = 10e-3;
    SimulationSettings settings = periodic_settings(side, 2e-6);
    settings.background_damping = 50;
    const ContactLawParameters law{1e3, 0.3, 0.4};
    Simulation sim(random_grains(250, side, 12e-3, 31), InteractionTable::uniform(law),
                   {Wall::make_plane(Vec3::Zero(), Vec3::UnitZ(), law)}, settings);
    SettleSettings rest;
    rest.kinetic_energy_ratio = 1e-9;
    rest.max_time = 0.6;
    settle(sim, rest);
    return sim.particles();
  }();
  return bed;
}

// The bed run `steps` under gravity with the viscous law at this eta and no drag: the mean over the
// last fifth of the steps of kinetic_energy_ratio.
double resting_energy(double eta, std::size_t steps) {
  SimulationSettings settings = periodic_settings(10e-3, 2e-6);
  ContactLawParameters law{1e3, 0.3, 0.4};
  law.tangential = TangentialLaw::viscous;
  law.viscous_fraction = eta;
  Simulation sim(resting_bed(), InteractionTable::uniform(law), {Wall::make_plane(Vec3::Zero(), Vec3::UnitZ(), law)},
                 settings);
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t s = 0; s < steps; ++s) {
    sim.step();
    if (5 * s >= 4 * steps) sum += kinetic_energy_ratio(sim), ++count;
  }
  return sum / static_cast<double>(count);
}

}  // namespace

TEST_CASE("the viscous law's default eta is half its chatter onset in a packing",
          "[contact_law][tangential][stability]") {
  const double fallback = ContactLawParameters{}.viscous_fraction;
  REQUIRE(fallback == 0.5);
  const double creeping = resting_energy(0.1, 5000), chosen = resting_energy(fallback, 5000),
               onset = resting_energy(1.0, 5000), chattering = resting_energy(2.5, 5000);
  INFO("eta 0.1: " << creeping << ", 0.5: " << chosen << ", 1: " << onset << ", 2.5: " << chattering);
  CHECK(creeping > 5.0 * chosen);   // too small an eta creeps
  CHECK(chattering > 1.2 * onset);  // beyond 1 the sticking contacts chatter
  CHECK(chosen < 2.0 * onset);      // the default is within a factor 2 of the stillest
}
