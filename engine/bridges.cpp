#include "engine/bridges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

AttributionReport attribute_bonds(Particles& particles, const NeighborList& list, LiquidBridges& bridges,
                                  const std::vector<std::uint8_t>* eligible) {
  AttributionReport report;
  const std::size_t pairs = list.pair_count();
  bridges.resize(pairs);
  report.candidate_pairs = pairs;
  report.passes = 1;
  if (bridges.water_volume <= 0.0) {  // dry
    std::fill(particles.free_liquid.begin(), particles.free_liquid.end(), 0.0);
    return report;
  }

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
    const bool may_join = gap[p] <= 0.0 || !eligible || (*eligible)[p];
    threshold[p] = gap[p] <= 0.0 ? 0.0 : may_join ? std::pow(gap[p] / c, 3.0) : std::numeric_limits<double>::infinity();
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
  // From contacts, a rebuild may find no contact and no bond: the water waits on the grains, as released.
  if (members.empty() && eligible) return report;
  if (members.empty())
    throw std::runtime_error(
        "liquid attribution: no grain pair lies within reach of a bond (grains are too far apart "
        "for this water volume)");
  std::fill(particles.free_liquid.begin(), particles.free_liquid.end(), 0.0);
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

void BondEvents::start(std::size_t slots) {
  broken_.resize(slots);
  touching_.resize(slots);
  for (auto& list : broken_) list.clear();
  for (auto& list : touching_) list.clear();
}

void BondEvents::record(LiquidBridges& bonds, const Particles& grains, const NeighborList& list, const double* gap,
                        std::size_t begin, std::size_t end, std::size_t slot, bool any_stretched) {
  const CapillaryColumns& law = bonds.bridges;
  if (any_stretched) {
    auto& broken = broken_[slot];
    for (std::size_t p = begin; p < end; ++p)  // they break for good; their liquid is released after the pass
      if (bonds.volume[p] > 0.0 && gap[p] > law.rupture_gap[p]) broken.push_back(static_cast<Index>(p));
  }
  if (bonds.method != Redistribution::local) return;
  const auto& free = grains.free_liquid;
  const auto& owner = list.owner;
  const auto& partner = list.partner;
  auto& touching = touching_[slot];
  for (std::size_t p = begin; p < end; ++p) {
    if (!(bonds.volume[p] > 0.0) && gap[p] < 0.0 && !bonds.touching[p] &&
        (free[owner[p]] > 0.0 || free[partner[p]] > 0.0))
      touching.push_back(static_cast<Index>(p));  // a new contact: it did not touch at the last evaluation
    bonds.touching[p] = gap[p] < 0.0;
  }
}

bool BondEvents::apply(LiquidBridges& bonds, Particles& grains, const NeighborList& list, double& reach) {
  const auto& owner = list.owner;
  const auto& partner = list.partner;
  // Broken bonds: their liquid goes to the two grains (method 2's rule; method 1 collects it again at
  // the next rebuild). Slot lists joined in slot order are in pair order, so this is the same for any thread count.
  for (const auto& broken : broken_)
    for (const Index p : broken) {
      release_to_grains(grains, owner[p], partner[p], bonds.volume[p]);
      bonds.volume[p] = 0.0;
    }
  if (bonds.method != Redistribution::local) return false;
  // Method 2, new contacts: each grain gives all its free liquid, split evenly over the contacts it
  // made in this step (its last one takes the remainder, so nothing is lost to rounding), and the
  // new bond holds what both grains give.
  auto& count = new_contacts_of_grain_;
  auto& even_share = even_share_of_grain_;
  count.resize(grains.size(), 0);
  even_share.resize(grains.size(), 0.0);
  auto& free = grains.free_liquid;
  for (const auto& touching : touching_)
    for (const Index p : touching) ++count[owner[p]], ++count[partner[p]];
  for (const auto& touching : touching_)
    for (const Index p : touching)
      for (const Index g : {owner[p], partner[p]}) even_share[g] = free[g] / static_cast<double>(count[g]);
  bool widened = false;
  for (const auto& touching : touching_)
    for (const Index p : touching) {
      double volume = 0.0;
      for (const Index g : {owner[p], partner[p]}) {
        const double share = count[g] == 1 ? free[g] : std::min(even_share[g], free[g]);
        free[g] -= share;
        --count[g];
        volume += share;
      }
      if (!(volume > 0.0)) continue;
      bonds.set_bond(p, volume, grains.radius[owner[p]], grains.radius[partner[p]]);
      if (bonds.bridges.rupture_gap[p] > reach) {
        reach = 1.1 * bonds.bridges.rupture_gap[p];
        widened = true;
      }
    }
  return widened;
}

KeptBonds KeptBonds::remember(const LiquidBridges& bonds, const NeighborList& list) {
  KeptBonds kept;
  if (bonds.method != Redistribution::local) return kept;
  for (std::size_t p = 0; p < bonds.volume.size(); ++p) {
    if (bonds.volume[p] > 0.0)
      kept.bonds_.push_back({list.owner[p], list.partner[p], bonds.volume[p], bonds.bridges.at(p)});
    if (bonds.touching[p]) kept.touching_.emplace_back(list.owner[p], list.partner[p]);
  }
  return kept;
}

std::optional<std::pair<Index, Index>> KeptBonds::restore(LiquidBridges& bonds, const NeighborList& list) const {
  for (const Bond& bond : bonds_) {
    const std::size_t p = list.find(bond.i, bond.j);
    if (p == NeighborList::npos) return std::pair{bond.i, bond.j};
    bonds.volume[p] = bond.volume;
    bonds.bridges.set(p, bond.bridge);
  }
  for (const auto& [i, j] : touching_)  // a touching pair is within the cutoff, so it is in the new list
    if (const std::size_t p = list.find(i, j); p != NeighborList::npos) bonds.touching[p] = 1;
  return std::nullopt;
}

double liquid_balance_error(const Particles& particles, const LiquidBridges& bridges) {
  CompensatedSum total;
  for (const double v : bridges.volume) total.add(v);
  for (const double f : particles.free_liquid) total.add(f);
  return bridges.water_volume > 0.0 ? std::abs(total.value() - bridges.water_volume) / bridges.water_volume
                                    : std::abs(total.value());
}

}  // namespace pendular
