#pragma once
// A simulation's full state in an HDF5 group, for checkpoints: what Simulation(state) needs to
// continue bit for bit (doubles are stored as they are, no rounding).
#include "engine/simulation.hpp"
#include "store/hdf5_file.hpp"

namespace pendular::store {

void write_state(const Group& group, const SimulationState& state);

// Bonds as `bond_pairs` (B x 2 grain indices) and `bond_volume` (m^3): shared by states and samples.
// Read back, every grain index is below `grains` (else an IntegrityError naming file and dataset).
void write_bonds(const Group& group, const std::vector<BondRecord>& bonds);
std::vector<BondRecord> read_bonds(const Group& group, std::size_t grains);
// `density` rebuilds masses and inertia exactly as Particles::add computed them; `materials` is the
// interaction table's material count that every grain's material index must be below. Every table's
// rows and every index (grain, wall, seam partner, material) is checked against the state's own
// counts, and every enum or flag against its range: IntegrityError naming the file and the dataset.
SimulationState read_state(const Group& group, double density, int materials);

}  // namespace pendular::store
