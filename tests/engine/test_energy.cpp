#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "engine/observables.hpp"
#include "engine/random.hpp"
#include "engine/scenes/deposition.hpp"
#include "helpers.hpp"

using namespace pendular;
using namespace pendular::testing;

namespace {
const ContactLawParameters elastic_frictionless{1e3, 1.0, 0.0};  // e_n = 1: no damping; mu = 0

struct EnergyError {
  double worst = 0;  // largest |E(t) - E(0)|
  double mean = 0;   // time average of |E(t) - E(0)|: the steadier statistic for a chaotic packing
};

// Energy error over `duration`, relative to the energy that moves through the springs (kinetic plus
// elastic at the start), sampled every 0.05 ms of simulated time whatever dt.
EnergyError energy_error(Simulation sim, double duration) {
  const EnergyBudget start = energy_budget(sim);
  const double dt = sim.settings().time_step;
  const auto steps = static_cast<std::size_t>(std::llround(duration / dt));
  const auto every = static_cast<std::size_t>(std::llround(5e-5 / dt));
  EnergyError error;
  std::size_t samples = 0;
  for (std::size_t s = 1; s <= steps; ++s) {
    sim.step();
    if (s % every != 0) continue;
    const double e = std::abs(energy_budget(sim).total() - start.total());
    error.worst = std::max(error.worst, e);
    error.mean += e;
    ++samples;
  }
  const double scale = start.kinetic() + start.elastic;
  error.worst /= scale;
  error.mean /= scale * static_cast<double>(samples);
  return error;
}

// A dense jostling packing: a bed settled in a periodic box (once, then reused), made elastic and
// frictionless, every grain given a random velocity of about 5 cm/s.
Simulation jostling_bed(double dt, std::uint64_t velocity_seed = 5) {
  const double side = 8e-3;
  SimulationSettings settings = periodic_settings(side, 4e-6);
  static const Particles settled = [&] {
    SimulationSettings settling_settings = settings;
    settling_settings.background_damping = 50;
    const ContactLawParameters dissipative{1e3, 0.3, 0.4};
    Simulation settling(random_grains(80, side, 12e-3, 11), InteractionTable::uniform(dissipative),
                        {Wall::make_plane(Vec3::Zero(), Vec3::UnitZ(), dissipative)}, settling_settings);
    settle(settling, {});
    return settling.particles();
  }();
  Particles bed = settled;
  Random random(velocity_seed);
  for (auto& v : bed.velocity) v = 0.05 * Vec3(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
  for (auto& w : bed.spin) w.setZero();
  settings.time_step = dt;
  return Simulation(std::move(bed), InteractionTable::uniform(elastic_frictionless),
                    {Wall::make_plane(Vec3::Zero(), Vec3::UnitZ(), elastic_frictionless)}, settings);
}
}  // namespace

// Velocity Verlet is symplectic: for a linear spring of frequency omega the energy error stays bounded
// by about (omega dt)^2 / 4 of the energy in the spring and does not drift; it is second order, so
// halving dt divides it by about 4.
TEST_CASE("elastic frictionless collision conserves energy to second order", "[energy]") {
  const double radius = 1e-3;
  const double omega = std::sqrt(1e3 / (0.5 * sphere_mass(radius)));  // 1.38e4 rad/s
  auto run = [&](double dt) {
    Simulation sim = head_on_pair(radius, 0.2, elastic_frictionless, dt);
    return energy_error(std::move(sim), 0.1).worst;  // 1e5 steps at 1e-6 s: one collision, then free flight
  };
  const double coarse = run(1e-6), fine = run(0.5e-6);
  CAPTURE(coarse, fine);
  CHECK(coarse < 0.25 * (omega * 1e-6) * (omega * 1e-6) * 1.5);  // the bound above, with a 50 % margin
  CHECK(coarse / fine == Approx(4.0).margin(0.6));
}

TEST_CASE("elastic frictionless dense packing conserves energy to second order", "[energy]") {
  // The packing is chaotic: each run visits other configurations, so the error of one halving is a
  // noisy ratio, and the slope of log(error) against log(dt) over three halvings (2e-6 s down to
  // 2.5e-7 s) still depends on the realization (1.67 to 2.0 over 0.1 s for four velocity seeds,
  // measured). The order shows in the slope of the log error averaged over four seeds, 0.03 s each.
  const std::vector<std::uint64_t> seeds = {5, 6, 7, 8};
  std::vector<double> log_dt, log_error;
  double error_at_1us = 0;
  for (const double dt : {2e-6, 1e-6, 0.5e-6, 0.25e-6}) {
    double sum = 0.0;
    for (const std::uint64_t seed : seeds) {
      const EnergyError error = energy_error(jostling_bed(dt, seed), 0.03);
      if (dt == 1e-6) error_at_1us = std::max(error_at_1us, error.worst);
      sum += std::log(error.mean);
    }
    log_dt.push_back(std::log(dt));
    log_error.push_back(sum / static_cast<double>(seeds.size()));
  }
  const double n = 4, sx = std::accumulate(log_dt.begin(), log_dt.end(), 0.0),
               sy = std::accumulate(log_error.begin(), log_error.end(), 0.0),
               sxx = std::inner_product(log_dt.begin(), log_dt.end(), log_dt.begin(), 0.0),
               sxy = std::inner_product(log_dt.begin(), log_dt.end(), log_error.begin(), 0.0);
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  CAPTURE(slope, error_at_1us);
  // Second order: slope 2, i.e. about 4x per halving; 1.7 to 2.3 allows the scatter of the average
  // (the four seeds alone give 1.84 to 2.02 over 0.03 s).
  CHECK(slope == Approx(2.0).margin(0.3));
  // Smallest pair 1 mm + 1 mm: omega = 3.9e4 rad/s, (omega dt)^2 / 4 = 3.8e-4 of the energy in one
  // spring at dt = 1e-6 s; the worst error over the run stays below (omega dt)^2.
  const double omega = std::sqrt(1e3 / (0.5 * sphere_mass(0.5e-3)));
  CHECK(error_at_1us < (omega * 1e-6) * (omega * 1e-6));
}

TEST_CASE("integrate, flip velocities, integrate back returns to the start", "[energy][reversibility]") {
  Simulation sim = jostling_bed(1e-6);
  const auto start = sim.particles().position;
  sim.run(5000);
  for (auto& v : sim.particles().velocity) v = -v;
  for (auto& w : sim.particles().spin) w = -w;
  sim.refresh();  // forces at the flipped state (they depend on positions only here)
  sim.run(5000);
  double worst = 0.0;
  for (std::size_t i = 0; i < start.size(); ++i) {
    const Vec3 d = sim.neighbors().frame().wrap(sim.particles().position[i] - start[i]);
    worst = std::max(worst, d.norm());
  }
  // Exact in exact arithmetic; round-off grows with the packing's chaos but stays far below a
  // micrometre (grains move millimetres here).
  CHECK(worst < 1e-9);
}
