#pragma once
// What can be measured from a state without changing it.
#include "engine/simulation.hpp"

namespace pendular {

struct EnergyBudget {
  double translational = 0;  // J
  double rotational = 0;     // J
  double elastic = 0;        // J, 1/2 k_n overlap^2 over grain pairs and grain-wall contacts
  double gravitational = 0;  // J, -m g.x
  double walls = 0;          // J, kinetic energy of the force-controlled walls (the lid)
  double total() const { return translational + rotational + elastic + gravitational + walls; }
  double kinetic() const { return translational + rotational + walls; }
};

EnergyBudget energy_budget(const Simulation& simulation);

// Touching grain pairs (delta_n < 0) per grain: 2 x contacts / grains.
double contacts_per_particle(const Simulation& simulation);

}  // namespace pendular
