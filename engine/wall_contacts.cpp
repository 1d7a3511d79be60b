#include "engine/wall_contacts.hpp"

#include <omp.h>
#include <algorithm>

#include "engine/wall_kernel.hpp"

namespace pendular {

void WallContacts::rebuild(const Particles& grains, const std::vector<Wall>& walls, double skin) {
  candidates_.resize(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) {
    auto& list = candidates_[w];
    list.clear();
    for (std::size_t i = 0; i < grains.size(); ++i)
      if (wall_proximity(walls[w], grains.position[i]).distance < grains.radius[i] + skin)
        list.push_back(static_cast<Index>(i));
  }
}

std::vector<WallHistoryRecord> WallContacts::history_records() const {
  std::vector<WallHistoryRecord> out;
  for (std::size_t w = 0; w < current_.size(); ++w) {
    const TangentialHistory& h = current_[w];
    for (std::size_t c = 0; c < h.size(); ++c)
      if (h.x[c] != 0.0 || h.y[c] != 0.0 || h.z[c] != 0.0)
        out.push_back({static_cast<Index>(w), candidates_[w][c], h.at(c)});
  }
  return out;
}

void WallContacts::restore_history(const std::vector<WallHistoryRecord>& records, const std::vector<Wall>& walls) {
  candidates_.resize(walls.size());
  current_.resize(walls.size());
  next_.resize(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const std::size_t n = walls[w].law.tangential == TangentialLaw::spring ? candidates_[w].size() : 0;
    current_[w].assign_zero(n);
    next_[w].assign_zero(n);
  }
  for (const auto& record : records) {
    if (record.wall >= walls.size() || current_[record.wall].size() == 0) continue;
    const auto& list = candidates_[record.wall];
    const auto found = std::lower_bound(list.begin(), list.end(), record.grain);  // candidates are in grain order
    if (found != list.end() && *found == record.grain)
      current_[record.wall].set(static_cast<std::size_t>(found - list.begin()), record.history);
  }
}

std::optional<WallOverlap> WallContacts::accumulate(Particles& grains, std::vector<Wall>& walls, double time_step,
                                                    double advance, double overlap_bound,
                                                    std::size_t min_parallel_grains) {
  for (std::size_t wi = 0; wi < walls.size(); ++wi) {
    Wall& wall = walls[wi];
    const auto& candidates = candidates_[wi];
    on_wall_force_.resize(candidates.size());
    on_wall_torque_.resize(candidates.size());
    const bool parallel = omp_get_max_threads() > 1 && candidates.size() >= min_parallel_grains;
    double worst_overlap = 0.0;
    const bool spring = wall.law.tangential == TangentialLaw::spring;
    if (wall.shape == WallShapeKind::plane) {  // vectorized over the candidates (engine/wall_kernel.hpp)
      PlaneWallInput in = plane_wall_input(wall, candidates, grains, time_step);
      in.history_before = &current_[wi];
      in.history_after = &next_[wi];
      in.advance = advance;
      worst_overlap = plane_wall_contacts(in, grains.force.data(), grains.torque.data(), on_wall_force_.data(),
                                          on_wall_torque_.data(), parallel);
    } else {
      const Vec3 wall_velocity = wall.current_velocity();
      const Vec3 reference = wall.reference_point();
      const TangentialHistory& before = current_[wi];
      TangentialHistory& after = next_[wi];
#pragma omp parallel for schedule(static) reduction(max : worst_overlap) if (parallel)
      for (std::size_t c = 0; c < candidates.size(); ++c) {
        const Index i = candidates[c];
        const WallProximity near = wall_proximity(wall, grains.position[i]);
        const double ri = grains.radius[i];
        const double gap = near.distance - ri;
        if (gap >= 0.0) {
          on_wall_force_[c].setZero();
          on_wall_torque_[c].setZero();
          if (spring) after.set(c, Vec3::Zero());  // apart: the history ends
          continue;
        }
        const Vec3& n = near.normal;  // grain towards wall
        const Vec3 relative_velocity = wall_velocity - (grains.velocity[i] + ri * grains.spin[i].cross(n));
        const PairForce f = evaluate_contact(wall.law, grains.mass[i], n, gap, relative_velocity, 0.0, time_step,
                                             advance, spring ? before.at(c) : Vec3::Zero());
        if (spring) after.set(c, f.history);
        worst_overlap = std::max(worst_overlap, -gap / ri);
        grains.force[i] += f.force_on_first;
        grains.torque[i] += ri * f.torque_axis;
        const Vec3 contact_point = grains.position[i] + ri * n;
        on_wall_force_[c] = -f.force_on_first;
        on_wall_torque_[c] = (contact_point - reference).cross(-f.force_on_first);
      }
    }
    // Serial sum in candidate order: the wall's measured load is the same for any thread count.
    Vec3 total_force = Vec3::Zero();
    Vec3 total_torque = Vec3::Zero();
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      total_force += on_wall_force_[c];
      total_torque += on_wall_torque_[c];
    }
    wall.force_from_grains = total_force;
    wall.torque_from_grains = total_torque;
    if (worst_overlap > overlap_bound) {
      WallOverlap overlap{wi, worst_overlap, {}};
      for (const Index i : candidates)
        if (wall_proximity(wall, grains.position[i]).distance - grains.radius[i] < -overlap_bound * grains.radius[i])
          overlap.grains.push_back(i);
      return overlap;
    }
  }
  return std::nullopt;
}

}  // namespace pendular
