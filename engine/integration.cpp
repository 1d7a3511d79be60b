#include "engine/integration.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

namespace pendular {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "the loops read Vec3 arrays as packed triples");

// The loops below take a range of grains (a thread's share: GrainShares) with every pointer in a
// local: inside a parallel region they were read through the team's shared frame, which the stores
// may alias, and the serial path of a `parallel for simd if (...)` was compiled without vectors
// (engine/pair_kernel.cpp).
void kick_grain_range(const GrainColumns& g, double half_dt, std::size_t begin, std::size_t end) {
  double* v = g.velocity->data();
  double* w = g.spin->data();
  const double* f = g.force->data();
  const double* t = g.torque->data();
  const double* inverse_mass = g.inverse_mass;
  const double* inverse_inertia = g.inverse_inertia;
#pragma omp simd
  for (std::size_t i = begin; i < end; ++i) {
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
DriftOutcome drift_range(const GrainColumns& g, double dt, const double* reference, const MinimumImage& image,
                         std::size_t begin, std::size_t end) {
  double* x = g.position->data();
  double* v = g.velocity->data();
  double* w = g.spin->data();
  const double* f = g.force->data();
  const double* t = g.torque->data();
  const double* inverse_mass = g.inverse_mass;
  const double* inverse_inertia = g.inverse_inertia;
  const double half_dt = 0.5 * dt;
  double largest = 0.0;
  // 0 x value is 0 for a finite value and NaN otherwise: one sum tells whether all were finite, in
  // any order (a sum of huge finite values that overflows is a false alarm the caller re-checks).
  double poison = 0.0;
#pragma omp simd reduction(max : largest) reduction(+ : poison)
  for (std::size_t i = begin; i < end; ++i) {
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

// The largest displacement is a maximum and the finiteness an and: exact in any order.
template <bool Tracked>
DriftOutcome drift(const GrainColumns& g, double dt, const double* reference, const MinimumImage& image,
                   GrainShares* shares) {
  if (shares == nullptr) return drift_range<Tracked>(g, dt, reference, image, 0, g.grains);
  double largest = 0.0;
  bool finite = true;
#pragma omp parallel reduction(max : largest) reduction(&& : finite)
  {
    const double start = omp_get_wtime();
    const int thread = omp_get_thread_num();
    const auto [begin, end] = shares->grains_of(thread, omp_get_num_threads());
    const DriftOutcome outcome = drift_range<Tracked>(g, dt, reference, image, begin, end);
    largest = std::max(largest, outcome.largest_squared_displacement);
    finite = finite && outcome.finite;
    shares->add_busy(thread, omp_get_wtime() - start);
  }
  return {largest, finite};
}
}  // namespace

DriftOutcome kick_and_drift_grains(const GrainColumns& g, double dt, const Vec3* reference, const PeriodicFrame& frame,
                                   GrainShares* shares) {
  const MinimumImage image(frame);
  return reference ? drift<true>(g, dt, reference->data(), image, shares) : drift<false>(g, dt, nullptr, image, shares);
}

}  // namespace pendular
