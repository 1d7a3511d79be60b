#pragma once
// A contact model is a normal, a tangential and an adhesive part (engine/contact/laws.hpp) composed at
// compile time; the pair, plane-wall and cylinder loops call ContactModel<...>::respond for each
// contact, and with_tangential_law picks the compiled combination a manifest names.
#include "engine/contact/laws.hpp"
#include "engine/contact/parameters.hpp"
#include "engine/types.hpp"

namespace pendular {

struct ContactInput {
  double nx, ny, nz;  // unit normal, first to second
  double gap;         // delta_n, m (negative = overlap)
  double ux, uy, uz;  // the second's contact point relative to the first's, m/s
  double k_n, gamma_n, mu, k_t, inverse_k_t, gamma_t;
  double advance;     // s: the time step when the history moves on, 0 in a re-evaluation
  double hx, hy, hz;  // tangential history before, m (spring law)
};

struct ContactResponse {
  double fx, fy, fz;    // on the first body, N: f_t - (f_e + f_d) n (the adhesive part is the caller's)
  double tx, ty, tz;    // f_t alone: the torque on a body is its lever arm times n x f_t
  double normal_force;  // f_e + f_d, N, positive in compression
  double elastic;       // f_e, N
  double hx, hy, hz;    // tangential history after, m
};

template <class Normal, class Tangential, class Adhesive>
struct ContactModel {
  using normal_part = Normal;
  using tangential_part = Tangential;
  using adhesive_part = Adhesive;

  [[gnu::always_inline]] static inline ContactResponse respond(const ContactInput& in) {
    const double normal_speed = in.ux * in.nx + in.uy * in.ny + in.uz * in.nz;  // > 0 when separating
    const NormalResponse normal = Normal::respond(in.k_n, in.gamma_n, in.gap, normal_speed);
    const TangentialInput t{in.nx,
                            in.ny,
                            in.nz,
                            in.ux - normal_speed * in.nx,
                            in.uy - normal_speed * in.ny,
                            in.uz - normal_speed * in.nz,
                            in.mu * normal.elastic,  // the Coulomb threshold from f_e alone
                            in.gamma_t,
                            in.k_t,
                            in.inverse_k_t,
                            in.advance,
                            in.gap < 0.0};
    const TangentialResponse tangential = Tangential::respond(t, in.hx, in.hy, in.hz);
    return {tangential.tx - normal.force * in.nx,
            tangential.ty - normal.force * in.ny,
            tangential.tz - normal.force * in.nz,
            tangential.tx,
            tangential.ty,
            tangential.tz,
            normal.force,
            normal.elastic,
            tangential.hx,
            tangential.hy,
            tangential.hz};
  }
};

// Grain-grain and grain-wall contacts: linear spring-dashpot normal part, the given tangential and
// adhesive parts.
template <class Tangential, class Adhesive = NoAdhesion>
using GranularModel = ContactModel<LinearSpringDashpot, Tangential, Adhesive>;

// Calls run.template operator()<Tangential>() with the tangential part registered for `law`.
template <typename Run>
decltype(auto) with_tangential_law(TangentialLaw law, Run&& run) {
  if (law == TangentialLaw::viscous) return run.template operator()<CoulombViscous>();
  return run.template operator()<CoulombSpring>();
}

// What one contact exerts, as vectors: the scalar callers' (tests, tools) view of respond.
struct PairForce {
  Vec3 force_on_first = Vec3::Zero();
  Vec3 torque_axis = Vec3::Zero();  // n x f_t(on first): torque on first = R_1 * this, on second = R_2 * this
  double normal_force = 0;          // f_n = f_e + f_d + f_c, positive in compression
  double elastic_force = 0;         // f_e
  Vec3 history = Vec3::Zero();      // tangential history after the evaluation (spring law)
};

// One contact by `law`: normal from the first body to the second, gap delta_n, relative_velocity the
// second's contact point relative to the first's, adhesive_force f_c (<= 0, added along the normal),
// `advance` and `history` as in ContactInput.
inline PairForce evaluate_contact(const ContactLaw& law, double effective_mass, const Vec3& normal, double gap,
                                  const Vec3& relative_velocity, double adhesive_force, double time_step,
                                  double advance = 0.0, const Vec3& history = Vec3::Zero()) {
  const double gamma_n = law.normal_damping(effective_mass);
  const ContactInput in{normal.x(),
                        normal.y(),
                        normal.z(),
                        gap,
                        relative_velocity.x(),
                        relative_velocity.y(),
                        relative_velocity.z(),
                        law.normal_stiffness,
                        gamma_n,
                        law.friction,
                        law.tangential_stiffness,
                        law.inverse_tangential_stiffness,
                        law.tangential_damping(effective_mass, gamma_n, time_step),
                        advance,
                        history.x(),
                        history.y(),
                        history.z()};
  const ContactResponse r =
      with_tangential_law(law.tangential, [&]<class Tangential>() { return GranularModel<Tangential>::respond(in); });
  PairForce out;
  const Vec3 t(r.tx, r.ty, r.tz);
  out.force_on_first = Vec3(r.fx, r.fy, r.fz) - adhesive_force * normal;
  out.torque_axis = normal.cross(t);
  out.normal_force = r.normal_force + adhesive_force;
  out.elastic_force = r.elastic;
  out.history = Vec3(r.hx, r.hy, r.hz);
  return out;
}

}  // namespace pendular
