#include "engine/wall_kernel.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

namespace pendular {

namespace {

// One candidate's contact, written to the grain's sums and the wall's columns; returns its overlap over
// radius (0 when apart). Its fields are the loop's invariants, copied out of the input so that the compiler
// keeps them in registers (through `in` it reloaded, or gathered, each of them).
template <class Model>
struct PlaneWallKernel {
  using Tangential = typename Model::tangential_part;
  const Index* candidates;
  const double *x, *v, *w, *radius, *mass;
  double *force, *torque, *on_wall_force, *on_wall_torque;
  HistoryColumns history;  // the spring law's, before and after
  double px, py, pz, nx, ny, nz, vwx, vwy, vwz, rx, ry, rz, k_n, mu, k_t, inverse_k_t, damping_scale, advance;
  ContactLaw law;
  double time_step;

  PlaneWallKernel(const PlaneWallInput& in, Vec3* force_out, Vec3* torque_out, Vec3* on_wall_force_out,
                  Vec3* on_wall_torque_out)
      : candidates(in.candidates),
        x(in.position->data()),
        v(in.velocity->data()),
        w(in.spin->data()),
        radius(in.radius),
        mass(in.mass),
        force(force_out->data()),
        torque(torque_out->data()),
        on_wall_force(on_wall_force_out->data()),
        on_wall_torque(on_wall_torque_out->data()),
        history(Tangential::has_history, in.history_before, in.history_after),
        px(in.point.x()),
        py(in.point.y()),
        pz(in.point.z()),
        nx(-in.normal.x()),  // grain towards wall
        ny(-in.normal.y()),
        nz(-in.normal.z()),
        vwx(in.wall_velocity.x()),
        vwy(in.wall_velocity.y()),
        vwz(in.wall_velocity.z()),
        rx(in.reference.x()),
        ry(in.reference.y()),
        rz(in.reference.z()),
        k_n(in.law.normal_stiffness),
        mu(in.law.friction),
        k_t(in.law.tangential_stiffness),
        inverse_k_t(in.law.inverse_tangential_stiffness),
        damping_scale(in.law.damping_factor * in.law.sqrt_stiffness),
        advance(in.advance),
        law(in.law),
        time_step(in.time_step) {}

  [[gnu::always_inline]] inline double operator()(std::size_t c) const {
    const std::size_t i = 3 * std::size_t{candidates[c]};
    const double r = radius[candidates[c]], m = mass[candidates[c]];
    // Distance of the center to the plane along its normal, less the radius (plane_proximity).
    const double gap = ((x[i] - px) * -nx + (x[i + 1] - py) * -ny + (x[i + 2] - pz) * -nz) - r;
    const bool touching = gap < 0.0;
    const double gamma_n = damping_scale * std::sqrt(m);  // m_eff = m_i against a wall
    // The wall is the second body: its velocity minus the grain's surface point, v_i + r (w_i x n).
    ContactInput in{nx,
                    ny,
                    nz,
                    gap,
                    vwx - (v[i] + r * (w[i + 1] * nz - w[i + 2] * ny)),
                    vwy - (v[i + 1] + r * (w[i + 2] * nx - w[i] * nz)),
                    vwz - (v[i + 2] + r * (w[i] * ny - w[i + 1] * nx)),
                    k_n,
                    gamma_n,
                    mu,
                    k_t,
                    inverse_k_t,
                    law.tangential_damping(m, gamma_n, time_step),
                    advance,
                    0.0,
                    0.0,
                    0.0};
    if constexpr (Tangential::has_history) in.hx = history.x_in[c], in.hy = history.y_in[c], in.hz = history.z_in[c];
    const ContactResponse f = Model::respond(in);
    if constexpr (Tangential::has_history) history.x_out[c] = f.hx, history.y_out[c] = f.hy, history.z_out[c] = f.hz;
    const double ax = ny * f.tz - nz * f.ty, ay = nz * f.tx - nx * f.tz, az = nx * f.ty - ny * f.tx;
    if (touching) {
      force[i] += f.fx, force[i + 1] += f.fy, force[i + 2] += f.fz;
      torque[i] += r * ax, torque[i + 1] += r * ay, torque[i + 2] += r * az;
    }
    // On the wall: -f at the contact point x_i + r n, its torque about the reference.
    const double lx = x[i] + r * nx - rx, ly = x[i + 1] + r * ny - ry, lz = x[i + 2] + r * nz - rz;
    const double gx = touching ? -f.fx : 0.0, gy = touching ? -f.fy : 0.0, gz = touching ? -f.fz : 0.0;
    const std::size_t k = 3 * c;
    on_wall_force[k] = gx, on_wall_force[k + 1] = gy, on_wall_force[k + 2] = gz;
    on_wall_torque[k] = touching ? ly * gz - lz * gy : 0.0;
    on_wall_torque[k + 1] = touching ? lz * gx - lx * gz : 0.0;
    on_wall_torque[k + 2] = touching ? lx * gy - ly * gx : 0.0;
    return touching ? -gap / r : 0.0;
  }
};

template <class Model>
double plane_wall_range(const PlaneWallInput& in, Vec3* force, Vec3* torque, Vec3* on_wall_force, Vec3* on_wall_torque,
                        std::size_t begin, std::size_t end) {
  const PlaneWallKernel<Model> kernel(in, force, torque, on_wall_force, on_wall_torque);
  double worst_overlap = 0.0;
#pragma omp simd reduction(max : worst_overlap)
  for (std::size_t c = begin; c < end; ++c) worst_overlap = std::max(worst_overlap, kernel(c));
  return worst_overlap;
}

// Each thread a static block of candidates through its own kernel: a kernel shared by the team was
// reloaded through a pointer at every candidate, as in engine/pair_kernel.cpp. Candidates are
// distinct grains, so the blocks write disjoint sums. (WallContacts splits by GrainShares instead.)
template <class Model>
double plane_wall_loop(const PlaneWallInput& in, Vec3* force, Vec3* torque, Vec3* on_wall_force, Vec3* on_wall_torque,
                       bool parallel) {
  if (!parallel) return plane_wall_range<Model>(in, force, torque, on_wall_force, on_wall_torque, 0, in.count);
  double worst_overlap = 0.0;
#pragma omp parallel reduction(max : worst_overlap)
  {
    const auto [begin, end] = static_block(in.count, omp_get_thread_num(), omp_get_num_threads());
    worst_overlap = plane_wall_range<Model>(in, force, torque, on_wall_force, on_wall_torque, begin, end);
  }
  return worst_overlap;
}

}  // namespace

std::pair<std::size_t, std::size_t> candidates_among(std::span<const Index> candidates, std::size_t first_grain,
                                                     std::size_t last_grain) {
  const auto begin = std::lower_bound(candidates.begin(), candidates.end(), static_cast<Index>(first_grain));
  const auto end = std::lower_bound(begin, candidates.end(), static_cast<Index>(last_grain));
  return {static_cast<std::size_t>(begin - candidates.begin()), static_cast<std::size_t>(end - candidates.begin())};
}

PlaneWallInput plane_wall_input(const Wall& wall, std::span<const Index> candidates, const Particles& grains,
                                double time_step) {
  PlaneWallInput in;
  in.candidates = candidates.data();
  in.count = candidates.size();
  in.position = grains.position.data();
  in.velocity = grains.velocity.data();
  in.spin = grains.spin.data();
  in.radius = grains.radius.data();
  in.mass = grains.mass.data();
  in.point = wall.plane.point;
  in.normal = wall.plane.normal;
  in.wall_velocity = wall.current_velocity();
  in.reference = wall.reference_point();
  in.law = wall.law;
  in.time_step = time_step;
  return in;
}

double plane_wall_contacts(const PlaneWallInput& in, Vec3* force, Vec3* torque, Vec3* on_wall_force,
                           Vec3* on_wall_torque, bool parallel) {
  return with_tangential_law(in.law.tangential, [&]<class Tangential>() {
    return plane_wall_loop<GranularModel<Tangential>>(in, force, torque, on_wall_force, on_wall_torque, parallel);
  });
}

double plane_wall_contacts(const PlaneWallInput& in, Vec3* force, Vec3* torque, Vec3* on_wall_force,
                           Vec3* on_wall_torque, std::size_t begin, std::size_t end) {
  return with_tangential_law(in.law.tangential, [&]<class Tangential>() {
    return plane_wall_range<GranularModel<Tangential>>(in, force, torque, on_wall_force, on_wall_torque, begin, end);
  });
}

}  // namespace pendular
