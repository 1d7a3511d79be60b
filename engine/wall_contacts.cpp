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

void WallContacts::prepare(const std::vector<Wall>& walls) {
  const std::size_t wall_count = walls.size();
  on_wall_force_.resize(wall_count);
  on_wall_torque_.resize(wall_count);
  for (std::size_t wi = 0; wi < wall_count; ++wi) {
    on_wall_force_[wi].resize(candidates_[wi].size());
    on_wall_torque_[wi].resize(candidates_[wi].size());
  }
  worst_by_thread_.assign(wall_count * static_cast<std::size_t>(omp_get_max_threads()), 0.0);
}

void WallContacts::add_share(Particles& grains, const std::vector<Wall>& walls, double time_step, double advance,
                             std::size_t first_grain, std::size_t last_grain, int thread) {
  const std::size_t wall_count = walls.size();
  for (std::size_t wi = 0; wi < wall_count; ++wi) {
    const Wall& wall = walls[wi];
    const auto& candidates = candidates_[wi];
    const auto [begin, end] = candidates_among(candidates, first_grain, last_grain);
    Vec3* on_wall_force = on_wall_force_[wi].data();
    Vec3* on_wall_torque = on_wall_torque_[wi].data();
    double worst_overlap = 0.0;
    const bool spring = wall.law.tangential == TangentialLaw::spring;
    if (wall.shape == WallShapeKind::plane) {  // vectorized over the candidates (engine/wall_kernel.hpp)
      PlaneWallInput in = plane_wall_input(wall, candidates, grains, time_step);
      in.history_before = &current_[wi];
      in.history_after = &next_[wi];
      in.advance = advance;
      worst_overlap =
          plane_wall_contacts(in, grains.force.data(), grains.torque.data(), on_wall_force, on_wall_torque, begin, end);
    } else {
      const Vec3 wall_velocity = wall.current_velocity();
      const Vec3 reference = wall.reference_point();
      const TangentialHistory& before = current_[wi];
      TangentialHistory& after = next_[wi];
      for (std::size_t c = begin; c < end; ++c) {
        const Index i = candidates[c];
        const WallProximity near = wall_proximity(wall, grains.position[i]);
        const double ri = grains.radius[i];
        const double gap = near.distance - ri;
        if (gap >= 0.0) {
          on_wall_force[c].setZero();
          on_wall_torque[c].setZero();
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
        on_wall_force[c] = -f.force_on_first;
        on_wall_torque[c] = (contact_point - reference).cross(-f.force_on_first);
      }
    }
    double& worst = worst_by_thread_[static_cast<std::size_t>(thread) * wall_count + wi];  // over the calls
    worst = std::max(worst, worst_overlap);
  }
}

std::optional<WallOverlap> WallContacts::finish(const Particles& grains, std::vector<Wall>& walls,
                                                double overlap_bound) {
  const std::size_t wall_count = walls.size();
  for (std::size_t wi = 0; wi < wall_count; ++wi) {
    Wall& wall = walls[wi];
    const auto& candidates = candidates_[wi];
    // Serial sum in candidate order: the wall's measured load is the same for any thread count.
    Vec3 total_force = Vec3::Zero();
    Vec3 total_torque = Vec3::Zero();
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      total_force += on_wall_force_[wi][c];
      total_torque += on_wall_torque_[wi][c];
    }
    wall.force_from_grains = total_force;
    wall.torque_from_grains = total_torque;
    double worst_overlap = 0.0;  // a maximum: exact in any order
    for (std::size_t k = wi; k < worst_by_thread_.size(); k += wall_count)
      worst_overlap = std::max(worst_overlap, worst_by_thread_[k]);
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
