#pragma once
// The grain-grain contact model (engine/contact/model.hpp) evaluated over every listed pair in one loop
// that the compiler vectorizes (docs/physics.md, "Contact law"): pairs in SIMD lanes, branches as masks, the
// results in columns, one per component. Compiled with -ffp-contract=off: the vector body and its scalar remainder then
// give the same bits for every pair, so results do not depend on where a thread's share of pairs starts. In wet runs
// the same loop adds the bonds' capillary force (Eq. cohesion-law) to each pair.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "engine/contact/parameters.hpp"
#include "engine/grain_shares.hpp"
#include "engine/neighbors.hpp"
#include "engine/types.hpp"

namespace pendular {

// What each listed pair exerted at the last evaluation, one column per component.
struct PairColumns {
  std::vector<double> force_x, force_y, force_z;  // on the owner; the partner gets the opposite, N
  std::vector<double> axis_x, axis_y, axis_z;     // n x f_t: torque = radius x this, on both grains
  std::vector<double> normal_force;               // f_n, positive in compression, N
  std::vector<double> gap;                        // delta_n, m (negative = overlap)

  void resize(std::size_t pairs);
  Vec3 force(std::size_t p) const { return {force_x[p], force_y[p], force_z[p]}; }
  Vec3 torque_axis(std::size_t p) const { return {axis_x[p], axis_y[p], axis_z[p]}; }
};

// The pair laws by index (material_i * materials + material_j), as columns the kernel gathers from.
struct PairLawColumns {
  std::vector<double> stiffness, friction, tangential_stiffness, inverse_tangential_stiffness;
};

// The spring law's tangential history by pair (or by wall candidate), m, one column per component.
struct TangentialHistory {
  std::vector<double> x, y, z;
  void resize(std::size_t n) { x.resize(n), y.resize(n), z.resize(n); }
  void assign_zero(std::size_t n) { x.assign(n, 0.0), y.assign(n, 0.0), z.assign(n, 0.0); }
  std::size_t size() const { return x.size(); }
  Vec3 at(std::size_t p) const { return {x[p], y[p], z[p]}; }
  void set(std::size_t p, const Vec3& h) { x[p] = h.x(), y[p] = h.y(), z[p] = h.z(); }
};

// A kernel's view of the histories it reads and writes: raw columns (null for a law without history),
// so that the loops hold plain pointers.
struct HistoryColumns {
  const double *x_in = nullptr, *y_in = nullptr, *z_in = nullptr;
  double *x_out = nullptr, *y_out = nullptr, *z_out = nullptr;
  HistoryColumns() = default;
  HistoryColumns(bool has_history, const TangentialHistory* before, TangentialHistory* after) {
    if (!has_history) return;
    x_in = before->x.data(), y_in = before->y.data(), z_in = before->z.data();
    x_out = after->x.data(), y_out = after->y.data(), z_out = after->z.data();
  }
};

// The bonds' law coefficients by pair (engine/bridges.hpp, CapillaryColumns) and their volumes.
struct CapillaryInput {
  const double* volume = nullptr;  // m^3; 0 = no bond
  const double* scaled_exp_b = nullptr;
  const double* scaled_c = nullptr;
  const double* decay = nullptr;
  const double* rupture_gap = nullptr;
};

struct PairKernelInput {
  const Vec3* position = nullptr;
  const Vec3* velocity = nullptr;
  const Vec3* spin = nullptr;
  const double* radius = nullptr;
  const Index* owner = nullptr;
  const Index* partner = nullptr;
  const double* damping = nullptr;             // gamma_n of each pair
  const double* tangential_damping = nullptr;  // gamma_t of each pair
  const Index* law = nullptr;                  // index into the law columns, per pair
  const PairLawColumns* laws = nullptr;
  TangentialLaw tangential = TangentialLaw::spring;  // one for every pair
  // Spring law: the history before (read) and after (written) this evaluation, and the time it
  // advances by (the time step in a step; 0 re-evaluates without moving it on).
  const TangentialHistory* history_before = nullptr;
  TangentialHistory* history_after = nullptr;
  double advance = 0.0;
  PeriodicFrame frame;
  double overlap_bound = 0.05;            // fraction of the smaller radius
  const CapillaryInput* bonds = nullptr;  // wet runs: the bonds by pair; null: dry
  std::size_t pairs = 0;
};

// What one evaluation found besides the columns.
struct PairOutcome {
  double worst_excess = -1.0;  // the largest overlap beyond the bound, m (> 0: some pair is past it)
  std::size_t stretched = 0;   // bonded pairs beyond their rupture distance (the caller breaks them)
};

// Fills `out` (sized to the pairs) with the force of every pair: the contact model (zero where the pair
// does not touch; the spring law writes each pair's history to history_after) plus, with `in.bonds`, Eq. cohesion-law's
// attraction along the normal for every bonded pair within its rupture distance, in contact or across a gap. Threads
// share the pairs when `parallel`; each pair's result is the same either way.
PairOutcome evaluate_pair_contacts(const PairKernelInput& in, PairColumns& out, bool parallel);

// The same for the pairs [begin, end) only, on the calling thread (same bits pair by pair): one
// thread evaluates a piece at a time and sums it while it is still in cache (GrainSums::add_near).
PairOutcome evaluate_pair_contacts(const PairKernelInput& in, PairColumns& out, std::size_t begin, std::size_t end);

struct FarPairs;

// What the per-grain sums read besides the pair columns.
struct GrainSumInput {
  const Index* first = nullptr;  // the neighbor list's rows (pairs owned by each grain)
  const Index* owner = nullptr;  // of each pair
  const Index* partner = nullptr;
  const Index* incoming_first = nullptr;  // and, per grain, the pairs where it is the partner
  const Index* incoming_pair = nullptr;
  const FarPairs* far = nullptr;  // built from the above (GrainSums reads these)
  const double* mass = nullptr;
  const double* radius = nullptr;
  const Vec3* velocity = nullptr;
  const Vec3* applied_force = nullptr;
  Vec3 gravity = Vec3::Zero();
  double drag = 0.0;  // background damping, 1/s
  std::size_t grains = 0;
};

// force_i = m_i (g - drag v_i) + applied_i + the pairs' sum (+f as owner, -f as partner) and
// torque_i = r_i (the pairs' axes). The grains are cut into blocks of `grain_block` (engine/grain_shares.hpp),
// a constant, and for grain i of block B the pairs' sum is far_i + near_i, both from 0 in pair order: near_i over
// the pairs i owns and those naming i as partner whose owner lies in B, far_i over those whose owner
// lies in an earlier block. The order of every addition then depends on the blocks alone, not on the
// threads nor on which thread took which block, so any schedule gives the same bits.

// The far pairs of every grain, from the neighbor list's incoming lists (built once a list): per
// grain, those naming it as partner whose owner lies in an earlier block, in pair order; per block,
// the lowest block that owns one of its grains' far pairs (the block itself when none).
struct FarPairs {
  std::vector<Index> first;  // grains + 1 offsets into `pair`
  std::vector<Index> pair;
  std::vector<std::size_t> lowest_source;
  std::vector<Index> fed_first, fed;  // per block b, the later blocks whose lowest source is b, in order
  void build(const GrainSumInput& in);
};

// The sums one block at a time: start, then add for the block's pairs in order (in pieces as the
// kernel evaluates them, while they are still in cache), then finish once every earlier block's
// pairs are evaluated. Different blocks may run on different threads at once: each writes only its
// own grains' records, forces and torques, and finish gathers the far pairs. A thread taking a run of
// blocks in order may instead add the far pairs owned within the run as they stream by, the same fold
// for every grain whose far pairs all lie in the run: add streams those whose partner lies below
// `far_limit` (the run's end; 0 streams none), each block then starting before the first block of the
// run that owns one of its far pairs (FarPairs::lowest_source), and finish(block, true) takes them.
class GrainSums {
 public:
  // `records` is scratch: 12 doubles a grain (near force and axes, far force and axes), resized here.
  GrainSums(const PairColumns& pairs, const GrainSumInput& in, Vec3* force, Vec3* torque, std::vector<double>& records);
  std::size_t blocks() const { return grain_blocks(in_.grains); }
  std::size_t first_grain(std::size_t block) const { return std::min(in_.grains, block * grain_block); }
  std::size_t first_pair(std::size_t block) const { return in_.first[first_grain(block)]; }
  void start(std::size_t block) const;
  // For a run [first, last) of blocks taken in order with its far pairs streamed: at `block`, starts
  // the run's blocks that `block` is the first of the run to add to (at `first`, all whose lowest
  // source lies at or before it).
  void start_in_run(std::size_t block, std::size_t first, std::size_t last) const;
  // The pairs [begin, end), owned by the block's grains, after those before begin.
  void add(std::size_t block, std::size_t begin, std::size_t end, std::size_t far_limit) const;
  void finish(std::size_t block, bool streamed) const;

 private:
  const PairColumns& pairs_;
  GrainSumInput in_;
  double* force_;
  double* torque_;
  double* records_;  // per grain: the near pairs' force and axes sums, then the streamed far pairs'
};

// Every block's sums, the pairs already evaluated; threads share the blocks when `parallel`.
void sum_pair_forces(const PairColumns& pairs, const GrainSumInput& in, Vec3* force, Vec3* torque,
                     std::vector<double>& grain_records, bool parallel);

// The gaps alone, bit for bit those evaluate_pair_contacts computes (for a restored state's flags).
void evaluate_pair_gaps(const PairKernelInput& in, std::vector<double>& gaps);

}  // namespace pendular
