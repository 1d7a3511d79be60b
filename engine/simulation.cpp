#include "engine/simulation.hpp"

#include <omp.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <sstream>

#include "engine/wall_kernel.hpp"

namespace pendular {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

Simulation::Simulation(Particles particles, InteractionTable interactions, std::vector<Wall> walls,
                       SimulationSettings settings)
    : particles_(std::move(particles)),
      interactions_(std::move(interactions)),
      walls_(std::move(walls)),
      settings_(settings) {
  if (!(settings_.time_step > 0.0)) throw std::invalid_argument("simulation: time step must be positive");
  if (!(settings_.skin > 0.0)) throw std::invalid_argument("simulation: neighbor skin must be positive");
  if (interactions_.materials < 1 ||
      interactions_.parameters.size() != static_cast<std::size_t>(interactions_.materials * interactions_.materials))
    throw std::invalid_argument("simulation: interaction table must be materials x materials");
  for (const int m : particles_.material)
    if (m < 0 || m >= interactions_.materials) throw std::invalid_argument("simulation: grain with unknown material");
  for (const auto& p : interactions_.parameters) laws_.push_back(ContactLaw::from(p));
  for (const auto& law : laws_)
    if (law.tangential != laws_.front().tangential)
      throw std::invalid_argument("simulation: every grain-grain law must have the same tangential law");
  sync_law_columns();
  for (auto& wall : walls_) {
    wall.law = ContactLaw::from(wall.law_parameters);
    if (wall.drive == WallDrive::force_controlled && (wall.shape != WallShapeKind::plane || !(wall.mass > 0.0)))
      throw std::invalid_argument("simulation: only a plane with a positive mass can be force-controlled");
    if (wall.seam_partner >= 0 &&
        (wall.shape != WallShapeKind::cylinder || wall.seam_partner >= static_cast<int>(walls_.size()) ||
         walls_[wall.seam_partner].shape != WallShapeKind::cylinder))
      throw std::invalid_argument("simulation: a seam joins two cylinders");
  }
  sync_seams();
  refresh();
}

Simulation::Simulation(const SimulationState& state, InteractionTable interactions)
    : particles_(state.particles),
      interactions_(std::move(interactions)),
      walls_(state.walls),
      settings_(state.settings) {
  for (const auto& p : interactions_.parameters) laws_.push_back(ContactLaw::from(p));
  sync_law_columns();
  for (auto& wall : walls_) wall.law = ContactLaw::from(wall.law_parameters);
  time_ = state.time;
  steps_ = state.steps;
  if (state.reference_positions.size() != particles_.size())
    throw std::invalid_argument("simulation state: reference positions do not match the grains");
  if (state.wet) {
    liquid_ = LiquidBridges{};
    liquid_->liquid = state.liquid;
    liquid_->method = state.method;
    liquid_->water_volume = state.water_volume;
  }
  // Rebuild the list as it was built: at the reference positions, with the walls where they stood.
  std::vector<Vec3> current = particles_.position;
  const std::vector<double> free_liquid = particles_.free_liquid;
  particles_.position = state.reference_positions;
  std::vector<Vec3> wall_shift;
  for (auto& wall : walls_) {
    wall_shift.push_back(wall.displacement - wall.displacement_at_build);
    const Vec3 keep = wall.displacement_at_build;
    wall.translate(-wall_shift.back());
    wall.displacement_at_build = keep;
  }
  sync_seams();
  const double reach = settings_.reach;
  // Re-attribution (method 1) happens here as it did (overwritten below). Reading global_from_contacts,
  // the candidates of the capture's last rebuild are gone: the list is built at the captured reach,
  // which already holds that rebuild's widening, with nothing attributed.
  if (liquid_ && liquid_->method == Redistribution::global_from_contacts) {
    liquid_->method = Redistribution::local;
    rebuild_neighbors();
    liquid_->method = Redistribution::global_from_contacts;
  } else {
    rebuild_neighbors();
  }
  if (settings_.reach != reach)
    throw std::runtime_error("simulation state: the neighbor list needed a wider reach than at capture");
  particles_.position.swap(current);
  // The walls where they were captured, copied, not stepped forward again: (x - s) + s is not always x.
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& captured = state.walls[w];
    walls_[w].plane = captured.plane;
    walls_[w].cylinder = captured.cylinder;
    walls_[w].displacement = captured.displacement;
    walls_[w].displacement_at_build = captured.displacement_at_build;
    walls_[w].force_from_grains = captured.force_from_grains;
    walls_[w].torque_from_grains = captured.torque_from_grains;
  }
  sync_seams();
  particles_.free_liquid = free_liquid;
  if (liquid_) {
    std::fill(liquid_->volume.begin(), liquid_->volume.end(), 0.0);
    for (const auto& b : state.bonds) {
      const std::size_t p = neighbors_.find(b.i, b.j);
      if (p == NeighborList::npos)
        throw std::runtime_error("simulation state: a stored bond is not in the rebuilt neighbor list");
      liquid_->set_bond(p, b.volume, particles_.radius[b.i], particles_.radius[b.j]);
    }
  }
  restore_histories(state.pair_history, state.wall_history);
  force_rebuild_ = state.force_rebuild;
  // Forces and torques are the captured ones (evaluated with half-step velocities), not recomputed.
  // Method 2's "touched at the last evaluation" flags follow from the current positions, where that
  // evaluation happened: the same test as the force pass, so they come back bit for bit.
  if (liquid_ && liquid_->method == Redistribution::local) {
    std::vector<double> gaps;
    evaluate_pair_gaps(pair_kernel_input(), gaps);
    for (std::size_t p = 0; p < gaps.size(); ++p) liquid_->touching[p] = gaps[p] < 0.0;
  }
}

SimulationState Simulation::capture() const {
  SimulationState state;
  state.particles = particles_;
  state.walls = walls_;
  state.settings = settings_;
  state.time = time_;
  state.steps = steps_;
  state.force_rebuild = force_rebuild_;
  state.reference_positions = neighbors_.reference_positions();
  state.pair_history = pair_history_records();
  state.wall_history = wall_history_records();
  if (liquid_) {
    state.wet = true;
    state.liquid = liquid_->liquid;
    state.method = liquid_->method;
    state.water_volume = liquid_->water_volume;
    state.bonds = bond_records();
  }
  return state;
}

void Simulation::refresh() {
  rebuild_neighbors();
  compute_forces();
}

double Simulation::time_step_guide() const {
  double smallest = std::numeric_limits<double>::infinity();
  double stiffest = 0.0;
  for (const double m : particles_.mass) smallest = std::min(smallest, 0.5 * m);  // two equal smallest grains
  for (const auto& law : laws_) stiffest = std::max(stiffest, law.normal_stiffness);
  for (const auto& wall : walls_) stiffest = std::max(stiffest, wall.law.normal_stiffness);
  if (particles_.size() == 0 || stiffest == 0.0) return std::numeric_limits<double>::infinity();
  return critical_time_step_guide(smallest, stiffest);
}

void Simulation::sync_law_columns() {
  law_columns_ = {};
  for (const auto& law : laws_) {
    law_columns_.stiffness.push_back(law.normal_stiffness);
    law_columns_.friction.push_back(law.friction);
    law_columns_.tangential_stiffness.push_back(law.tangential_stiffness);
    law_columns_.inverse_tangential_stiffness.push_back(law.inverse_tangential_stiffness);
  }
}

void Simulation::set_grain_friction(double friction) {
  for (auto& p : interactions_.parameters) p.friction = friction;
  for (auto& law : laws_) law.friction = friction;
  sync_law_columns();
}

void Simulation::rebuild_neighbors(const std::vector<BondRecord>* bonded_before) {
  // Method 2 keeps its bonds across the rebuild (and forms bonds at new contacts only, so it keeps
  // the old contacts too): by grain pair, found again after.
  const KeptBonds kept = liquid_ ? KeptBonds::remember(*liquid_, neighbors_) : KeptBonds{};
  const bool from_contacts = liquid_ && liquid_->method == Redistribution::global_from_contacts;
  const std::vector<BondRecord> bonded = from_contacts && !bonded_before ? bond_records() : std::vector<BondRecord>{};
  // The contacts' tangential histories belong to their grain pairs and walls, not to list slots.
  const std::vector<PairHistoryRecord> pair_history = pair_history_records();
  const std::vector<WallHistoryRecord> wall_history = wall_contacts_.history_records();
  NeighborSettings ns{settings_.skin, settings_.reach, settings_.periodic, settings_.periodic_box,
                      settings_.min_parallel_grains};
  neighbors_.build(particles_, ns);
  force_rebuild_ = false;
  const std::size_t pairs = neighbors_.pair_count();
  compute_pair_damping();
  if (liquid_) {
    liquid_->resize(pairs);
    if (const auto lost = kept.restore(*liquid_, neighbors_))
      throw SimulationFault(
          steps_, {lost->first, lost->second},
          "step " + std::to_string(steps_) + ": the liquid bond between grains " + std::to_string(lost->first) +
              " and " + std::to_string(lost->second) +
              " fell out of the neighbor list at a rebuild (reach shorter than its rupture distance)");
  }
  wall_contacts_.rebuild(particles_, walls_, settings_.skin);
  for (auto& wall : walls_) wall.displacement_at_build = wall.displacement;
  restore_histories(pair_history, wall_history);
  if (liquid_ && reattributes_at_rebuild(liquid_->method))
    attribute_with_enough_reach(from_contacts ? (bonded_before ? bonded_before : &bonded) : nullptr);
}

std::vector<PairHistoryRecord> Simulation::pair_history_records() const {
  std::vector<PairHistoryRecord> out;
  const TangentialHistory& h = pair_history_;
  for (std::size_t p = 0; p < h.size(); ++p)
    if (h.x[p] != 0.0 || h.y[p] != 0.0 || h.z[p] != 0.0)
      out.push_back({neighbors_.owner[p], neighbors_.partner[p], h.at(p)});
  return out;
}

std::vector<WallHistoryRecord> Simulation::wall_history_records() const { return wall_contacts_.history_records(); }

void Simulation::restore_histories(const std::vector<PairHistoryRecord>& pairs,
                                   const std::vector<WallHistoryRecord>& walls) {
  // A touching pair is within the list's cutoff and a touching grain within a wall's skin, so every
  // contact that still touches finds its slot; one that does not has separated, and its history ends.
  const bool spring = tangential_law() == TangentialLaw::spring;
  pair_history_.assign_zero(spring ? neighbors_.pair_count() : 0);
  pair_history_next_.assign_zero(pair_history_.size());
  for (const auto& record : pairs)
    if (const std::size_t p = neighbors_.find(record.i, record.j); spring && p != NeighborList::npos)
      pair_history_.set(p, record.history);
  wall_contacts_.restore_history(walls, walls_);
}

void Simulation::attribute_with_enough_reach(const std::vector<BondRecord>* bonded_before) {
  // The list must hold every pair that can qualify; when it does not reach far enough, widen and redo.
  std::vector<std::uint8_t> eligible;
  for (std::size_t pass = 1;; ++pass) {
    if (bonded_before) {
      eligible.assign(neighbors_.pair_count(), 0);
      for (const auto& b : *bonded_before)
        if (const std::size_t p = neighbors_.find(b.i, b.j); p != NeighborList::npos) eligible[p] = 1;
    }
    last_attribution_ = attribute_bonds(particles_, neighbors_, *liquid_, bonded_before ? &eligible : nullptr);
    last_attribution_.passes = pass;
    if (last_attribution_.required_reach <= settings_.reach + settings_.skin) return;
    if (pass == 6)
      throw std::runtime_error(
          "liquid attribution did not settle: the neighbor list still misses candidate pairs "
          "after 6 widenings (reach " +
          std::to_string(settings_.reach) + " m)");
    settings_.reach = 1.25 * last_attribution_.required_reach;
    const std::vector<PairHistoryRecord> pair_history = pair_history_records();
    NeighborSettings ns{settings_.skin, settings_.reach, settings_.periodic, settings_.periodic_box,
                        settings_.min_parallel_grains};
    neighbors_.build(particles_, ns);
    liquid_->resize(neighbors_.pair_count());
    compute_pair_damping();
    restore_histories(pair_history, wall_contacts_.history_records());
  }
}

AttributionReport Simulation::wet(double water_volume, const LiquidProperties& liquid, Redistribution method) {
  if (!(water_volume >= 0.0) || !std::isfinite(water_volume))
    throw std::invalid_argument("wet: the water volume must be finite and non-negative");
  liquid_ = LiquidBridges{};
  liquid_->liquid = liquid;
  liquid_->method = method;
  liquid_->water_volume = water_volume;
  liquid_->resize(neighbors_.pair_count());
  attribute_with_enough_reach();  // the initial distribution is the global procedure for both methods
  const AttributionReport report = last_attribution_;
  // Bonds must never outrun the list: it reaches at least their longest rupture distance.
  if (report.largest_rupture_gap > settings_.reach) {
    settings_.reach = 1.1 * report.largest_rupture_gap;
    force_rebuild_ = true;
  }
  compute_forces();
  return report;
}

void Simulation::restore_liquid(double water_volume, const LiquidProperties& liquid, Redistribution method,
                                const std::vector<BondRecord>& bonds) {
  liquid_ = LiquidBridges{};
  liquid_->liquid = liquid;
  liquid_->method = method;
  liquid_->water_volume = water_volume;
  double longest = 0.0;
  for (const auto& b : bonds) longest = std::max(longest, rupture_distance(b.volume, liquid.contact_angle));
  settings_.reach = std::max(settings_.reach, 1.1 * longest);
  liquid_->method = Redistribution::local;  // carry the stored bonds through this build as they are
  rebuild_neighbors();
  for (const auto& b : bonds) {
    const std::size_t p = neighbors_.find(b.i, b.j);
    if (p == NeighborList::npos)
      throw std::runtime_error("restore_liquid: grains " + std::to_string(b.i) + " and " + std::to_string(b.j) +
                               " are beyond reach of their stored bond");
    liquid_->set_bond(p, b.volume, particles_.radius[b.i], particles_.radius[b.j]);
  }
  liquid_->method = method;
  if (liquid_balance_error(particles_, *liquid_) > 1e-9)
    throw std::runtime_error("restore_liquid: stored bonds and free liquid do not add up to the water volume");
  compute_forces();
}

std::vector<BondRecord> Simulation::bond_records() const {
  std::vector<BondRecord> out;
  if (!liquid_) return out;
  for (std::size_t p = 0; p < liquid_->volume.size(); ++p)
    if (liquid_->volume[p] > 0.0) out.push_back({neighbors_.owner[p], neighbors_.partner[p], liquid_->volume[p]});
  return out;
}

std::size_t Simulation::remove_bonds_at_random(double fraction, std::uint64_t seed) {
  if (!liquid_) throw std::logic_error("remove_bonds_at_random: the sample is dry");
  const std::size_t removed = pendular::remove_bonds_at_random(particles_, neighbors_, *liquid_, fraction, seed);
  compute_forces();
  return removed;
}

void Simulation::compute_pair_damping() {
  const auto& m = particles_.mass;
  const auto& mat = particles_.material;
  pair_damping_.resize(neighbors_.pair_count());
  pair_tangential_damping_.resize(neighbors_.pair_count());
  pair_law_.resize(neighbors_.pair_count());
  damping_time_step_ = settings_.time_step;
  for (std::size_t p = 0; p < pair_damping_.size(); ++p) {
    const Index i = neighbors_.owner[p], j = neighbors_.partner[p];
    pair_law_[p] = static_cast<Index>(mat[i] * interactions_.materials + mat[j]);
    const double effective_mass = m[i] * m[j] / (m[i] + m[j]);
    const ContactLaw& law = laws_[pair_law_[p]];
    pair_damping_[p] = law.normal_damping(effective_mass);
    pair_tangential_damping_[p] = law.tangential_damping(effective_mass, pair_damping_[p], damping_time_step_);
  }
}

void Simulation::compute_forces(double advance, double kick_half_dt) {
  if (settings_.time_step != damping_time_step_) compute_pair_damping();  // the viscous law's gamma_t goes as 1 / dt
  advance_ = advance;
  wall_contacts_.prepare(walls_);
  if (liquid_)
    accumulate_forces<true>(kick_half_dt);
  else
    accumulate_forces<false>(kick_half_dt);
  finish_wall_forces();
}

PairKernelInput Simulation::pair_kernel_input() {
  PairKernelInput in;
  in.position = particles_.position.data();
  in.velocity = particles_.velocity.data();
  in.spin = particles_.spin.data();
  in.radius = particles_.radius.data();
  in.owner = neighbors_.owner.data();
  in.partner = neighbors_.partner.data();
  in.damping = pair_damping_.data();
  in.tangential_damping = pair_tangential_damping_.data();
  in.tangential = tangential_law();
  in.history_before = &pair_history_;
  in.history_after = &pair_history_next_;
  in.advance = advance_;
  in.law = pair_law_.data();
  in.laws = &law_columns_;
  in.frame = neighbors_.frame();
  in.overlap_bound = settings_.overlap_bound;
  in.pairs = neighbors_.pair_count();
  return in;
}

// One contact kernel for dry and wet runs (vectorized over pairs); the capillary part is compiled in
// only for Wet. A wet pair interacts while its bond holds, in contact or across a gap. Each thread takes
// the blocks of its share (GrainShares: the grains it integrates), each block's pairs in pieces that stay
// in cache from the kernel to the sums; once every block is evaluated, it gathers its blocks' far pairs,
// adds the walls' forces on its grains and kicks them (`kick_half_dt` > 0): one parallel region, in
// which a thread waits only for the threads below it. The bits depend on the blocks alone (GrainSums), so on no thread
// count.
template <bool Wet>
void Simulation::accumulate_forces(double kick_half_dt) {
  GrainShares* shares = thread_shares();
  pair_.resize(neighbors_.pair_count());  // a no-op between rebuilds
  PairKernelInput kernel_input = pair_kernel_input();
  CapillaryInput bonds;
  GrainSumInput sum_input = grain_sum_input();
  if (far_pairs_build_ != neighbors_.build_count() || far_pairs_.first.size() != particles_.size() + 1) {
    far_pairs_.build(sum_input);  // they change with the list alone
    far_pairs_build_ = neighbors_.build_count();
  }
  sum_input.far = &far_pairs_;
  const GrainSums sums(pair_, sum_input, particles_.force.data(), particles_.torque.data(), grain_records_);
  const GrainColumns grains = grain_columns();
  if constexpr (Wet) {
    const LiquidBridges& liquid = *liquid_;
    const CapillaryColumns& law = liquid.bridges;
    bonds = {liquid.volume.data(), law.scaled_exp_b.data(), law.scaled_c.data(), law.decay.data(),
             law.rupture_gap.data()};
    kernel_input.bonds = &bonds;
    bond_events_.start(sums.blocks());  // one event list a block: joined in block order, they are in pair order
  }
  constexpr std::size_t piece = 256;  // pairs: their columns (64 B a pair) stay in the first-level cache
  double worst_excess = -1.0;
  if (shares) shares->open();
    // Each thread its own copies of the inputs: read through the team's shared ones, they sat in cache
    // lines beside the first thread's stack.
#pragma omp parallel if (shares != nullptr) reduction(max : worst_excess) firstprivate(kernel_input)
  {
    const double start = omp_get_wtime();
    const GrainSums my_sums = sums;
    const int thread = omp_get_thread_num(), team = omp_get_num_threads();
    // Plain variables, not a structured binding: the lambdas below capture them (Clang 14 refuses that).
    const std::pair<std::size_t, std::size_t> run =
        shares ? shares->blocks_of(thread, team) : std::pair<std::size_t, std::size_t>{0, my_sums.blocks()};
    const std::size_t first_block = run.first, last_block = run.second;
    const bool alone = team == 1, own_split = alone || (shares && team == shares->threads());
    const std::size_t far_limit = own_split ? my_sums.first_grain(last_block) : 0;  // far pairs streamed below it
    const auto evaluate = [&](std::size_t block) {
      for (std::size_t begin = my_sums.first_pair(block), last = my_sums.first_pair(block + 1); begin < last;
           begin += piece) {
        const std::size_t end = std::min(last, begin + piece);
        const PairOutcome outcome = evaluate_pair_contacts(kernel_input, pair_, begin, end);
        worst_excess = std::max(worst_excess, outcome.worst_excess);
        if constexpr (Wet)
          bond_events_.record(*liquid_, particles_, neighbors_, pair_.gap.data(), begin, end, block,
                              outcome.stretched > 0);
        my_sums.add(block, begin, end, far_limit);
      }
    };
    // Blocks whose sums are complete: their walls, their kick, over a run of them at once (a wall's
    // set-up per block cost one thread 5 % at 16,730 grains).
    const auto close = [&](std::size_t from_block, std::size_t to_block) {
      if (from_block >= to_block) return;
      const std::size_t first_grain = my_sums.first_grain(from_block), last_grain = my_sums.first_grain(to_block);
      wall_contacts_.add_share(particles_, walls_, settings_.time_step, advance_, first_grain, last_grain, thread);
      if (kick_half_dt > 0.0) kick_grain_range(grains, kick_half_dt, first_grain, last_grain);
    };
    // finish, then close, the blocks of [from, to) that pass `which`, in runs.
    const auto close_where = [&](std::size_t from, std::size_t to, bool streamed, auto which) {
      for (std::size_t block = from; block < to;) {
        if (!which(block)) {
          ++block;
          continue;
        }
        std::size_t end = block;
        for (; end < to && which(end); ++end) my_sums.finish(end, streamed);
        close(block, end);
        block = end;
      }
    };
    // A block of this share with far pairs owned by a lower share (a share's pairs reach only its own
    // grains and higher ones, so these are also the only grains a lower share reads).
    const auto reached_from_below = [&](std::size_t block) { return far_pairs_.lowest_source[block] < first_block; };
    double waited = 0.0;
    if (own_split) {
      // In order, the far pairs from within the share streamed (GrainSums::start_in_run).
      for (std::size_t block = first_block; block < last_block; ++block) {
        my_sums.start_in_run(block, first_block, last_block);
        evaluate(block);
        if (alone) my_sums.finish(block, true);  // while its pairs are in cache: later pairs touch later grains
      }
      if (alone) close(first_block, last_block);
      if (!alone) {
        shares->publish(thread, last_block - first_block);
        close_where(first_block, last_block, true, [&](std::size_t block) { return !reached_from_below(block); });
        const double before = omp_get_wtime();
        for (int lower = 0; lower < thread; ++lower) {  // their pairs final, their reads of these grains done
          const auto [lower_first, lower_last] = shares->blocks_of(lower, team);
          shares->wait_for(lower, lower_last - lower_first);
        }
        waited = omp_get_wtime() - before;
        close_where(first_block, last_block, false, reached_from_below);
      }
    } else {  // a team of another size than the split's: even shares and a barrier
      for (std::size_t block = first_block; block < last_block; ++block) {
        my_sums.start(block);
        evaluate(block);
      }
#pragma omp barrier
      close_where(first_block, last_block, false, [](std::size_t) { return true; });
    }
    if (shares) shares->add_busy(thread, omp_get_wtime() - start - waited);
  }
  if (worst_excess > 0.0) report_overlap();
}

// The threads' shares of grains when the grains are many enough for threads, else none (one thread).
GrainShares* Simulation::thread_shares() {
  if (omp_get_max_threads() < 2 || particles_.size() < settings_.min_parallel_grains) return nullptr;
  shares_.reset(particles_.size(), omp_get_max_threads());
  return &shares_;
}

GrainSumInput Simulation::grain_sum_input() const {
  GrainSumInput in;
  in.first = neighbors_.first.data();
  in.owner = neighbors_.owner.data();
  in.partner = neighbors_.partner.data();
  in.incoming_first = neighbors_.incoming_first.data();
  in.incoming_pair = neighbors_.incoming_pair.data();
  in.mass = particles_.mass.data();
  in.radius = particles_.radius.data();
  in.velocity = particles_.velocity.data();
  in.applied_force = particles_.applied_force.data();
  in.gravity = settings_.gravity;
  in.drag = settings_.background_damping;
  in.grains = particles_.size();
  return in;
}

void Simulation::finish_wall_forces() {
  const auto overlap = wall_contacts_.finish(particles_, walls_, settings_.overlap_bound);
  if (!overlap) return;
  std::ostringstream what;
  what << "step " << steps_ << ": a grain overlaps wall " << overlap->wall << " by " << overlap->worst * 100
       << " % of its radius (bound " << settings_.overlap_bound * 100 << " %); likely cause: the wall's "
       << "stiffness is too low for the load, or a driven wall moves too fast";
  throw SimulationFault(steps_, overlap->grains, what.str());
}

void Simulation::report_overlap() const {
  // Find the worst pair (the kernel only kept the largest excess over the bound).
  std::vector<Index> culprits;
  double worst = 0.0;
  const auto& x = particles_.position;
  const auto& r = particles_.radius;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    for (Index p = neighbors_.first[i]; p < neighbors_.first[i + 1]; ++p) {
      const Index j = neighbors_.partner[p];
      const double overlap = -(neighbors_.frame().wrap(x[j] - x[i]).norm() - r[i] - r[j]) / std::min(r[i], r[j]);
      if (overlap > settings_.overlap_bound && overlap > worst) {
        worst = overlap;
        culprits = {static_cast<Index>(i), j};
      }
    }
  std::ostringstream what;
  what << "step " << steps_ << ": grains " << (culprits.empty() ? 0 : culprits[0]) << " and "
       << (culprits.empty() ? 0 : culprits[1]) << " overlap by " << worst * 100 << " % of the smaller radius (bound "
       << settings_.overlap_bound * 100 << " %); likely cause: ";
  if (settings_.time_step > time_step_guide())
    what << "the time step " << settings_.time_step << " s is above the stability guide " << time_step_guide() << " s";
  else
    what << "the normal stiffness is too low for the loads (confining stress, impact speed)";
  throw SimulationFault(steps_, culprits, what.str());
}

GrainColumns Simulation::grain_columns() {
  GrainColumns g;
  g.position = particles_.position.data();
  g.velocity = particles_.velocity.data();
  g.spin = particles_.spin.data();
  g.force = particles_.force.data();
  g.torque = particles_.torque.data();
  g.inverse_mass = particles_.inverse_mass.data();
  g.inverse_inertia = particles_.inverse_inertia.data();
  g.grains = particles_.size();
  return g;
}

void Simulation::kick_walls(double half_dt) {
  // Force-controlled walls: Newtonian along their normal under the applied load and the grains' push.
  for (auto& wall : walls_) {
    if (wall.drive != WallDrive::force_controlled) continue;
    const double push =
        wall.applied_load + wall.force_from_grains.dot(wall.plane.normal) - wall.load_damping * wall.normal_velocity;
    wall.normal_velocity += half_dt * push / wall.mass;
    if (wall.free_across) {  // Newtonian across the normal too, under the grains' pull alone
      const Vec3 n = wall.plane.normal;
      const Vec3 across = wall.force_from_grains - wall.force_from_grains.dot(n) * n;
      wall.velocity += half_dt * across / wall.mass;
    }
  }
}

void Simulation::sync_seams() {
  for (auto& wall : walls_)
    if (wall.seam_partner >= 0) wall.seam_shape = walls_[wall.seam_partner].cylinder;
}

void Simulation::check_finite() const {
  const std::size_t n = particles_.size();
  bool bad = false;
#pragma omp parallel for schedule(static) reduction(|| : bad) if (n >= settings_.min_parallel_grains)
  for (std::size_t i = 0; i < n; ++i)
    bad = bad || !particles_.position[i].allFinite() || !particles_.velocity[i].allFinite() ||
          !particles_.spin[i].allFinite();
  if (!bad) return;
  Index culprit = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!particles_.position[i].allFinite() || !particles_.velocity[i].allFinite() || !particles_.spin[i].allFinite()) {
      culprit = static_cast<Index>(i);
      break;
    }
  std::ostringstream what;
  what << "step " << steps_ << ": grain " << culprit << " has a non-finite position or velocity; likely cause: ";
  if (settings_.time_step > time_step_guide())
    what << "the time step " << settings_.time_step << " s is above the stability guide " << time_step_guide() << " s";
  else
    what << "a non-finite input (radius, mass, load) or a force law evaluated outside its range";
  throw SimulationFault(steps_, {culprit}, what.str());
}

double Simulation::kick_and_drift(double dt) {
  const auto& reference = neighbors_.reference_positions();
  const bool tracked = reference.size() == particles_.size();
  const DriftOutcome outcome = kick_and_drift_grains(grain_columns(), dt, tracked ? reference.data() : nullptr,
                                                     neighbors_.frame(), thread_shares());
  kick_walls(0.5 * dt);
  for (auto& wall : walls_)
    if (wall.drive != WallDrive::fixed) wall.translate(dt * wall.current_velocity());
  sync_seams();
  if (!outcome.finite) check_finite();  // names the grain: before a non-finite position reaches the forces or the cells
  return tracked ? std::sqrt(outcome.largest_squared_displacement) : std::numeric_limits<double>::infinity();
}

void Simulation::check_liquid() const {
  const double error = liquid_balance_error(particles_, *liquid_);
  if (error <= 1e-12) return;
  // Name a grain or bond holding a negative volume when there is one: the likely place of the loss.
  std::vector<Index> culprits;
  std::string where;
  for (std::size_t i = 0; i < particles_.size() && culprits.empty(); ++i)
    if (particles_.free_liquid[i] < 0) {
      culprits = {static_cast<Index>(i)};
      where = "; grain " + std::to_string(i) + " holds " + std::to_string(particles_.free_liquid[i]) +
              " m^3 of free liquid";
    }
  for (std::size_t p = 0; p < liquid_->volume.size() && culprits.empty(); ++p)
    if (liquid_->volume[p] < 0) {
      culprits = {neighbors_.owner[p], neighbors_.partner[p]};
      where = "; the bond of grains " + std::to_string(culprits[0]) + " and " + std::to_string(culprits[1]) +
              " holds a negative volume";
    }
  throw SimulationFault(
      steps_, culprits,
      "step " + std::to_string(steps_) +
          ": liquid not conserved: bonds + free liquid differ from the water volume by " + std::to_string(error) +
          " (relative)" + where +
          "; likely cause: liquid edited between steps, or a redistribution bug (please report it with the case file)");
}

void Simulation::step() {
  const double dt = settings_.time_step;
  auto start = Clock::now();
  const double moved = kick_and_drift(dt);
  times_.integration += seconds_since(start);

  start = Clock::now();
  double wall_motion = 0.0;
  for (const auto& wall : walls_)
    wall_motion = std::max(wall_motion, (wall.displacement - wall.displacement_at_build).norm());
  if (force_rebuild_ || neighbors_.needs_rebuild(std::max(moved, wall_motion))) rebuild_neighbors();
  times_.neighbors += seconds_since(start);

  start = Clock::now();
  compute_forces(dt, 0.5 * dt);  // and the grains' closing half kick, in the same pass
  pair_history_.x.swap(pair_history_next_.x), pair_history_.y.swap(pair_history_next_.y),
      pair_history_.z.swap(pair_history_next_.z);
  wall_contacts_.commit_histories();
  if (liquid_ && bond_events_.apply(*liquid_, particles_, neighbors_, settings_.reach)) force_rebuild_ = true;
  times_.forces += seconds_since(start);
  if (liquid_ && settings_.liquid_check_interval > 0 && steps_ % settings_.liquid_check_interval == 0) check_liquid();

  start = Clock::now();
  kick_walls(0.5 * dt);
  shares_.step_done();
  ++steps_;
  time_ += dt;
  times_.integration += seconds_since(start);
}

void Simulation::run(std::size_t steps) {
  for (std::size_t s = 0; s < steps; ++s) step();
}

}  // namespace pendular
