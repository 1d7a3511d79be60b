#include <catch2/catch.hpp>

#include "engine/contact_law.hpp"

using namespace pendular;

TEST_CASE("damping factor matches the restitution formula", "[contact_law]") {
  // 2|ln e| / sqrt(pi^2 + ln^2 e); ln 0.3 = -1.2039728, so 2.4079456 / sqrt(9.8696044 + 1.4495505) = 0.7157143.
  CHECK(damping_factor_for_restitution(0.3) == Approx(0.7157142610).epsilon(1e-9));
  CHECK(damping_factor_for_restitution(1.0) == 0.0);
  // ln 0.1 = -2.3025851: 4.6051702 / sqrt(9.8696044 + 5.3018981) = 1.1823101.
  CHECK(damping_factor_for_restitution(0.1) == Approx(1.1823100676).epsilon(1e-9));
}

TEST_CASE("static overlap gives the linear spring force", "[contact_law]") {
  const ContactLaw law = ContactLaw::from({1e3, 0.3, 0.4, 1.0});
  // Overlap 1e-5 m, k_n = 1e3 N/m: f_e = 1e-2 N, pushing the first body along -n.
  const PairForce f = evaluate_contact(law, 1e-5, Vec3::UnitX(), -1e-5, Vec3::Zero(), 0.0);
  CHECK(f.elastic_force == Approx(1e-2));
  CHECK(f.normal_force == Approx(1e-2));
  CHECK(f.force_on_first.x() == Approx(-1e-2));
  CHECK(f.force_on_first.tail<2>().norm() == 0.0);
}

TEST_CASE("normal damping opposes the approach", "[contact_law]") {
  const ContactLaw law = ContactLaw::from({1e3, 0.3, 0.4, 1.0});
  // m_eff = 4e-6 kg: gamma_n = 0.7157143 * sqrt(4e-6 * 1e3) = 0.7157143 * 0.0632456 = 0.0452657 N s/m.
  // Closing at 0.1 m/s (v_n = -0.1): f_d = +4.52657e-3 N, added to f_e = 1e-2 N.
  const PairForce f = evaluate_contact(law, 4e-6, Vec3::UnitX(), -1e-5, Vec3(-0.1, 0, 0), 0.0);
  CHECK(f.normal_force == Approx(1e-2 + 4.52657e-3).epsilon(1e-5));
}

TEST_CASE("friction: viscous below the Coulomb threshold, Coulomb above", "[contact_law]") {
  const ContactLaw law = ContactLaw::from({1e3, 0.3, 0.4, 1.0});
  const double m_eff = 4e-6;
  const double gamma_t = law.normal_damping(m_eff);  // 0.0452657 N s/m (ratio 1)
  // Coulomb threshold mu f_e = 0.4 * 1e-2 = 4e-3 N; crossover slip speed 4e-3 / 0.0452657 = 0.0884 m/s.
  SECTION("slow slip: f_t = gamma_t v_t") {
    const PairForce f = evaluate_contact(law, m_eff, Vec3::UnitX(), -1e-5, Vec3(0, 0.01, 0), 0.0);
    CHECK(f.force_on_first.y() == Approx(gamma_t * 0.01));
  }
  SECTION("fast slip: f_t = mu f_e along the slip") {
    const PairForce f = evaluate_contact(law, m_eff, Vec3::UnitX(), -1e-5, Vec3(0, 1.0, 0), 0.0);
    CHECK(f.force_on_first.y() == Approx(4e-3));
    // Torque axis n x f_t = x x (4e-3 y) = 4e-3 z.
    CHECK(f.torque_axis.z() == Approx(4e-3));
  }
  SECTION("the threshold comes from f_e alone, so an adhesive pull leaves it unchanged") {
    const PairForce f = evaluate_contact(law, m_eff, Vec3::UnitX(), -1e-5, Vec3(0, 1.0, 0), -5e-3);
    CHECK(f.force_on_first.y() == Approx(4e-3));
    CHECK(f.normal_force == Approx(1e-2 - 5e-3));
  }
}

TEST_CASE("no force across a gap without adhesion", "[contact_law]") {
  const ContactLaw law = ContactLaw::from({1e3, 0.3, 0.4, 1.0});
  const PairForce f = evaluate_contact(law, 4e-6, Vec3::UnitX(), 1e-6, Vec3(-1, 1, 0), 0.0);
  CHECK(f.force_on_first.norm() == 0.0);
  CHECK(f.normal_force == 0.0);
}
