#pragma once
#include <cmath>
// Deposition under gravity until the kinetic energy is negligible (docs/physics.md, preparation step 2).
#include <functional>

#include "engine/simulation.hpp"

namespace pendular {

struct SettleSettings {
  // Settled when translational kinetic energy (grains and moving walls) / (total weight x mean diameter) falls below
  // this: 1e-5 means grains moving at about 0.6 mm/s for millimetre grains. With the viscous tangential law (no static
  // friction) a frictional bed under gravity creeps at a fraction of a mm/s for a long time, so a much lower target
  // would never be reached with it.
  double kinetic_energy_ratio = 1e-5;
  double max_time = 1.0;         // s of simulated time before giving up
  double check_interval = 1e-3;  // s between checks
};

struct SettleReport {
  bool settled = false;
  double time = 0;  // s simulated
  std::size_t steps = 0;
  double kinetic_energy_ratio = 0;
};

// Called at every check with the simulated time so far and the current kinetic energy ratio.
using SettleProgress = std::function<void(double time, double kinetic_energy_ratio)>;

double kinetic_energy_ratio(const Simulation& simulation);
// `start`: the simulated time the settling began, for a run resumed part way (NaN: now).
SettleReport settle(Simulation& simulation, const SettleSettings& settings, const SettleProgress& progress = {},
                    double start = std::nan(""));

}  // namespace pendular
