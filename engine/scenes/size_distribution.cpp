#include "engine/scenes/size_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "engine/random.hpp"

namespace pendular {

std::vector<double> SizeDistribution::number_fractions() const {
  if (classes.empty()) throw std::invalid_argument("size distribution: no classes");
  std::vector<double> out;
  for (const auto& c : classes) {
    if (!(c.diameter > 0.0) || !(c.fraction >= 0.0)) throw std::invalid_argument("size distribution: bad class");
    // A volume fraction f of diameter d holds f / d^3 grains per unit of volume.
    out.push_back(basis == FractionBasis::number ? c.fraction : c.fraction / (c.diameter * c.diameter * c.diameter));
  }
  const double total = std::accumulate(out.begin(), out.end(), 0.0);
  if (!(total > 0.0)) throw std::invalid_argument("size distribution: fractions sum to zero");
  for (auto& f : out) f /= total;
  return out;
}

double SizeDistribution::number_moment(double k) const {
  const auto fractions = number_fractions();
  double sum = 0.0;
  for (std::size_t c = 0; c < classes.size(); ++c) sum += fractions[c] * std::pow(classes[c].diameter, k);
  return sum;
}

double SizeDistribution::mean_grain_volume() const { return std::numbers::pi / 6.0 * number_moment(3.0); }

std::vector<double> draw_diameters(const SizeDistribution& distribution, std::size_t count, std::uint64_t seed) {
  const auto fractions = distribution.number_fractions();
  std::vector<std::size_t> per_class(fractions.size());
  std::vector<std::pair<double, std::size_t>> remainders;
  std::size_t assigned = 0;
  for (std::size_t c = 0; c < fractions.size(); ++c) {
    const double exact = fractions[c] * static_cast<double>(count);
    per_class[c] = static_cast<std::size_t>(std::floor(exact));
    assigned += per_class[c];
    remainders.push_back({exact - std::floor(exact), c});
  }
  std::stable_sort(remainders.begin(), remainders.end(), [](auto a, auto b) { return a.first > b.first; });
  for (std::size_t k = 0; assigned < count; ++k, ++assigned) ++per_class[remainders[k % remainders.size()].second];
  std::vector<double> diameters;
  diameters.reserve(count);
  for (std::size_t c = 0; c < fractions.size(); ++c)
    diameters.insert(diameters.end(), per_class[c], distribution.classes[c].diameter);
  Random random(seed);
  for (std::size_t i = diameters.size(); i > 1; --i) std::swap(diameters[i - 1], diameters[random.below(i)]);
  return diameters;
}

}  // namespace pendular
