#pragma once
// A simulation's full state in an HDF5 group, for checkpoints: what Simulation(state) needs to
// continue bit for bit (doubles are stored as they are, no rounding).
#include "engine/simulation.hpp"
#include "store/hdf5_file.hpp"

namespace pendular::store {

void write_state(const Group& group, const SimulationState& state);

// Bonds as `bond_pairs` (B x 2 grain indices) and `bond_volume` (m^3): shared by states and samples.
void write_bonds(const Group& group, const std::vector<BondRecord>& bonds);
std::vector<BondRecord> read_bonds(const Group& group);
// `density` rebuilds masses and inertia exactly as Particles::add computed them.
SimulationState read_state(const Group& group, double density);

}  // namespace pendular::store
