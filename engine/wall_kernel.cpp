#include "engine/wall_kernel.hpp"

#include <algorithm>
#include <cmath>

namespace pendular {

namespace {

// One candidate's contact, written to the grain's sums and the wall's columns; returns its overlap over
// radius (0 when apart). Its fields are the loop's invariants, copied out of the input so that the compiler
// keeps them in registers (through `in` it reloaded, or gathered, each of them).
struct PlaneWallKernel {
  const Index* candidates;
  const double *x, *v, *w, *radius, *mass;
  double *force, *torque, *on_wall_force, *on_wall_torque;
  double px, py, pz, nx, ny, nz, vwx, vwy, vwz, rx, ry, rz, k_n, mu, ratio, damping_scale;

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
        ratio(in.law.tangential_damping_ratio),
        damping_scale(in.law.damping_factor * in.law.sqrt_stiffness) {}

  [[gnu::always_inline]] inline double operator()(std::size_t c) const {
    const std::size_t i = 3 * std::size_t{candidates[c]};
    const double r = radius[candidates[c]];
    // Distance of the center to the plane along its normal, less the radius (plane_proximity).
    const double gap = ((x[i] - px) * -nx + (x[i + 1] - py) * -ny + (x[i + 2] - pz) * -nz) - r;
    const bool touching = gap < 0.0;
    // Relative velocity: the wall's minus the grain's surface point, v_i + r (w_i x n).
    const double ux = vwx - (v[i] + r * (w[i + 1] * nz - w[i + 2] * ny));
    const double uy = vwy - (v[i + 1] + r * (w[i + 2] * nx - w[i] * nz));
    const double uz = vwz - (v[i + 2] + r * (w[i] * ny - w[i + 1] * nx));
    const double normal_speed = ux * nx + uy * ny + uz * nz;
    const double gamma_n = damping_scale * std::sqrt(mass[candidates[c]]);          // m_eff = m_i against a wall
    const double elastic = touching ? -k_n * gap : 0.0;                             // f_e = k_n max(0, -delta_n)
    const double normal_force = touching ? elastic - gamma_n * normal_speed : 0.0;  // + f_d
    const double sx = ux - normal_speed * nx, sy = uy - normal_speed * ny, sz = uz - normal_speed * nz;
    const double sliding_sq = sx * sx + sy * sy + sz * sz;
    const double gamma_t = ratio * gamma_n;
    const double threshold = mu * elastic;
    const double capped = threshold / std::sqrt(sliding_sq);
    const double scale = touching ? (gamma_t * gamma_t * sliding_sq <= threshold * threshold ? gamma_t : capped) : 0.0;
    const double tx = scale * sx, ty = scale * sy, tz = scale * sz;
    const double fx = tx - normal_force * nx, fy = ty - normal_force * ny, fz = tz - normal_force * nz;
    const double ax = ny * tz - nz * ty, ay = nz * tx - nx * tz, az = nx * ty - ny * tx;
    if (touching) {
      force[i] += fx, force[i + 1] += fy, force[i + 2] += fz;
      torque[i] += r * ax, torque[i + 1] += r * ay, torque[i + 2] += r * az;
    }
    // On the wall: -f at the contact point x_i + r n, its torque about the reference.
    const double lx = x[i] + r * nx - rx, ly = x[i + 1] + r * ny - ry, lz = x[i + 2] + r * nz - rz;
    const double gx = touching ? -fx : 0.0, gy = touching ? -fy : 0.0, gz = touching ? -fz : 0.0;
    const std::size_t k = 3 * c;
    on_wall_force[k] = gx, on_wall_force[k + 1] = gy, on_wall_force[k + 2] = gz;
    on_wall_torque[k] = touching ? ly * gz - lz * gy : 0.0;
    on_wall_torque[k + 1] = touching ? lz * gx - lx * gz : 0.0;
    on_wall_torque[k + 2] = touching ? lx * gy - ly * gx : 0.0;
    return touching ? -gap / r : 0.0;
  }
};

}  // namespace

PlaneWallInput plane_wall_input(const Wall& wall, std::span<const Index> candidates, const Particles& grains) {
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
  return in;
}

double plane_wall_contacts(const PlaneWallInput& in, Vec3* force, Vec3* torque, Vec3* on_wall_force,
                           Vec3* on_wall_torque, bool parallel) {
  const PlaneWallKernel kernel(in, force, torque, on_wall_force, on_wall_torque);
  const std::size_t count = in.count;
  double worst_overlap = 0.0;
  // Two loops, not one with an `if` clause: the serial path of `parallel for simd if (...)` was compiled
  // without vectors (perf showed scalar code on one thread).
  if (parallel) {
#pragma omp parallel for simd schedule(simd : static) reduction(max : worst_overlap)
    for (std::size_t c = 0; c < count; ++c) worst_overlap = std::max(worst_overlap, kernel(c));
  } else {
#pragma omp simd reduction(max : worst_overlap)
    for (std::size_t c = 0; c < count; ++c) worst_overlap = std::max(worst_overlap, kernel(c));
  }
  return worst_overlap;
}

}  // namespace pendular
