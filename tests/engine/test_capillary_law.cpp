#include <catch2/catch.hpp>
#include <cmath>

#include "engine/capillary_law.hpp"

using namespace pendular;

// Hand derivations use gamma_s = 0.0728 N/m, pi gamma_s = 0.2287079452 N/m.
TEST_CASE("Eq. cohesion-law, equal radii, theta = 0", "[capillary]") {
  // R1 = R2 = 1 mm, V_b = 1e-11 m^3: V* = 0.01, ln V* = -4.605170;
  // A = -1.1 * 0.01^-0.53 = -12.629690, B = 0.0082 * 4.605170 + 0.48 = 0.517762,
  // C = 0.078 - 0.0018 * 4.605170 = 0.069711; prefactor -pi gamma_s sqrt(R1 R2) = -2.287079e-4 N.
  const LiquidProperties water;
  // Contact: -2.287079e-4 (e^0.517762 + 0.069711) = -2.287079e-4 * 1.747933 = -3.997766e-4 N.
  CHECK(capillary_force(0.0, 1e-3, 1e-3, 1e-11, water) == Approx(-3.997766484e-4).epsilon(1e-8));
  CHECK(capillary_force(-2e-6, 1e-3, 1e-3, 1e-11, water) ==
        Approx(-3.997766484e-4).epsilon(1e-8));  // constant in contact
  // Gap 50 um, delta* = 0.05: e^(-12.629690 * 0.05 + 0.517762) = e^-0.113723 = 0.892500; -2.287079e-4 * 0.962211.
  CHECK(capillary_force(5e-5, 1e-3, 1e-3, 1e-11, water) == Approx(-2.200665919e-4).epsilon(1e-8));
  // Rupture at V_b^(1/3) = 2.154435e-4 m: just inside attracts, just beyond is zero.
  const CapillaryBridge bridge = make_capillary_bridge(1e-3, 1e-3, 1e-11, water);
  CHECK(bridge.rupture_gap == Approx(2.15443469e-4).epsilon(1e-8));
  CHECK(bridge.force(bridge.rupture_gap) < 0.0);
  CHECK(bridge.force(std::nextafter(bridge.rupture_gap, 1.0)) == 0.0);
}

TEST_CASE("Eq. cohesion-law, unequal radii, theta = 0.5 rad", "[capillary]") {
  // R1 = 0.5 mm, R2 = 1 mm (the larger sets V* and delta*), V_b = 2e-11: V* = 0.02, ln V* = -3.912023;
  // A = -1.1 * 0.02^-0.53 = -8.746751; B = (0.148 * 3.912023 - 0.96) * 0.25 + 0.0082 * 3.912023 + 0.48
  //   = -0.095256 + 0.512079 = 0.416823; C = 0.078 - 0.0018 * 3.912023 = 0.070958;
  // prefactor -pi gamma_s sqrt(5e-7) = -1.614179e-4 N; delta_max = 1.25 * (2e-11)^(1/3) = 3.393022e-4 m.
  LiquidProperties liquid;
  liquid.contact_angle = 0.5;
  // Contact: -1.614179e-4 (e^0.416823 + 0.070958) = -1.614179e-4 * 1.591086.
  CHECK(capillary_force(-1e-6, 0.5e-3, 1e-3, 2e-11, liquid) == Approx(-2.568278882e-4).epsilon(1e-8));
  // The order of the radii does not matter.
  CHECK(capillary_force(-1e-6, 1e-3, 0.5e-3, 2e-11, liquid) == Approx(-2.568278882e-4).epsilon(1e-8));
  // Gap 0.1 mm, delta* = 0.1: e^(-0.874675 + 0.416823) = e^-0.457852 = 0.632648; -1.614179e-4 * 0.703606.
  CHECK(capillary_force(1e-4, 0.5e-3, 1e-3, 2e-11, liquid) == Approx(-1.137867949e-4).epsilon(1e-8));
  // Gap 0.3 mm, delta* = 0.3: e^(-2.624025 + 0.416823) = 0.110048; -1.614179e-4 * 0.181006.
  CHECK(capillary_force(3e-4, 0.5e-3, 1e-3, 2e-11, liquid) == Approx(-2.926605268e-5).epsilon(1e-8));
  CHECK(make_capillary_bridge(0.5e-3, 1e-3, 2e-11, liquid).rupture_gap == Approx(3.393022021e-4).epsilon(1e-8));
  CHECK(capillary_force(3.4e-4, 0.5e-3, 1e-3, 2e-11, liquid) == 0.0);
}

TEST_CASE("Eq. kappa: f_0 = kappa sqrt(R1 R2) with kappa near 0.40 N/m for water on glass", "[capillary]") {
  // kappa = pi gamma_s (e^B + C) with B = 0.48 - 0.0082 ln V*, C = 0.078 + 0.0018 ln V* (theta = 0):
  //   V* = 1e-4: 0.412652; 1e-3: 0.406145; 1e-2: 0.399777; 1e-1: 0.393545 N/m.
  // The paper's 0.4 N/m holds within 3.2 % over the range: the law itself gives +3.16 % at V* = 1e-4,
  // so a 3 % band would fail on the paper's own equation (noted on the issue); 3.2 % is what it gives.
  const LiquidProperties water;
  const double expected[] = {0.4126524319, 0.4061448158, 0.3997766484, 0.3935453214};
  int k = 0;
  for (const double v_star : {1e-4, 1e-3, 1e-2, 1e-1}) {
    for (const auto& [r1, r2] : {std::pair{1e-3, 1e-3}, std::pair{0.5e-3, 1e-3}, std::pair{0.75e-3, 1e-3}}) {
      const double f0 = -capillary_force(0.0, r1, r2, v_star * r2 * r2 * r2, water);
      const double kappa = f0 / std::sqrt(r1 * r2);
      CHECK(kappa == Approx(expected[k]).epsilon(1e-8));
      CHECK(std::abs(kappa - 0.40) / 0.40 < 0.032);
    }
    ++k;
  }
}

// The engine's exponential (capillary_law.hpp) replaces std::exp in the bond loop; it must be as
// accurate as a library's: 2 ulp allows the rounding of its range reduction and of its series.
TEST_CASE("the bond loop's exponential is within 2 ulp of std::exp on x <= 0", "[capillary]") {
  CHECK(exp_of_nonpositive(0.0) == 1.0);  // so that f_c at delta_n = 0+ meets the contact value
  CHECK(exp_of_nonpositive(-0.0) == 1.0);
  double worst_ulps = 0.0;
  auto check = [&](double x) {
    const double expected = std::exp(x);
    const double ulp = std::nextafter(expected, 2.0) - expected;
    worst_ulps = std::max(worst_ulps, std::abs(exp_of_nonpositive(x) - expected) / ulp);
  };
  for (int k = 0; k <= 700000; ++k) check(-0.001 * k);               // the range reduction's every branch
  for (int k = 0; k <= 1000; ++k) check(-std::ldexp(1.0, -k / 20));  // tiny arguments, down to 2^-50
  for (int k = 0; k <= 4000; ++k) check(-0.5 * std::log(2.0) * (1.0 + 1e-4 * (k - 2000)));  // near |r| = ln 2 / 2
  CHECK(worst_ulps <= 2.0);
  CHECK(exp_of_nonpositive(-800.0) == exp_of_nonpositive(-700.0));  // clamped, finite and positive
  CHECK(exp_of_nonpositive(-800.0) > 0.0);
}
