#pragma once
// Grain-wall contacts as one unit: the grains near each wall (rebuilt with the neighbor list), the
// spring law's history of each such contact, and the forces a step's evaluation exerts on the grains
// and measures on the walls. Simulation owns one and calls it from its time loop.
#include <cstddef>
#include <optional>
#include <vector>

#include "engine/pair_kernel.hpp"
#include "engine/particles.hpp"
#include "engine/types.hpp"
#include "engine/walls.hpp"

namespace pendular {

// The spring law's tangential history of one grain-wall contact, by wall and grain, so that it
// outlives rebuilds of the candidate lists and goes into checkpoints.
struct WallHistoryRecord {
  Index wall = 0, grain = 0;
  Vec3 history = Vec3::Zero();  // m
};

// A wall that grains overlap beyond the bound: which, by how much (fraction of the radius), who.
struct WallOverlap {
  std::size_t wall = 0;
  double worst = 0;
  std::vector<Index> grains;
};

class WallContacts {
 public:
  // The candidates of every wall: grains within `skin` of it (a wall moves at most skin / 2 between
  // builds). The histories are reset; restore_history puts back those that still have a slot.
  void rebuild(const Particles& grains, const std::vector<Wall>& walls, double skin);
  // The non-zero histories by wall and grain.
  std::vector<WallHistoryRecord> history_records() const;
  // Histories for the walls with the spring law; a record whose grain is no longer a candidate has
  // separated from its wall, and its history ends.
  void restore_history(const std::vector<WallHistoryRecord>& records, const std::vector<Wall>& walls);

  // Every wall's contact forces added to its candidates' force and torque, in three parts, for a
  // caller that holds a parallel region: prepare (one thread); add_share by each thread for its grains
  // [first_grain, last_grain) (in one call or several, each grain once; `advance`: the time the
  // histories move on by, 0 for a re-evaluation); finish (one thread, after all), which sets each
  // wall's load from the grains (summed in candidate order: the same for any thread count) and
  // returns the first wall, in wall order, whose worst overlap passes `overlap_bound`.
  void prepare(const std::vector<Wall>& walls);
  void add_share(Particles& grains, const std::vector<Wall>& walls, double time_step, double advance,
                 std::size_t first_grain, std::size_t last_grain, int thread);
  std::optional<WallOverlap> finish(const Particles& grains, std::vector<Wall>& walls, double overlap_bound);
  // A step's evaluation makes the histories it wrote the current ones.
  void commit_histories() { current_.swap(next_); }

  const std::vector<Index>& candidates(std::size_t wall) const { return candidates_[wall]; }

 private:
  std::vector<std::vector<Index>> candidates_;
  std::vector<TangentialHistory> current_, next_;                  // spring law, per wall and candidate
  std::vector<std::vector<Vec3>> on_wall_force_, on_wall_torque_;  // per wall and candidate (scratch)
  std::vector<double> worst_by_thread_;                            // per thread and wall (scratch)
};

}  // namespace pendular
