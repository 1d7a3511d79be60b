#include "engine/integration.hpp"

#include <algorithm>
#include <cmath>

namespace pendular {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "the loops read Vec3 arrays as packed triples");

void kick_grains(const GrainColumns& g, double half_dt, bool parallel) {
  double* v = g.velocity->data();
  double* w = g.spin->data();
  const double* f = g.force->data();
  const double* t = g.torque->data();
  const double* inverse_mass = g.inverse_mass;
  const double* inverse_inertia = g.inverse_inertia;
  const std::size_t n = g.grains;
#pragma omp parallel for simd schedule(simd : static) if (parallel : parallel)
  for (std::size_t i = 0; i < n; ++i) {
    const double a = half_dt * inverse_mass[i], b = half_dt * inverse_inertia[i];
    const std::size_t c = 3 * i;
    v[c] += a * f[c];
    v[c + 1] += a * f[c + 1];
    v[c + 2] += a * f[c + 2];
    w[c] += b * t[c];
    w[c + 1] += b * t[c + 1];
    w[c + 2] += b * t[c + 2];
  }
}

namespace {
template <bool Tracked>
DriftOutcome drift(const GrainColumns& g, double dt, const double* reference, const MinimumImage& image,
                   bool parallel) {
  double* x = g.position->data();
  double* v = g.velocity->data();
  double* w = g.spin->data();
  const double* f = g.force->data();
  const double* t = g.torque->data();
  const double* inverse_mass = g.inverse_mass;
  const double* inverse_inertia = g.inverse_inertia;
  const std::size_t n = g.grains;
  const double half_dt = 0.5 * dt;
  double largest = 0.0;
  // 0 x value is 0 for a finite value and NaN otherwise: one sum tells whether all were finite, in
  // any order (a sum of huge finite values that overflows is a false alarm the caller re-checks).
  double poison = 0.0;
#pragma omp parallel for simd schedule(simd : static) reduction(max : largest) reduction(+ : poison) if (parallel : parallel)
  for (std::size_t i = 0; i < n; ++i) {
    const double a = half_dt * inverse_mass[i], b = half_dt * inverse_inertia[i];
    double squared = 0.0;
    const std::size_t c = 3 * i;
    const double vx = v[c] + a * f[c], vy = v[c + 1] + a * f[c + 1], vz = v[c + 2] + a * f[c + 2];
    const double wx = w[c] + b * t[c], wy = w[c + 1] + b * t[c + 1], wz = w[c + 2] + b * t[c + 2];
    const double xx = x[c] + dt * vx, xy = x[c + 1] + dt * vy, xz = x[c + 2] + dt * vz;
    v[c] = vx, v[c + 1] = vy, v[c + 2] = vz;
    w[c] = wx, w[c + 1] = wy, w[c + 2] = wz;
    x[c] = xx, x[c + 1] = xy, x[c + 2] = xz;
    poison += 0.0 * (xx + xy + xz) + 0.0 * (vx + vy + vz) + 0.0 * (wx + wy + wz);
    if constexpr (Tracked) {
      double dx = xx - reference[c];
      double dy = xy - reference[c + 1];
      const double dz = xz - reference[c + 2];
      dx -= image.length_x * std::nearbyint(dx * image.inverse_x);
      dy -= image.length_y * std::nearbyint(dy * image.inverse_y);
      squared = dx * dx + dy * dy + dz * dz;
    }
    largest = std::max(largest, squared);
  }
  return {largest, poison == 0.0};
}
}  // namespace

DriftOutcome kick_and_drift_grains(const GrainColumns& g, double dt, const Vec3* reference, const PeriodicFrame& frame,
                                   bool parallel) {
  const MinimumImage image(frame);
  return reference ? drift<true>(g, dt, reference->data(), image, parallel)
                   : drift<false>(g, dt, nullptr, image, parallel);
}

}  // namespace pendular
