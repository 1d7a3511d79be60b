#pragma once
// The time loop: velocity Verlet over grains and walls, forces from the neighbor list. The parts it
// steps have their own types: the pair kernel (engine/pair_kernel.hpp), the grain-wall contacts
// (engine/wall_contacts.hpp) and the liquid bonds' lifecycle (engine/bridges.hpp).
#include <array>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/bridges.hpp"
#include "engine/contact/model.hpp"
#include "engine/grain_shares.hpp"
#include "engine/integration.hpp"
#include "engine/neighbors.hpp"
#include "engine/pair_kernel.hpp"
#include "engine/particles.hpp"
#include "engine/wall_contacts.hpp"
#include "engine/walls.hpp"

namespace pendular {

// Grain-grain laws for every pair of materials (symmetric, row-major materials x materials).
struct InteractionTable {
  int materials = 1;
  std::vector<ContactLawParameters> parameters{ContactLawParameters{}};

  static InteractionTable uniform(const ContactLawParameters& law) { return {1, {law}}; }
  const ContactLawParameters& between(int a, int b) const { return parameters[a * materials + b]; }
};

struct SimulationSettings {
  double time_step = 1e-6;               // s (paper)
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);  // m/s^2
  double skin = 1e-4;                    // m, Verlet skin
  double reach = 0.0;                    // m, interaction range beyond contact (bridges)
  std::array<bool, 2> periodic = {false, false};
  Box periodic_box;
  double overlap_bound = 0.05;  // largest overlap allowed, as a fraction of the smaller radius
  // Drag -c m v on every grain, 1/s. Zero in every measured run; preparation uses it to cap the
  // speed of falling grains (terminal speed g / c) so impacts stay within the overlap bound.
  double background_damping = 0.0;
  // Loops over fewer grains than this run on one thread: a parallel region costs more than it saves.
  std::size_t min_parallel_grains = 1000;
  // Check bonds + free liquid = V_w (relative 1e-12) every this many steps (0: never): every step in
  // debug builds, every 100 in release builds (an O(N + bonds) sum; lost liquid stays lost, so a
  // later check still catches it, at most 99 steps late).
#ifdef NDEBUG
  std::size_t liquid_check_interval = 100;
#else
  std::size_t liquid_check_interval = 1;
#endif
};

// Why a run stopped: the step, the grains involved and the likely cause, never a silent NaN.
class SimulationFault : public std::runtime_error {
 public:
  SimulationFault(std::size_t step, std::vector<Index> particles, const std::string& what)
      : std::runtime_error(what), step_(step), particles_(std::move(particles)) {}
  std::size_t step() const { return step_; }
  const std::vector<Index>& particles() const { return particles_; }

 private:
  std::size_t step_;
  std::vector<Index> particles_;
};

// The spring law's tangential history of one contact (docs/physics.md, "Tangential force"), by the
// grains it joins, so that it outlives neighbor-list rebuilds and goes into checkpoints (a wall's
// contacts: WallHistoryRecord, engine/wall_contacts.hpp).
struct PairHistoryRecord {
  Index i = 0, j = 0;           // grains, i < j
  Vec3 history = Vec3::Zero();  // m
};

// Everything a run needs to continue bit for bit from where it was captured (a checkpoint): the
// grains with their forces, the walls with their measured loads, the clock, the settings that evolve
// (reach), the neighbor list's reference positions (so rebuilds happen on the same steps, which
// matters for method 1's re-attribution), the contacts' tangential histories and the liquid state.
struct SimulationState {
  Particles particles;
  std::vector<Wall> walls;
  SimulationSettings settings;
  double time = 0;
  std::size_t steps = 0;
  bool force_rebuild = false;
  std::vector<Vec3> reference_positions;
  std::vector<PairHistoryRecord> pair_history;
  std::vector<WallHistoryRecord> wall_history;
  bool wet = false;
  LiquidProperties liquid;
  Redistribution method = Redistribution::global;
  double water_volume = 0;
  std::vector<BondRecord> bonds;
};

// Wall time spent in each phase of the step, seconds.
struct PhaseTimes {
  double neighbors = 0;
  double forces = 0;
  double integration = 0;
};

class Simulation {
 public:
  Simulation(Particles particles, InteractionTable interactions, std::vector<Wall> walls, SimulationSettings settings);
  // Continues a captured run: the next step() is the step the original would have taken.
  Simulation(const SimulationState& state, InteractionTable interactions);
  SimulationState capture() const;

  // One velocity Verlet step: half kick, drift, (rebuild), forces, half kick.
  void step();
  // Bonds + free liquid against the water volume (relative 1e-12); throws SimulationFault naming a
  // grain or bond with a negative volume when there is one. step() calls it every liquid_check_interval.
  void check_liquid() const;
  void run(std::size_t steps);

  Particles& particles() { return particles_; }
  const Particles& particles() const { return particles_; }
  std::vector<Wall>& walls() { return walls_; }
  const std::vector<Wall>& walls() const { return walls_; }
  const NeighborList& neighbors() const { return neighbors_; }
  const SimulationSettings& settings() const { return settings_; }
  const InteractionTable& interactions() const { return interactions_; }
  const PhaseTimes& phase_times() const { return times_; }
  void reset_phase_times() { times_ = {}; }
  double time() const { return time_; }
  std::size_t step_count() const { return steps_; }
  double time_step_guide() const;

  // Changes mu of every grain-grain law (consolidation runs frictionless, shear with mu = 0.4).
  void set_grain_friction(double friction);
  void set_time_step(double dt) { settings_.time_step = dt; }
  // The tangential law of every grain-grain contact (walls have their own, Wall::law).
  TangentialLaw tangential_law() const { return laws_.front().tangential; }
  // The spring law's histories of the contacts that carry one (non-zero), by pair and by wall.
  std::vector<PairHistoryRecord> pair_history_records() const;
  std::vector<WallHistoryRecord> wall_history_records() const;
  // Settings that may change between steps (time step, drag, overlap bound); the geometry ones
  // (skin, reach, periodicity) take effect at the next neighbor-list build.
  SimulationSettings& settings_mut() { return settings_; }
  // Forces must be recomputed after grains are edited from outside (placement, reordering).
  void refresh();

  // Wets the current configuration: attributes `water_volume` (m^3) to bonds (the paper's initial
  // distribution) and keeps it, redistributed by `method`, for the rest of the run.
  AttributionReport wet(double water_volume, const LiquidProperties& liquid, Redistribution method);
  // Restores stored bonds (grain pairs and volumes; free liquid is in the particles) with the given
  // water volume; throws if liquid is not conserved by what is restored.
  void restore_liquid(double water_volume, const LiquidProperties& liquid, Redistribution method,
                      const std::vector<BondRecord>& bonds);
  std::vector<BondRecord> bond_records() const;
  // Paper Fig. 17: removes a fraction of the bonds at random, their liquid kept on their grains.
  std::size_t remove_bonds_at_random(double fraction, std::uint64_t seed);
  bool is_wet() const { return liquid_.has_value(); }
  const LiquidBridges* liquid() const { return liquid_ ? &*liquid_ : nullptr; }
  // The attribution of the last global (re)distribution.
  const AttributionReport& last_attribution() const { return last_attribution_; }

  // Per pair of the current neighbor list, from the last force evaluation.
  std::span<const double> pair_normal_force() const { return pair_.normal_force; }
  Vec3 pair_force(std::size_t pair) const { return pair_.force(pair); }  // on the pair's owner, N

 private:
  // `bonded_before`: the grain pairs that held a bond before this rebuild (global_from_contacts's
  // candidates besides the contacts); null: the current list's bonds.
  void rebuild_neighbors(const std::vector<BondRecord>* bonded_before = nullptr);
  void compute_pair_damping();
  // `advance`: the time the tangential histories move on by (the time step inside step(), 0 for a
  // re-evaluation, which leaves them as they were); `kick_half_dt` > 0: then the grains' half kick
  // v += h f / m (step()'s closing one), each thread on the grains whose forces it summed.
  void compute_forces(double advance = 0.0, double kick_half_dt = 0.0);
  void restore_histories(const std::vector<PairHistoryRecord>& pairs, const std::vector<WallHistoryRecord>& walls);
  template <bool Wet>
  void accumulate_forces(double kick_half_dt);
  GrainShares* thread_shares();
  PairKernelInput pair_kernel_input();
  GrainSumInput grain_sum_input() const;
  void sync_law_columns();
  void attribute_with_enough_reach(const std::vector<BondRecord>* bonded_before = nullptr);
  void finish_wall_forces();
  GrainColumns grain_columns();
  void kick_walls(double half_dt);
  // Half kick, drift and the checks on the new positions in one pass; returns the largest
  // displacement since the last neighbor-list build.
  double kick_and_drift(double dt);
  void check_finite() const;
  void sync_seams();
  [[noreturn]] void report_overlap() const;

  Particles particles_;
  InteractionTable interactions_;
  std::vector<ContactLaw> laws_;
  std::vector<Wall> walls_;
  SimulationSettings settings_;
  NeighborList neighbors_;
  WallContacts wall_contacts_;
  PairLawColumns law_columns_;
  PairColumns pair_;                   // what each listed pair exerted at the last evaluation
  std::vector<double> grain_records_;  // each grain's near pair sums (GrainSums; scratch)
  GrainShares shares_;                 // the threads' grains, balanced by their busy time
  FarPairs far_pairs_;                 // of the current list
  std::size_t far_pairs_build_ = static_cast<std::size_t>(-1);
  std::vector<double> pair_damping_;             // gamma_n of each listed pair, fixed between builds
  std::vector<double> pair_tangential_damping_;  // gamma_t of each listed pair, fixed between builds
  double damping_time_step_ = 0;                 // the time step gamma_t was computed for (viscous law: eta m_t / dt)
  // Spring law: the pairs' histories as of the last step and the ones the evaluation in progress
  // writes; a step's evaluation makes them the current ones.
  TangentialHistory pair_history_, pair_history_next_;
  double advance_ = 0;
  std::vector<Index> pair_law_;  // each listed pair's law, fixed between builds
  std::optional<LiquidBridges> liquid_;
  AttributionReport last_attribution_;
  BondEvents bond_events_;
  bool force_rebuild_ = false;
  PhaseTimes times_;
  double time_ = 0;
  std::size_t steps_ = 0;
};

}  // namespace pendular
