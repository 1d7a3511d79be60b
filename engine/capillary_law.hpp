#pragma once
// Capillary attraction of a liquid bridge between two spheres, the paper's Eq. cohesion-law
// (Soulie et al.), with the rupture distance of Lian et al. Negative = attractive (the paper's sign).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace pendular {

struct LiquidProperties {
  double surface_tension = 0.0728;  // gamma_s, N/m (water at 20 C)
  double contact_angle = 0.0;       // theta, rad (the paper's simulations: 0)
  double density = 1000.0;          // rho_w, kg/m^3
};

// exp(x) for x <= 0 from basic arithmetic only, so that a loop over bonds vectorizes (std::exp is a
// library call) and its vector body and scalar remainder give the same bits under -ffp-contract=off.
// x = k ln 2 + r with |r| <= ln 2 / 2 (ln 2 split in two so k ln2_hi is exact), exp(r) by its Taylor
// series to r^13 (truncation below 1e-17) in Estrin's scheme, times 2^k built in the exponent bits.
// Within 2 ulp of std::exp (tests/engine/test_capillary_law.cpp); below -700 it returns exp(-700),
// far below any force.
inline double exp_of_nonpositive(double x) {
  constexpr double log2_e = 1.4426950408889634074;
  constexpr double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
  constexpr double round_magic = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  x = std::clamp(x, -700.0, 0.0);
  const double shifted = x * log2_e + round_magic;
  const double k = shifted - round_magic;  // nearest integer to x / ln 2, in [-1010, 0]
  const double r = (x - k * ln2_hi) - k * ln2_lo;
  // Estrin's scheme: the same degree as Horner's rule in a quarter of its dependent operations.
  const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const double q0 = 1.0 + r, q1 = 0.5 + r * (1.0 / 6.0), q2 = 1.0 / 24.0 + r * (1.0 / 120.0),
               q3 = 1.0 / 720.0 + r * (1.0 / 5040.0), q4 = 1.0 / 40320.0 + r * (1.0 / 362880.0),
               q5 = 1.0 / 3628800.0 + r * (1.0 / 39916800.0), q6 = 1.0 / 479001600.0 + r * (1.0 / 6227020800.0);
  const double s0 = q0 + r2 * q1, s1 = q2 + r2 * q3, s2 = q4 + r2 * q5;
  const double t0 = s0 + r4 * s1, t1 = s2 + r4 * q6;
  const double series = t0 + r8 * t1;
  // The low bits of `shifted` hold k; k + 1023 in the exponent field is 2^k.
  const std::int64_t exponent = std::bit_cast<std::int64_t>(shifted) - std::bit_cast<std::int64_t>(round_magic) + 1023;
  return series * std::bit_cast<double>(exponent << 52);
}

// Eq. cohesion-law from a bridge's precomputed coefficients (CapillaryBridge) at a gap short of rupture: in
// contact (gap <= 0) the exponential is exactly 1, so this is the contact value, scaled exp(B) + C.
inline double capillary_attraction(double scaled_exp_b, double scaled_c, double decay, double gap) {
  return scaled_exp_b * exp_of_nonpositive(decay * std::max(gap, 0.0)) + scaled_c;
}

// The law's coefficients for one bridge, precomputed when the bridge's volume is set, so that the
// force costs one exponential per step and nothing while grains touch.
struct CapillaryBridge {
  double contact_force = 0;  // f_c for delta_n <= 0 (constant in contact), N, <= 0
  double scaled_exp_b = 0;   // -pi gamma_s sqrt(R1 R2) exp(B), N
  double scaled_c = 0;       // -pi gamma_s sqrt(R1 R2) C, N
  double decay = 0;          // A / R2, 1/m (A < 0)
  double rupture_gap = 0;    // delta_max, m

  // f_c(delta_n); zero beyond rupture.
  double force(double gap) const {
    return gap > rupture_gap ? 0.0 : capillary_attraction(scaled_exp_b, scaled_c, decay, gap);
  }
};

// delta_max = (1 + 0.5 theta) V_b^(1/3) (Lian et al.)
inline double rupture_distance(double volume, double contact_angle) {
  return (1.0 + 0.5 * contact_angle) * std::cbrt(volume);
}

// Eq. cohesion-law: with R1 <= R2, V* = V_b / R2^3, delta* = delta_n / R2,
//   A = -1.1 V*^-0.53, B = (-0.148 ln V* - 0.96) theta^2 - 0.0082 ln V* + 0.48, C = 0.0018 ln V* + 0.078,
//   f_c = -pi gamma_s sqrt(R1 R2) (exp(A delta* + B) + C) for delta* > 0, (exp(B) + C) for delta* <= 0.
inline CapillaryBridge make_capillary_bridge(double radius_a, double radius_b, double volume,
                                             const LiquidProperties& liquid) {
  const double r1 = std::min(radius_a, radius_b), r2 = std::max(radius_a, radius_b);
  const double theta = liquid.contact_angle;
  const double log_v = std::log(volume / (r2 * r2 * r2));
  const double a = -1.1 * std::exp(-0.53 * log_v);
  const double b = (-0.148 * log_v - 0.96) * theta * theta - 0.0082 * log_v + 0.48;
  const double c = 0.0018 * log_v + 0.078;
  const double scale = -std::numbers::pi * liquid.surface_tension * std::sqrt(r1 * r2);
  CapillaryBridge bridge;
  bridge.scaled_exp_b = scale * std::exp(b);
  bridge.scaled_c = scale * c;
  bridge.contact_force = bridge.scaled_exp_b + bridge.scaled_c;
  bridge.decay = a / r2;
  bridge.rupture_gap = rupture_distance(volume, theta);
  return bridge;
}

// f_c at one gap, for tools and tests (the engine keeps bridges precomputed).
inline double capillary_force(double gap, double radius_a, double radius_b, double volume,
                              const LiquidProperties& liquid) {
  return make_capillary_bridge(radius_a, radius_b, volume, liquid).force(gap);
}

}  // namespace pendular
