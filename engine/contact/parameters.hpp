#pragma once
// The contact law's parameters, described once (docs/physics.md, "Contact law"). The table
// contact_parameter_fields drives everything that names a parameter: the manifest loader, provenance,
// sample identity, checkpoints and the bench cache key; a new parameter is one member and one row.
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string_view>

namespace pendular {

// The tangential law of a contact (docs/physics.md, "Tangential force").
enum class TangentialLaw {
  spring = 0,   // Cundall-Strack spring-dashpot capped at Coulomb: static friction (the default)
  viscous = 1,  // viscous regularization capped at Coulomb, no spring: the paper's sentence read literally
};

struct TangentialLawName {
  std::string_view keyword;  // as a manifest writes it under contact.tangential
  TangentialLaw law;
  std::string_view meaning;
};

// The registry from a manifest's keyword to the law; the kernels are compiled for each entry.
inline constexpr std::array<TangentialLawName, 2> tangential_laws{{
    {"spring", TangentialLaw::spring, "Cundall-Strack spring-dashpot with the Coulomb cap (static friction)"},
    {"viscous", TangentialLaw::viscous, "viscous regularization with the Coulomb cap (no static friction)"},
}};

inline std::optional<TangentialLaw> tangential_law_named(std::string_view keyword) {
  for (const auto& entry : tangential_laws)
    if (entry.keyword == keyword) return entry.law;
  return std::nullopt;
}

inline std::string_view keyword_of(TangentialLaw law) {
  for (const auto& entry : tangential_laws)
    if (entry.law == law) return entry.keyword;
  return "unknown";
}

// Raw inputs of a contact law, as a card or manifest states them.
struct ContactLawParameters {
  double normal_stiffness = 1e3;  // k_n, N/m (paper)
  double restitution = 0.3;       // e_n (the paper: "adjusted"; docs/physics.md)
  double friction = 0.4;          // mu (paper, during shear)
  TangentialLaw tangential = TangentialLaw::spring;
  // Spring law: k_t / k_n; 2/7 makes the tangential period of two spheres with spin equal the normal one.
  double tangential_stiffness_ratio = 2.0 / 7.0;
  double tangential_damping_ratio = 1.0;  // spring law: gamma_t / gamma_n (the paper's "regularization")
  // Viscous law: gamma_t = eta m_t / dt, m_t = (2/7) m_eff; eta = 0.5 is half the onset of chatter in
  // a packing, measured in tests/engine/test_tangential_stability.cpp.
  double viscous_fraction = 0.5;
};

// Where a parameter's value comes from.
enum class ParameterSource {
  manifest_required,  // a key of the manifest's `contact:` section that must be given
  manifest_optional,  // a key there that may be left out (the default above applies)
  card,               // the material card (friction), not the manifest
};

// One numeric parameter: its manifest key under `contact:`, unit, member and admissible range.
struct ContactParameterField {
  std::string_view key;
  std::string_view unit;  // "N/m" or "" (dimensionless)
  double ContactLawParameters::*member;
  double lower, upper;  // admissible range, upper included
  bool lower_open;      // the lower bound itself is refused
  ParameterSource source;
  std::string_view meaning;
};

inline constexpr double unbounded = std::numeric_limits<double>::infinity();

inline constexpr std::array<ContactParameterField, 6> contact_parameter_fields{{
    {"normal_stiffness", "N/m", &ContactLawParameters::normal_stiffness, 0.0, unbounded, true,
     ParameterSource::manifest_required, "k_n, linear normal spring"},
    {"restitution", "", &ContactLawParameters::restitution, 0.0, 1.0, true, ParameterSource::manifest_required,
     "e_n, sets the normal damping gamma_n"},
    {"friction", "", &ContactLawParameters::friction, 0.0, unbounded, false, ParameterSource::card,
     "mu, Coulomb coefficient"},
    {"tangential_stiffness_ratio", "", &ContactLawParameters::tangential_stiffness_ratio, 0.0, unbounded, true,
     ParameterSource::manifest_optional, "k_t / k_n, spring law"},
    {"tangential_damping_ratio", "", &ContactLawParameters::tangential_damping_ratio, 0.0, unbounded, false,
     ParameterSource::manifest_optional, "gamma_t / gamma_n, spring law"},
    {"viscous_fraction", "", &ContactLawParameters::viscous_fraction, 0.0, 2.0, true,
     ParameterSource::manifest_optional,
     "eta: gamma_t = eta (2/7) m_eff / dt, viscous law (an isolated pair is stable below 2)"},
}};

// Calls visit(name, value) for every parameter in a fixed order, the law's keyword included as a
// number (its enum value): what identities, cache keys and checkpoints record.
template <typename Visit>
void for_each_contact_value(const ContactLawParameters& p, Visit&& visit) {
  visit(std::string_view("tangential"), static_cast<double>(p.tangential));
  for (const auto& field : contact_parameter_fields) visit(field.key, p.*field.member);
}

// The inverse of for_each_contact_value: `next()` yields the values in the same order.
template <typename Next>
ContactLawParameters read_contact_values(Next&& next) {
  ContactLawParameters p;
  p.tangential = static_cast<TangentialLaw>(static_cast<int>(next()));
  for (const auto& field : contact_parameter_fields) p.*field.member = next();
  return p;
}

// Coefficients derived once per law from the raw parameters (the raw input stays apart).
struct ContactLaw {
  double normal_stiffness = 0;
  double sqrt_stiffness = 0;
  double damping_factor = 0;  // gamma_n = damping_factor * sqrt(m_eff k_n)
  double friction = 0;
  TangentialLaw tangential = TangentialLaw::spring;
  double tangential_stiffness = 0;          // k_t, N/m
  double inverse_tangential_stiffness = 0;  // 1 / k_t (0 when k_t = 0): the kernels multiply
  double tangential_damping_ratio = 1;
  double viscous_fraction = 0;

  static ContactLaw from(const ContactLawParameters& p);
  double normal_damping(double effective_mass) const {
    return damping_factor * sqrt_stiffness * std::sqrt(effective_mass);
  }
  // gamma_t of a pair (effective mass m_eff, normal damping gamma_n) at time step dt.
  double tangential_damping(double effective_mass, double gamma_n, double time_step) const {
    return tangential == TangentialLaw::spring ? tangential_damping_ratio * gamma_n
                                               : viscous_fraction * (2.0 / 7.0) * effective_mass / time_step;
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
  law.tangential = p.tangential;
  law.tangential_stiffness = p.tangential_stiffness_ratio * p.normal_stiffness;
  law.inverse_tangential_stiffness = law.tangential_stiffness > 0.0 ? 1.0 / law.tangential_stiffness : 0.0;
  law.tangential_damping_ratio = p.tangential_damping_ratio;
  law.viscous_fraction = p.viscous_fraction;
  return law;
}

// Guide for the time step (docs/physics.md): dt_c = pi sqrt(m_eff,min / k_n) / 10.
inline double critical_time_step_guide(double smallest_effective_mass, double normal_stiffness) {
  return std::numbers::pi * std::sqrt(smallest_effective_mass / normal_stiffness) / 10.0;
}

}  // namespace pendular
