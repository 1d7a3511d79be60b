#pragma once
// The paper's protocols in the split-cylinder direct shear cell (docs/physics.md, "Sample preparation" and
// "Direct shear cell"): a fixed lower ring on a floor, an upper ring above it, a rigid lid under a
// constant vertical load. Plain descriptions in, records out through callbacks.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <vector>

#include "engine/bridges.hpp"
#include "engine/scenes/deposition.hpp"
#include "engine/scenes/size_distribution.hpp"
#include "engine/simulation.hpp"

namespace pendular {

struct ShearCellGeometry {
  double diameter = 46e-3;             // m, inner diameter (paper)
  double lower_height = 15e-3;         // m, fixed lower ring; its top is the shear plane
  double upper_sample_height = 10e-3;  // m, sample thickness above the shear plane (paper: about 10 mm)
  double upper_ring_height = 25e-3;    // m, tall enough to hold the loose deposit
  double area() const;
};

struct GrainMaterial {
  SizeDistribution sizes;
  double density = 2500;           // kg/m^3
  ContactLawParameters grain_law;  // k_n, e_n, mu (mu = the shear value; consolidation runs at 0)
  double wall_friction = 0.4;      // grain-wall (the manifests set it; the reproduction uses 0, docs/physics.md)
  LiquidProperties liquid;
};

// Step 1's placement (docs/physics.md, "Sample preparation"). automatic: at random where every grain
// finds a free spot at placement_solid_fraction, else on the lattice.
enum class PlacementMethod { automatic, random, lattice };

struct PreparationSpec {
  ShearCellGeometry geometry;
  GrainMaterial material;
  double water_content = 0;           // w = m_w / m_s
  double consolidation_stress = 300;  // Pa, on the lid while consolidating
  double target_solid_fraction = 0.6;
  double time_step = 1e-6;      // s
  double skin_fraction = 0.05;  // Verlet skin over the number-mean diameter
  std::uint64_t seed = 1;
  std::size_t grains = 0;  // 0: as many as fill the sample height at the target solid fraction
  PlacementMethod placement = PlacementMethod::automatic;
  double placement_solid_fraction = 0.35;  // of the random placement's region
  double deposition_drag = 50;             // 1/s, see SimulationSettings::background_damping
  SettleSettings deposition{1e-4, 2.0, 1e-3};
  double max_consolidation_time = 0.5;  // s
  // The lid lands on the highest grains with the whole load: for soft contacts (k_n = 500 N/m at
  // 300 Pa in a 20 mm cell) that first overlap passes 5 % of a radius before the packing gives way.
  // Consolidation allows this much instead of the engine's default bound (a ramped load was tried:
  // the lid then rests on one column of grains and overlaps grow past any bound; see
  // tests/bench/README.md, speed/accuracy study).
  double consolidation_overlap_bound = 0.10;  // of the smaller radius
  double lid_mass = 0;  // kg; 0: a tenth of the grains' total mass (light enough to follow dilation)
};

// What preparation leaves: the grains at rest under the lid, their bonds, and how it went.
struct PreparedSample {
  Particles particles;
  std::vector<BondRecord> bonds;
  double water_volume = 0;                             // m^3
  double lid_height = 0;                               // m, lid above the floor
  double solid_fraction = 0;                           // between floor and lid
  bool reached_target = false;                         // phi >= target before max_consolidation_time
  double coordination = 0;                             // wet z after consolidation
  AttributionReport attribution;                       // at the attribution step, before consolidation
  double deposition_time = 0, consolidation_time = 0;  // s simulated
};

// Step 1 on its own: the grains above the floor before they fall, in the order drawn.
struct PlacedGrains {
  Particles particles;
  PlacementMethod used = PlacementMethod::random;  // random or lattice
  double top = 0;                                  // m, what the grains fill up to: the deposition's walls reach it
};
// Throws NoFreeSpot (engine/scenes/placement.hpp) when spec.placement is random and a grain finds no spot.
PlacedGrains place_grains(const PreparationSpec& spec);
std::size_t sample_grain_count(const PreparationSpec& spec);  // spec.grains, or those that fill the sample

using PhaseProgress = std::function<void(const char* phase, double simulated_time, double measure)>;

// Where an interrupted preparation stands, at one of its checks: enough to finish it exactly as an
// uninterrupted preparation would.
struct PreparationProgress {
  int phase = 1;  // 1: deposition, 2: consolidation (after the attribution)
  SimulationState simulation;
  double deposition_time = 0;     // s, phase 2 only
  AttributionReport attribution;  // phase 2 only
};

class PreparationInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The dry bed at the end of deposition, at rest: the same for every water content of a sample
// (bonds come after), so one deposition can serve them all.
struct DepositedBed {
  Particles particles;
  double deposition_time = 0;  // s simulated
};

struct PreparationHooks {
  PhaseProgress progress;
  std::function<void(const DepositedBed&)> deposited;  // once the deposition has settled
  std::function<bool()> checkpoint_due;                // asked at every check of either phase
  std::function<void(const PreparationProgress&)> checkpoint;
  std::function<bool()> stop_requested;  // SIGINT/SIGTERM: checkpoint, then PreparationInterrupted
};

// Fig. 16's protocol: the paper's attribution (method 1) on a prepared dry sample, once for each water
// content, each from the same dry state; `skin` is the neighbor list's (m).
std::vector<AttributionReport> attribute_on_dry_sample(const Particles& dry, const ContactLawParameters& grain_law,
                                                       const LiquidProperties& liquid, double skin,
                                                       const std::vector<double>& water_contents);

PreparedSample prepare_sample(const PreparationSpec& spec, const PhaseProgress& progress = {});
// The same with checkpoints, or continued from one (`resume`): the sample is bit for bit the one an
// uninterrupted preparation gives.
// From `bed` (a deposition of the same spec, any water content) instead of depositing: the same
// sample, bit for bit, as depositing again would give.
PreparedSample prepare_sample(const PreparationSpec& spec, const PreparationHooks& hooks,
                              const PreparationProgress* resume = nullptr, const DepositedBed* bed = nullptr);

struct ShearSpec {
  double confining_stress = 300;  // Pa, N / S on the lid
  double velocity = 0.02;         // m/s of the upper ring (the lid rides free on the grains)
  double distance = 5e-3;         // m of shear displacement
  double time_step = 1e-6;        // s
  Redistribution method = Redistribution::global;
  double bond_removal_fraction = 0;  // paper Fig. 17
  std::uint64_t seed = 1;
  double relax_time = 10e-3;  // s under the case's load before the ring moves, at least
  // ... and then on, in windows of 1 ms, until the sample is at rest under the load (two windows in
  // a row with the grains' mean push on the lid within 2 % of it and the lid sinking slower than a
  // quarter of the shear velocity), for at most max_relax_time. Consolidation stops the moment phi
  // reaches its target, and in the paper's cell the lid is then still sinking at 26 mm/s (measured):
  // after the fixed 2 ms the grains pushed the lid 10 % above its load into the shear and the lid
  // check stopped it. "A quarter", not less: with the viscous tangential law (docs/physics.md,
  // "Tangential force") a loaded bed keeps creeping at a few mm/s (the paper's cell still sank at
  // 4 mm/s on average after 0.2 s, with its push within 0.01 % of the load).
  double max_relax_time = 0.2;             // s
  double record_interval = 2e-5;           // m of shear distance between records
  std::vector<double> snapshot_distances;  // m
  double control_volume_half_height = 0;   // m around the shear plane; 0: two mean diameters
  // The run stops (SimulationFault) when the grains' push on the lid, averaged over the last
  // `lid_check_records` records, differs from N / S by more than this fraction. Every quick-profile
  // case stays within 1 % over 10 records; 10 % means the lid no longer carries the load.
  double lid_stress_margin = 0.10;
  // Largest overlap allowed while shearing, of the smaller radius. With static friction (the spring
  // law) a grain wedged between the offset ring's rim edge and the packing below cannot creep out, and
  // carries some 30 times the mean contact force: in the quick cell at 300 Pa, 3 of 5 wet cases went
  // past the engine's 5 % there (5.00001 % and 5.00027 %, tests/bench/README.md). The bound guards
  // against a time step too large for the stiffness, which overshoots far past 10 % within a few steps,
  // so the shear allows what the rest and the consolidation allow.
  double overlap_bound = 0.10;
  std::size_t lid_check_records = 10;
};

// One row of the time series, measured at the walls as the experiments do (docs/physics.md).
struct ShearRecord {
  double time = 0;            // s since the ring started
  double shear_distance = 0;  // m, ring displacement
  double tau = 0;             // Pa, -F_x(grains on the upper ring) / S: the pull on the upper part
  double sigma = 0;           // Pa, N / S + weight of the grains above the shear plane / S
  double lid_height = 0;      // m
  double lid_stress = 0;      // Pa, what the grains push the lid up with, / S (equals N / S at rest)
  double plane_stress = 0;    // Pa, (floor + lower-ring vertical reactions - weight below the plane) / S
  double solid_fraction = 0;
  double kinetic_energy = 0;  // J
  double z_contact_compressive = 0, z_contact_tensile = 0, z_gap = 0;
  double gap_bond_fraction = 0;
  std::array<double, 6> contact_stress{};  // Pa, xx yy zz xy xz yz over the control volume (Eq. stress_tensor)
};

struct ShearSummary {
  std::size_t records = 0;
  std::size_t steps = 0;
  double inertial_number = 0;  // I = gamma_dot <d> sqrt(rho_s / sigma), gamma_dot = v / (10 <d>)
  std::size_t bonds_removed = 0;
  // Means over the last 1 ms window of the relaxation, before the ring moves (Pa).
  double rest_sigma = 0, rest_plane_stress = 0, rest_lid_stress = 0;
  double rest_ring_stress = 0;  // Pa, the upper ring's vertical friction on the grains above the plane, / S
  // Pa, the window's change of all the grains' upward momentum over its duration, / S: what keeps
  // plane + ring = lid + W_above / S + this an identity while the packing still settles.
  double rest_momentum_rate_stress = 0;
  double relaxation_time = 0;  // s, under the load before the ring moved
  bool came_to_rest = false;   // the rest criterion was met within max_relax_time
};

// Where a shear run stands between two steps: enough to continue it bit for bit.
struct ShearProgress {
  SimulationState simulation;
  double next_record = 0;  // m of shear distance
  std::size_t next_snapshot = 0;
  Vec3 ring_start = Vec3::Zero();  // ring displacement when it started to move
  double start_time = 0;           // s, simulation time when it started to move
  std::size_t first_step = 0;
  ShearSummary summary;
  std::vector<double> recent_lid_stress;  // Pa, the lid-load check's window, oldest first
};

// Thrown when `stop_requested` said so; the last checkpoint was written just before.
class ShearInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ShearHooks {
  std::function<void(const ShearRecord&)> record;
  std::function<void(const Simulation&, double shear_distance)> snapshot;
  std::function<void(double shear_distance, double tau)> progress;
  std::function<bool()> checkpoint_due;                  // asked between steps
  std::function<void(const ShearProgress&)> checkpoint;  // writes it
  std::function<bool()> stop_requested;                  // SIGINT/SIGTERM: checkpoint, then ShearInterrupted
};

// Builds the cell around a prepared sample, relaxes it under the case's load, then shears; or, with
// `resume`, continues a run from its checkpoint (records and snapshots already delivered are not repeated).
ShearSummary run_shear(const PreparedSample& sample, const PreparationSpec& preparation, const ShearSpec& spec,
                       const ShearHooks& hooks, const ShearProgress* resume = nullptr);

// Eq. stress_tensor over pairs whose branch midpoint lies in |z - z0| < half_height: 1/V sum f_i l_j.
std::array<double, 6> contact_stress(const Simulation& simulation, double z0, double half_height, double radius);

}  // namespace pendular
