#pragma once
// The parts of a contact law, each written once as lane arithmetic on doubles (no Eigen, no
// branches but selects), so that the vectorized pair and plane-wall loops and the scalar cylinder loop
// inline the same code (docs/physics.md, "Contact law"). Sign convention of the paper: a normal force
// is positive in compression. "First" and "second" are the two bodies; n runs from the first to the
// second, and the slip is the second's contact point relative to the first's.
#include <algorithm>
#include <cmath>

#include "engine/capillary_law.hpp"

namespace pendular {

// --- Normal part -------------------------------------------------------------------------------

struct NormalResponse {
  double elastic;  // f_e = k_n max(0, -delta_n), the Coulomb threshold's base
  double force;    // f_e + f_d, f_d = -gamma_n v_n while touching; 0 apart
};

// Linear spring with viscous damping (docs/physics.md, "Normal force").
struct LinearSpringDashpot {
  [[gnu::always_inline]] static inline NormalResponse respond(double k_n, double gamma_n, double gap,
                                                              double normal_speed) {
    const bool touching = gap < 0.0;
    const double elastic = touching ? -k_n * gap : 0.0;
    return {elastic, touching ? elastic - gamma_n * normal_speed : 0.0};
  }
};

// --- Tangential part ---------------------------------------------------------------------------

struct TangentialInput {
  double nx, ny, nz;   // unit normal, first to second
  double sx, sy, sz;   // sliding velocity in the tangent plane, m/s
  double threshold;    // mu f_e, N
  double gamma_t;      // N s/m
  double k_t;          // N/m (spring law)
  double inverse_k_t;  // 1 / k_t
  double advance;      // s the history moves on: the time step in a step, 0 in a re-evaluation
  bool touching;
};

struct TangentialResponse {
  double tx, ty, tz;  // f_t on the first body, N (the second gets the opposite)
  double hx, hy, hz;  // the history after this evaluation, m (spring law; 0 otherwise)
};

// f_t = min(gamma_t |v_t|, mu f_e) v_t / |v_t| (docs/physics.md, "Tangential force", law 2): no
// history, so no static friction.
struct CoulombViscous {
  static constexpr bool has_history = false;
  [[gnu::always_inline]] static inline TangentialResponse respond(const TangentialInput& in, double, double, double) {
    const double sliding_sq = in.sx * in.sx + in.sy * in.sy + in.sz * in.sz;
    const double capped = in.threshold / std::sqrt(sliding_sq);
    const double scale =
        in.touching ? (in.gamma_t * in.gamma_t * sliding_sq <= in.threshold * in.threshold ? in.gamma_t : capped) : 0.0;
    return {scale * in.sx, scale * in.sy, scale * in.sz, 0.0, 0.0, 0.0};
  }
};

// Cundall-Strack (docs/physics.md, "Tangential force", law 1): the history xi is the second body's
// tangential displacement relative to the first since the contact began. Each evaluation turns xi
// into the current tangent plane keeping its length (the pair turned as a rigid body; projecting
// alone would shorten it at second order in the angle), adds advance v_t, and tries
// f_t = k_t xi + gamma_t v_t; beyond mu f_e the force is scaled back onto the cap and xi set to
// (f_t - gamma_t v_t) / k_t, the elastic part of the capped force. Apart, xi is erased.
struct CoulombSpring {
  static constexpr bool has_history = true;
  [[gnu::always_inline]] static inline TangentialResponse respond(const TangentialInput& in, double hx, double hy,
                                                                  double hz) {
    const double along = hx * in.nx + hy * in.ny + hz * in.nz;
    const double px = hx - along * in.nx, py = hy - along * in.ny, pz = hz - along * in.nz;
    const double before = hx * hx + hy * hy + hz * hz, after = px * px + py * py + pz * pz;
    // Lanes with no history (after = 0) select 1; their 0 / 0 is never used.
    const double keep = after > 0.0 ? std::sqrt(before / after) : 1.0;
    const double xx = keep * px + in.advance * in.sx, xy = keep * py + in.advance * in.sy,
                 xz = keep * pz + in.advance * in.sz;
    const double fx = in.k_t * xx + in.gamma_t * in.sx, fy = in.k_t * xy + in.gamma_t * in.sy,
                 fz = in.k_t * xz + in.gamma_t * in.sz;
    const double trial_sq = fx * fx + fy * fy + fz * fz;
    const bool sliding = trial_sq > in.threshold * in.threshold;
    const double scale = sliding ? in.threshold / std::sqrt(trial_sq) : 1.0;
    const double tx = in.touching ? scale * fx : 0.0, ty = in.touching ? scale * fy : 0.0,
                 tz = in.touching ? scale * fz : 0.0;
    // Sliding, the spring keeps the capped force less the dashpot's share (k_t xi = f_t - gamma_t v_t, as
    // Luding 2008 and LAMMPS gran/hooke/history): a spring set to the whole f_t would store the dashpot's
    // force as elastic energy and give it back on the next step.
    const double rx = sliding ? (tx - in.gamma_t * in.sx) * in.inverse_k_t : xx,
                 ry = sliding ? (ty - in.gamma_t * in.sy) * in.inverse_k_t : xy,
                 rz = sliding ? (tz - in.gamma_t * in.sz) * in.inverse_k_t : xz;
    return {tx, ty, tz, in.touching ? rx : 0.0, in.touching ? ry : 0.0, in.touching ? rz : 0.0};
  }
};

// --- Adhesive part -----------------------------------------------------------------------------

// Dry contacts, and every grain-wall contact (walls are dry: docs/physics.md).
struct NoAdhesion {
  static constexpr bool acts = false;
};

// Eq. cohesion-law (Soulie et al.) for the bonds of wet runs: engine/capillary_law.hpp.
struct SoulieCapillary {
  static constexpr bool acts = true;
  [[gnu::always_inline]] static inline double attraction(double scaled_exp_b, double scaled_c, double decay,
                                                         double gap) {
    return capillary_attraction(scaled_exp_b, scaled_c, decay, gap);
  }
};

}  // namespace pendular
