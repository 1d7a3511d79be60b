#include "engine/bridges.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "engine/random.hpp"

namespace pendular {

namespace {
// Neumaier's compensated sum: the balance must be exact to rounding over 1e5 terms.
class CompensatedSum {
 public:
  void add(double x) {
    const double t = sum_ + x;
    compensation_ += std::abs(sum_) >= std::abs(x) ? (sum_ - t) + x : (x - t) + sum_;
    sum_ = t;
  }
  double value() const { return sum_ + compensation_; }

 private:
  double sum_ = 0, compensation_ = 0;
};
}  // namespace

std::size_t LiquidBridges::bond_count() const {
  return static_cast<std::size_t>(std::count_if(volume.begin(), volume.end(), [](double v) { return v > 0.0; }));
}

double LiquidBridges::volume_in_bonds() const {
  CompensatedSum sum;
  for (const double v : volume) sum.add(v);
  return sum.value();
}

double LiquidBridges::largest_rupture_gap() const {
  double largest = 0.0;
  for (std::size_t p = 0; p < volume.size(); ++p)
    if (volume[p] > 0.0) largest = std::max(largest, bridges.rupture_gap[p]);
  return largest;
}

AttributionReport attribute_bonds(Particles& particles, const NeighborList& list, LiquidBridges& bridges) {
  AttributionReport report;
  const std::size_t pairs = list.pair_count();
  bridges.resize(pairs);
  std::fill(particles.free_liquid.begin(), particles.free_liquid.end(), 0.0);
  report.candidate_pairs = pairs;
  report.passes = 1;
  if (bridges.water_volume <= 0.0) return report;  // dry

  const double shape = 1.0 + 0.5 * bridges.liquid.contact_angle;
  std::vector<double> weight(pairs), threshold(pairs), gap(pairs);
  double largest_diameter = 0.0;
  for (const double r : particles.radius) largest_diameter = std::max(largest_diameter, 2.0 * r);
  for (std::size_t p = 0; p < pairs; ++p) {
    const Index i = list.owner[p], j = list.partner[p];
    const double distance = list.frame().wrap(particles.position[j] - particles.position[i]).norm();
    gap[p] = distance - particles.radius[i] - particles.radius[j];
    weight[p] = 4.0 * particles.radius[i] * particles.radius[j] * distance;  // d_i d_j l_ij
    const double c = shape * std::cbrt(weight[p]);
    threshold[p] = gap[p] <= 0.0 ? 0.0 : std::pow(gap[p] / c, 3.0);
  }
  std::vector<Index> order(pairs);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return threshold[a] < threshold[b]; });
  // In threshold order, a pair joins when the lambda the set would have with it still covers it; the
  // members' thresholds are then all at most the last one's, so every member stays covered. A pair
  // that cannot join stays out even if a later, lighter one joins (lambda only falls); once a
  // threshold exceeds V_w / W without any added weight, no later pair can join.
  double prefix_weight = 0.0;
  std::vector<Index> members;
  for (std::size_t k = 0; k < pairs; ++k) {
    const Index p = order[k];
    if (prefix_weight > 0.0 && threshold[p] > bridges.water_volume / prefix_weight) break;
    const double next_weight = prefix_weight + weight[p];
    if (threshold[p] > bridges.water_volume / next_weight) continue;
    prefix_weight = next_weight;
    members.push_back(p);
  }
  if (members.empty())
    throw std::runtime_error(
        "liquid attribution: no grain pair lies within reach of a bond (grains are too far apart "
        "for this water volume)");
  const double lambda = bridges.water_volume / prefix_weight;
  // Pairs the list does not hold are farther than reach + skin; none of them may qualify at this lambda.
  const double list_range = list.settings().reach + list.settings().skin;
  report.required_reach =
      shape * std::cbrt(lambda * largest_diameter * largest_diameter * (largest_diameter + list_range));
  // Volumes: lambda w_p for all but the last member, which takes the remainder, so the sum is V_w.
  CompensatedSum assigned;
  for (std::size_t k = 0; k < members.size(); ++k) {
    const Index p = members[k];
    const double v = k + 1 < members.size() ? lambda * weight[p] : bridges.water_volume - assigned.value();
    assigned.add(v);
    bridges.set_bond(p, v, particles.radius[list.owner[p]], particles.radius[list.partner[p]]);
  }
  report.bonds = members.size();
  report.lambda = lambda;
  report.largest_rupture_gap = bridges.largest_rupture_gap();
  report.coordination =
      particles.size() ? 2.0 * static_cast<double>(members.size()) / static_cast<double>(particles.size()) : 0.0;
  return report;
}

std::size_t remove_bonds_at_random(Particles& particles, const NeighborList& list, LiquidBridges& bridges,
                                   double fraction, std::uint64_t seed) {
  if (!(fraction >= 0.0 && fraction <= 1.0)) throw std::invalid_argument("bond removal: fraction must be in [0, 1]");
  std::vector<Index> bonded;
  for (std::size_t p = 0; p < bridges.volume.size(); ++p)
    if (bridges.volume[p] > 0.0) bonded.push_back(static_cast<Index>(p));
  Random random(seed);
  for (std::size_t k = bonded.size(); k > 1; --k) std::swap(bonded[k - 1], bonded[random.below(k)]);
  const auto removed = static_cast<std::size_t>(std::llround(fraction * static_cast<double>(bonded.size())));
  for (std::size_t k = 0; k < removed; ++k) {
    const Index p = bonded[k];
    release_to_grains(particles, list.owner[p], list.partner[p], bridges.volume[p]);
    bridges.volume[p] = 0.0;
  }
  return removed;
}

double liquid_balance_error(const Particles& particles, const LiquidBridges& bridges) {
  CompensatedSum total;
  for (const double v : bridges.volume) total.add(v);
  for (const double f : particles.free_liquid) total.add(f);
  return bridges.water_volume > 0.0 ? std::abs(total.value() - bridges.water_volume) / bridges.water_volume
                                    : std::abs(total.value());
}

}  // namespace pendular
