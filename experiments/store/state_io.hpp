#pragma once
// A simulation's full state in an HDF5 group, for checkpoints: what Simulation(state) needs to
// continue bit for bit (doubles are stored as they are, no rounding).
#include "engine/simulation.hpp"
#include "experiments/store/hdf5_file.hpp"

namespace pendular::store {

void write_state(const Group& group, const SimulationState& state);
// `density` rebuilds masses and inertia exactly as Particles::add computed them.
SimulationState read_state(const Group& group, double density);

}  // namespace pendular::store
