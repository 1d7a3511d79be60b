#pragma once
// Grain-grain and grain-wall contact law (PHYSICS.md, "Contact law"): linear normal spring, viscous
// normal damping set by a restitution coefficient, Coulomb friction regularized by a viscosity (no
// tangential spring), plus an optional adhesive normal term supplied by the caller at compile time.
// Sign convention of the paper: normal force positive in compression.
#include <cmath>
#include <numbers>

#include "engine/types.hpp"

namespace pendular {

// Raw inputs of a pair law, as a card or manifest states them.
struct ContactLawParameters {
  double normal_stiffness = 1e3;        // k_n, N/m (paper)
  double restitution = 0.3;             // e_n, PHYSICS.md default
  double friction = 0.4;                // mu (paper, during shear)
  double tangential_damping_ratio = 1;  // gamma_t / gamma_n, PHYSICS.md default
};

// Derived coefficients, computed once per law (raw input stays apart from what the kernel uses).
struct ContactLaw {
  double normal_stiffness = 0;
  double sqrt_stiffness = 0;
  double damping_factor = 0;  // gamma_n = damping_factor * sqrt(m_eff k_n)
  double friction = 0;
  double tangential_damping_ratio = 1;

  static ContactLaw from(const ContactLawParameters& p);
  double normal_damping(double effective_mass) const {
    return damping_factor * sqrt_stiffness * std::sqrt(effective_mass);
  }
};

// 2 |ln e| / sqrt(pi^2 + ln^2 e): twice the damping ratio of the linear spring-dashpot whose
// rebound over initial speed is exactly e when the contact ends at zero overlap.
inline double damping_factor_for_restitution(double restitution) {
  const double log_e = std::log(restitution);
  return 2.0 * std::abs(log_e) / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
}

inline ContactLaw ContactLaw::from(const ContactLawParameters& p) {
  ContactLaw law;
  law.normal_stiffness = p.normal_stiffness;
  law.sqrt_stiffness = std::sqrt(p.normal_stiffness);
  law.damping_factor = damping_factor_for_restitution(p.restitution);
  law.friction = p.friction;
  law.tangential_damping_ratio = p.tangential_damping_ratio;
  return law;
}

// Guide for the time step (PHYSICS.md): dt_c = pi sqrt(m_eff,min / k_n) / 10.
inline double critical_time_step_guide(double smallest_effective_mass, double normal_stiffness) {
  return std::numbers::pi * std::sqrt(smallest_effective_mass / normal_stiffness) / 10.0;
}

// What one pair exerts: force on the first body (the second gets the opposite), and the torque
// direction n x f_t, which each body multiplies by its own lever arm.
struct PairForce {
  Vec3 force_on_first = Vec3::Zero();
  Vec3 torque_axis = Vec3::Zero();  // n x f_t(on first); torque on first = R_1 * this, on second = R_2 * this
  double normal_force = 0;          // f_n = f_e + f_d + f_c, positive in compression
  double elastic_force = 0;         // f_e
};

// normal: unit vector from the first body to the second; gap: delta_n (negative = overlap);
// relative_velocity: velocity of the second body's surface point minus the first's, at the contact.
// adhesive_force: f_c (<= 0), already evaluated by the caller's adhesive part.
// `damping`: gamma_n of the pair, law.normal_damping(m_eff), which callers may precompute per pair.
inline PairForce evaluate_contact_damped(const ContactLaw& law, double damping, const Vec3& normal, double gap,
                                         const Vec3& relative_velocity, double adhesive_force) {
  PairForce out;
  const double normal_speed = relative_velocity.dot(normal);  // > 0 when separating
  double normal_force = adhesive_force;
  if (gap < 0.0) {
    out.elastic_force = -law.normal_stiffness * gap;  // f_e = k_n max(0, -delta_n)
    normal_force += out.elastic_force - damping * normal_speed;  // f_d = -gamma_n v_n
    const Vec3 sliding = relative_velocity - normal_speed * normal;
    const double sliding_sq = sliding.squaredNorm();
    const double gamma_t = law.tangential_damping_ratio * damping;
    const double threshold = law.friction * out.elastic_force;  // Coulomb threshold from f_e alone
    // f_t = min(gamma_t |v_t|, mu f_e) v_t/|v_t|, acting on the first body along the second's slip.
    const double scale = (gamma_t * gamma_t * sliding_sq <= threshold * threshold)
                             ? gamma_t
                             : threshold / std::sqrt(sliding_sq);
    const Vec3 tangential = scale * sliding;
    out.torque_axis = normal.cross(tangential);
    out.force_on_first = tangential;
  }
  out.normal_force = normal_force;
  out.force_on_first -= normal_force * normal;
  return out;
}

inline PairForce evaluate_contact(const ContactLaw& law, double effective_mass, const Vec3& normal, double gap,
                                  const Vec3& relative_velocity, double adhesive_force) {
  return evaluate_contact_damped(law, law.normal_damping(effective_mass), normal, gap, relative_velocity, adhesive_force);
}

}  // namespace pendular
