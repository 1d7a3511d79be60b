#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "engine/contact/laws.hpp"

using namespace pendular;

// The spring law's energy account (docs/physics.md, "Tangential force"), at the law itself: a driver
// moves the second body's contact point at a prescribed slip v_t, doing work f_t . v_t dt a step
// (f_t the force the law returns on the first body, which the driver must balance); the spring
// stores k_t |xi|^2 / 2; the rest is dissipated and may never decrease.
namespace {

constexpr double k_t = 1e3 * 2.0 / 7.0;  // N/m, (2/7) k_n of the unit tests' k_n = 1e3 N/m
constexpr double cap = 1e-3;             // mu f_e, N
constexpr double gamma_t = 0.1;          // N s/m: at 4 mm/s the dashpot alone is 0.4 of the cap
constexpr double dt = 1e-6;              // s

TangentialInput drive(double sx, double sy, double sz, double nx = 0, double ny = 0, double nz = 1,
                      bool touching = true) {
  return {nx, ny, nz, sx, sy, sz, cap, gamma_t, k_t, 1.0 / k_t, dt, touching};
}

struct Account {
  double hx = 0, hy = 0, hz = 0;  // the history, m
  double work = 0;                // J, done by the driver
  double stored() const { return 0.5 * k_t * (hx * hx + hy * hy + hz * hz); }
  double dissipated() const { return work - stored(); }
  TangentialResponse step(const TangentialInput& in) {
    const TangentialResponse r = CoulombSpring::respond(in, hx, hy, hz);
    work += (r.tx * in.sx + r.ty * in.sy + r.tz * in.sz) * in.advance;
    hx = r.hx, hy = r.hy, hz = r.hz;
    return r;
  }
};

// Slip along x: 0 -> +4 mm/s (stick, then slip), held, stopped (stick on the loaded spring),
// reversed to -4 mm/s (stick, then slip the other way), stopped again.
std::vector<double> stick_slip_stick_drive() {
  std::vector<double> v;
  for (int k = 0; k < 500; ++k) v.push_back(4e-3 * k / 500.0);
  for (int k = 0; k < 2000; ++k) v.push_back(4e-3);
  for (int k = 0; k < 500; ++k) v.push_back(0.0);
  for (int k = 0; k < 500; ++k) v.push_back(-4e-3 * k / 500.0);
  for (int k = 0; k < 2000; ++k) v.push_back(-4e-3);
  for (int k = 0; k < 500; ++k) v.push_back(0.0);
  return v;
}

}  // namespace

TEST_CASE("spring law: a damped stick-slip-stick cycle never gives back dissipated energy",
          "[contact_law][tangential][energy]") {
  Account a;
  double previous = 0, worst_drop = 0;
  std::size_t slipping_forward = 0, slipping_back = 0;
  for (const double v : stick_slip_stick_drive()) {
    const TangentialResponse r = a.step(drive(v, 0, 0));
    const bool slipping = std::hypot(r.tx, r.ty, r.tz) > cap * (1 - 1e-12);
    (v > 0 ? slipping_forward : slipping_back) += slipping;
    worst_drop = std::max(worst_drop, previous - a.dissipated());
    previous = a.dissipated();
  }
  // Both slips happened: forward once the spring reaches cap - gamma_t v (1.1 um into the 8 um hold,
  // 275 steps), back once it has unloaded and reloaded the other way (4.2 um more).
  CAPTURE(slipping_forward, slipping_back);
  REQUIRE(slipping_forward >= 1700);
  REQUIRE(slipping_back >= 500);
  // Round-off only: 1e-9 of the spring's energy at the cap (the rule that set k_t xi to the whole
  // capped force gave back 0.63 of it in one step: at slip onset its spring jumps from cap - gamma_t v
  // to the cap, 1 - (1 - 0.4)^2 = 0.64 of cap^2 / 2 k_t, less the step's work).
  CHECK(worst_drop <= 1e-9 * cap * cap / (2 * k_t));
  // Sliding, the spring holds the capped force less the dashpot's: k_t |xi| = cap - gamma_t |v|.
  Account sliding;
  for (int k = 0; k < 2000; ++k) sliding.step(drive(4e-3, 0, 0));
  CHECK(k_t * sliding.hx == Approx(cap - gamma_t * 4e-3).epsilon(1e-12));
}

TEST_CASE("spring law, sticking: each step dissipates gamma_t v^2 dt + k_t (v dt)^2 / 2 exactly",
          "[contact_law][tangential][energy]") {
  // Hand-derived: xi' = xi + v dt, f = k_t xi' + gamma_t v; work f v dt; stored k_t (xi'^2 - xi^2) / 2.
  Account a;
  a.hx = 1e-6;  // k_t xi = 2.9e-4 N, below the cap
  const double v = 1e-3;
  const double before = a.dissipated();
  const TangentialResponse r = a.step(drive(v, 0, 0));
  CHECK(r.tx == Approx(k_t * (1e-6 + v * dt) + gamma_t * v).epsilon(1e-14));
  CHECK(a.dissipated() - before == Approx(gamma_t * v * v * dt + 0.5 * k_t * v * dt * v * dt).epsilon(1e-9));
}

TEST_CASE("spring law: a contact turning as a rigid body keeps its history's length and stores no energy",
          "[contact_law][tangential]") {
  // The normal turns about y by 1 mrad a step with no slip: xi turns with it, its length and the force
  // it carries unchanged, so the spring's energy too.
  Account a;
  a.hx = 2e-6;  // in the plane z = 0's tangent plane (n = z), k_t xi = 5.7e-4 N
  const double stored = a.stored();
  double angle = 0;
  for (int k = 0; k < 1000; ++k) {
    angle += 1e-3;
    const double nx = std::sin(angle), nz = std::cos(angle);
    const TangentialResponse r = a.step(drive(0, 0, 0, nx, 0, nz));
    CHECK(std::abs(a.hx * nx + a.hz * nz) <= 1e-12 * 2e-6);  // in the tangent plane
    CHECK(std::hypot(r.tx, r.ty, r.tz) == Approx(k_t * 2e-6).epsilon(1e-12));
  }
  CHECK(a.stored() == Approx(stored).epsilon(1e-12));
  CHECK(a.hx == Approx(2e-6 * std::cos(angle)).epsilon(1e-9));  // turned by the whole angle
  CHECK(a.hz == Approx(-2e-6 * std::sin(angle)).epsilon(1e-9));
}

TEST_CASE("spring law: a bonded pair that separates and touches again starts a fresh history",
          "[contact_law][tangential]") {
  Account a;
  for (int k = 0; k < 3000; ++k) a.step(drive(4e-3, 0, 0));  // sliding at the cap
  REQUIRE(a.stored() > 0);
  // Apart (a liquid bond across a gap): no tangential force, the history erased.
  const TangentialResponse apart = a.step(drive(4e-3, 0, 0, 0, 0, 1, false));
  CHECK(apart.tx == 0.0);
  CHECK(a.stored() == 0.0);
  // Touching again: the first step's force is that of a history of one step, v dt.
  const TangentialResponse again = a.step(drive(1e-3, 0, 0));
  CHECK(again.tx == Approx(k_t * 1e-3 * dt + gamma_t * 1e-3).epsilon(1e-14));
  CHECK(a.hx == Approx(1e-3 * dt).epsilon(1e-14));
}
