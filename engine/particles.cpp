#include "engine/particles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <tuple>

namespace pendular {

void Particles::reserve(std::size_t count) {
  position.reserve(count);
  velocity.reserve(count);
  spin.reserve(count);
  force.reserve(count);
  torque.reserve(count);
  radius.reserve(count);
  mass.reserve(count);
  inertia.reserve(count);
  inverse_mass.reserve(count);
  inverse_inertia.reserve(count);
  material.reserve(count);
  free_liquid.reserve(count);
  applied_force.reserve(count);
}

Index Particles::add(const Vec3& at, double grain_radius, double density, int material_index) {
  if (!(grain_radius > 0.0) || !(density > 0.0))
    throw std::invalid_argument("Particles::add: radius and density must be positive");
  const double grain_mass = density * 4.0 / 3.0 * std::numbers::pi * grain_radius * grain_radius * grain_radius;
  position.push_back(at);
  velocity.push_back(Vec3::Zero());
  spin.push_back(Vec3::Zero());
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  radius.push_back(grain_radius);
  mass.push_back(grain_mass);
  inertia.push_back(0.4 * grain_mass * grain_radius * grain_radius);
  inverse_mass.push_back(1.0 / grain_mass);
  inverse_inertia.push_back(1.0 / inertia.back());
  material.push_back(material_index);
  free_liquid.push_back(0.0);
  applied_force.push_back(Vec3::Zero());
  return static_cast<Index>(position.size() - 1);
}

namespace {
template <class T>
void apply_permutation(std::vector<T>& values, std::span<const Index> old_index_of_new) {
  std::vector<T> reordered(values.size());
  for (std::size_t n = 0; n < old_index_of_new.size(); ++n) reordered[n] = values[old_index_of_new[n]];
  values.swap(reordered);
}
}  // namespace

void Particles::permute(std::span<const Index> old_index_of_new) {
  if (old_index_of_new.size() != size()) throw std::invalid_argument("Particles::permute: size mismatch");
  apply_permutation(position, old_index_of_new);
  apply_permutation(velocity, old_index_of_new);
  apply_permutation(spin, old_index_of_new);
  apply_permutation(force, old_index_of_new);
  apply_permutation(torque, old_index_of_new);
  apply_permutation(radius, old_index_of_new);
  apply_permutation(mass, old_index_of_new);
  apply_permutation(inertia, old_index_of_new);
  apply_permutation(inverse_mass, old_index_of_new);
  apply_permutation(inverse_inertia, old_index_of_new);
  apply_permutation(material, old_index_of_new);
  apply_permutation(free_liquid, old_index_of_new);
  apply_permutation(applied_force, old_index_of_new);
}

double Particles::total_mass() const {
  double sum = 0.0;
  for (double m : mass) sum += m;
  return sum;
}

double spatial_sort_cell(const Particles& particles) {
  double largest = 0.0;
  for (const double r : particles.radius) largest = std::max(largest, r);
  return 4.0 * largest;
}

void sort_spatially(Particles& particles, double cell_size) {
  const std::size_t n = particles.size();
  if (n == 0) return;
  Vec3 lo = particles.position[0];
  for (const auto& x : particles.position) lo = lo.cwiseMin(x);
  std::vector<std::array<long, 3>> key(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      key[i][a] = static_cast<long>(std::floor((particles.position[i][a] - lo[a]) / cell_size));
  // The longest extent leads: the threads' shares (whole blocks in index order) then meet across the
  // smallest cross-section, where the lower share reads grains the upper one integrates.
  Vec3 hi = particles.position[0];
  for (const auto& x : particles.position) hi = hi.cwiseMax(x);
  const Vec3 extent = hi - lo;
  std::array<int, 3> axes = {2, 1, 0};  // ties keep z, y, x
  std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) { return extent[a] > extent[b]; });
  std::vector<Index> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) {
    return std::tie(key[a][axes[0]], key[a][axes[1]], key[a][axes[2]]) <
           std::tie(key[b][axes[0]], key[b][axes[1]], key[b][axes[2]]);
  });
  particles.permute(order);
}

}  // namespace pendular
