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
// The kinetic terms alone (translational, rotational, walls; the others 0), the same sums as
// energy_budget's without its pass over the contacts: what the run's records and rest checks read.
EnergyBudget kinetic_energies(const Simulation& simulation);

// Touching grain pairs (delta_n < 0) per grain: 2 x contacts / grains.
double contacts_per_particle(const Simulation& simulation);

// Liquid bonds by class (paper Fig. 6-7 and 12): in contact with f_n > 0, in contact with f_n < 0,
// across a gap; per grain, z = z^{c+} + z^{c-} + z^-. Uses the forces of the last step.
struct BondCounts {
  std::size_t compressive_contacts = 0;  // delta_n <= 0, f_n > 0
  std::size_t tensile_contacts = 0;      // delta_n <= 0, f_n <= 0
  std::size_t gap_bonds = 0;             // delta_n > 0
  double z_contact_compressive = 0;      // z^{c+}
  double z_contact_tensile = 0;          // z^{c-}
  double z_gap = 0;                      // z^-
  double z() const { return z_contact_compressive + z_contact_tensile + z_gap; }
  std::size_t bonds() const { return compressive_contacts + tensile_contacts + gap_bonds; }
  double gap_fraction() const { return bonds() ? static_cast<double>(gap_bonds) / static_cast<double>(bonds()) : 0.0; }
};
BondCounts bond_counts(const Simulation& simulation);

// The pairs a snapshot keeps: every neighbor pair that touches (delta_n < 0) or holds a liquid bond,
// in neighbor-list order, with the forces of the last step.
struct PairState {
  Index first = 0, second = 0;
  double gap = 0;                      // delta_n, m (negative = overlap)
  double bond_volume = 0;              // m^3, 0 = dry contact
  double normal_force = 0;             // N, positive in compression
  Vec3 force_on_first = Vec3::Zero();  // N
};
std::vector<PairState> touching_or_bonded_pairs(const Simulation& simulation);

}  // namespace pendular
