#include <catch2/catch.hpp>

#include "engine/contact/model.hpp"

using namespace pendular;

TEST_CASE("damping factor matches the restitution formula", "[contact_law]") {
  // 2|ln e| / sqrt(pi^2 + ln^2 e); ln 0.3 = -1.2039728, so 2.4079456 / sqrt(9.8696044 + 1.4495505) = 0.7157143.
  CHECK(damping_factor_for_restitution(0.3) == Approx(0.7157142610).epsilon(1e-9));
  CHECK(damping_factor_for_restitution(1.0) == 0.0);
  // ln 0.1 = -2.3025851: 4.6051702 / sqrt(9.8696044 + 5.3018981) = 1.1823101.
  CHECK(damping_factor_for_restitution(0.1) == Approx(1.1823100676).epsilon(1e-9));
}

namespace {
// k_n = 1e3 N/m, e_n = 0.3, mu = 0.4, with the given tangential law and the defaults otherwise
// (k_t = 2/7 k_n = 285.714 N/m, gamma_t = gamma_n for the spring; eta = 0.5 for the viscous law).
ContactLaw glass(TangentialLaw tangential) {
  ContactLawParameters p;
  p.tangential = tangential;
  return ContactLaw::from(p);
}
constexpr double dt = 1e-6;
}  // namespace

TEST_CASE("static overlap gives the linear spring force", "[contact_law]") {
  const ContactLaw law = glass(TangentialLaw::spring);
  // Overlap 1e-5 m, k_n = 1e3 N/m: f_e = 1e-2 N, pushing the first body along -n.
  const PairForce f = evaluate_contact(law, 1e-5, Vec3::UnitX(), -1e-5, Vec3::Zero(), 0.0, dt);
  CHECK(f.elastic_force == Approx(1e-2));
  CHECK(f.normal_force == Approx(1e-2));
  CHECK(f.force_on_first.x() == Approx(-1e-2));
  CHECK(f.force_on_first.tail<2>().norm() == 0.0);
}

TEST_CASE("normal damping opposes the approach", "[contact_law]") {
  const ContactLaw law = glass(TangentialLaw::spring);
  // m_eff = 4e-6 kg: gamma_n = 0.7157143 * sqrt(4e-6 * 1e3) = 0.7157143 * 0.0632456 = 0.0452657 N s/m.
  // Closing at 0.1 m/s (v_n = -0.1): f_d = +4.52657e-3 N, added to f_e = 1e-2 N.
  const PairForce f = evaluate_contact(law, 4e-6, Vec3::UnitX(), -1e-5, Vec3(-0.1, 0, 0), 0.0, dt);
  CHECK(f.normal_force == Approx(1e-2 + 4.52657e-3).epsilon(1e-5));
}

TEST_CASE("viscous law: viscous below the Coulomb threshold, Coulomb above", "[contact_law]") {
  const ContactLaw law = glass(TangentialLaw::viscous);
  const double m_eff = 4e-6;
  // gamma_t = eta (2/7) m_eff / dt = 0.5 * 2/7 * 4e-6 / 1e-6 = 0.571429 N s/m. Coulomb threshold
  // mu f_e = 0.4 * 1e-2 = 4e-3 N; crossover slip speed 4e-3 / 0.571429 = 0.007 m/s.
  SECTION("slow slip: f_t = gamma_t v_t") {
    const PairForce f = evaluate_contact(law, m_eff, Vec3::UnitX(), -1e-5, Vec3(0, 0.001, 0), 0.0, dt);
    CHECK(f.force_on_first.y() == Approx(5.71429e-4).epsilon(1e-5));
    CHECK(f.history.norm() == 0.0);  // no history in this law
  }
  SECTION("fast slip: f_t = mu f_e along the slip") {
    const PairForce f = evaluate_contact(law, m_eff, Vec3::UnitX(), -1e-5, Vec3(0, 1.0, 0), 0.0, dt);
    CHECK(f.force_on_first.y() == Approx(4e-3));
    // Torque axis n x f_t = x x (4e-3 y) = 4e-3 z.
    CHECK(f.torque_axis.z() == Approx(4e-3));
  }
  SECTION("the threshold comes from f_e alone, so an adhesive pull leaves it unchanged") {
    const PairForce f = evaluate_contact(law, m_eff, Vec3::UnitX(), -1e-5, Vec3(0, 1.0, 0), -5e-3, dt);
    CHECK(f.force_on_first.y() == Approx(4e-3));
    CHECK(f.normal_force == Approx(1e-2 - 5e-3));
  }
  SECTION("gamma_t halves when the time step doubles") {
    CHECK(law.tangential_damping(m_eff, 0.0, 2 * dt) == Approx(0.5 * law.tangential_damping(m_eff, 0.0, dt)));
  }
}

TEST_CASE("spring law: static friction from the history, Coulomb beyond it", "[contact_law]") {
  const ContactLaw law = glass(TangentialLaw::spring);
  const double m_eff = 4e-6;
  CHECK(law.tangential_stiffness == Approx(285.714286));
  // f_e = 1e-2 N, cap mu f_e = 4e-3 N, i.e. a history of 4e-3 / 285.714 = 1.4e-5 m.
  SECTION("at rest, a stretched spring holds: f_t = k_t xi, history kept") {
    const PairForce f = evaluate_contact(law, m_eff, Vec3::UnitX(), -1e-5, Vec3::Zero(), 0.0, dt, dt, Vec3(0, 1e-5, 0));
    CHECK(f.force_on_first.y() == Approx(2.857143e-3));
    CHECK(f.history.y() == Approx(1e-5));
  }
  SECTION("beyond the cap: f_t = mu f_e, history cut back to k_t |xi| = mu f_e") {
    const PairForce f = evaluate_contact(law, m_eff, Vec3::UnitX(), -1e-5, Vec3::Zero(), 0.0, dt, dt, Vec3(0, 2e-5, 0));
    CHECK(f.force_on_first.y() == Approx(4e-3));
    CHECK(f.history.y() == Approx(1.4e-5));
    CHECK(law.tangential_stiffness * f.history.norm() == Approx(law.friction * f.elastic_force));
  }
  SECTION("a step of slip adds v_t dt to the history; the dashpot adds gamma_t v_t") {
    // xi = 0.01 m/s * 1e-6 s = 1e-8 m; f_t = 285.714 * 1e-8 + 0.0452657 * 0.01 = 2.857e-6 + 4.52657e-4 N.
    const PairForce f = evaluate_contact(law, m_eff, Vec3::UnitX(), -1e-5, Vec3(0, 0.01, 0), 0.0, dt, dt);
    CHECK(f.history.y() == Approx(1e-8));
    CHECK(f.force_on_first.y() == Approx(2.857143e-6 + 4.52657e-4).epsilon(1e-5));
    // A re-evaluation (advance 0) does not move the history on.
    const PairForce again = evaluate_contact(law, m_eff, Vec3::UnitX(), -1e-5, Vec3::Zero(), 0.0, dt, 0.0, f.history);
    CHECK(again.history.y() == Approx(1e-8));
  }
  SECTION("a history off the tangent plane is turned into it, keeping its length") {
    // (5e-6, 5e-6, 0) with n = x: length 7.0711e-6 m, turned onto y; f_t = 285.714 * 7.0711e-6 = 2.0203e-3 N.
    const PairForce f =
        evaluate_contact(law, m_eff, Vec3::UnitX(), -1e-5, Vec3::Zero(), 0.0, dt, dt, Vec3(5e-6, 5e-6, 0));
    CHECK(f.history.x() == 0.0);
    CHECK(f.history.y() == Approx(7.0710678e-6));
    CHECK(f.force_on_first.y() == Approx(2.0203051e-3));
  }
  SECTION("apart, the history is erased") {
    const PairForce f = evaluate_contact(law, m_eff, Vec3::UnitX(), 1e-7, Vec3::Zero(), 0.0, dt, dt, Vec3(0, 1e-5, 0));
    CHECK(f.history.norm() == 0.0);
    CHECK(f.force_on_first.norm() == 0.0);
  }
}

TEST_CASE("no force across a gap without adhesion", "[contact_law]") {
  for (const TangentialLaw tangential : {TangentialLaw::spring, TangentialLaw::viscous}) {
    const PairForce f = evaluate_contact(glass(tangential), 4e-6, Vec3::UnitX(), 1e-6, Vec3(-1, 1, 0), 0.0, dt);
    CHECK(f.force_on_first.norm() == 0.0);
    CHECK(f.normal_force == 0.0);
  }
}

TEST_CASE("the contact parameters' description covers every parameter once", "[contact_law]") {
  // Writing and reading the values back through the description gives the parameters again; a
  // parameter left out of the table (or read in another order) fails here.
  ContactLawParameters p;
  p.normal_stiffness = 1234, p.restitution = 0.5, p.friction = 0.7, p.tangential = TangentialLaw::viscous;
  p.tangential_stiffness_ratio = 0.3, p.tangential_damping_ratio = 2.5, p.viscous_fraction = 0.4;
  std::vector<double> values;
  for_each_contact_value(p, [&](std::string_view, double v) { values.push_back(v); });
  CHECK(values.size() == 1 + contact_parameter_fields.size());
  std::size_t at = 0;
  const ContactLawParameters q = read_contact_values([&] { return values.at(at++); });
  CHECK(q.normal_stiffness == 1234);
  CHECK(q.restitution == 0.5);
  CHECK(q.friction == 0.7);
  CHECK(q.tangential == TangentialLaw::viscous);
  CHECK(q.tangential_stiffness_ratio == 0.3);
  CHECK(q.tangential_damping_ratio == 2.5);
  CHECK(q.viscous_fraction == 0.4);
  CHECK(sizeof(ContactLawParameters) == sizeof(double) * contact_parameter_fields.size() + sizeof(double));
  CHECK(tangential_law_named("spring") == TangentialLaw::spring);
  CHECK(tangential_law_named("viscous") == TangentialLaw::viscous);
  CHECK_FALSE(tangential_law_named("sticky").has_value());
}
