#pragma once
// The liquid bond set: which grain pairs hold a bridge and with what volume, the attribution of a
// water content to bonds (docs/physics.md, "Water content and bond volumes"), the two redistribution
// methods, and the liquid budget. Bonds are stored aligned with the neighbor list's pairs.
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "engine/capillary_law.hpp"
#include "engine/neighbors.hpp"
#include "engine/particles.hpp"

namespace pendular {

enum class Redistribution {
  global = 1,  // method 1: re-attribute all the water at every neighbor-list rebuild (paper default)
  local = 2,   // method 2: a broken bond's liquid stays on its grains until they touch another grain
  // Method 1 with "the contact list" read as the contacts: at every rebuild all the water is
  // re-attributed, but only over the pairs that touch or held a bond before the rebuild (a bridge
  // forms where grains meet and lives until it breaks); the initial attribution is the paper's.
  global_from_contacts = 3,
};

// Whether a method re-attributes all the water at every neighbor-list rebuild (method 1's readings).
inline bool reattributes_at_rebuild(Redistribution method) { return method != Redistribution::local; }

// Water volume of a water content w = m_w / m_s: V_w = w m_s / rho_w.
inline double water_volume_for_content(double water_content, double grain_mass, double water_density) {
  return water_content * grain_mass / water_density;
}

// A bond by grain pair, independent of any neighbor list (for storing and restoring a sample).
struct BondRecord {
  Index i = 0, j = 0;  // i < j
  double volume = 0;   // m^3
};

struct AttributionReport {
  std::size_t bonds = 0;
  std::size_t candidate_pairs = 0;  // pairs of the neighbor list examined
  std::size_t passes = 0;           // attributions run (a pass repeats when the list had to reach further)
  double lambda = 0;                // V_b = lambda d_i d_j l_ij, 1/m
  double largest_rupture_gap = 0;   // m
  double required_reach = 0;        // m, how far beyond contact the list must reach for this lambda
  double coordination = 0;          // z = 2 bonds / grains
};

// The bridges' law coefficients by pair, one column each, so that the pair kernel reads them with
// vector loads (engine/pair_kernel.hpp, PairKernelInput::bonds).
struct CapillaryColumns {
  // f_c in contact is scaled_exp_b + scaled_c (make_capillary_bridge): not stored, the kernel adds them.
  std::vector<double> scaled_exp_b, scaled_c, decay, rupture_gap;

  void assign(std::size_t pairs) {
    for (auto* column : {&scaled_exp_b, &scaled_c, &decay, &rupture_gap}) column->assign(pairs, 0.0);
  }
  void set(std::size_t p, const CapillaryBridge& b) {
    scaled_exp_b[p] = b.scaled_exp_b, scaled_c[p] = b.scaled_c, decay[p] = b.decay, rupture_gap[p] = b.rupture_gap;
  }
  CapillaryBridge at(std::size_t p) const {
    return {scaled_exp_b[p] + scaled_c[p], scaled_exp_b[p], scaled_c[p], decay[p], rupture_gap[p]};
  }
};

struct LiquidBridges {
  LiquidProperties liquid;
  Redistribution method = Redistribution::global;
  double water_volume = 0;     // V_w, m^3, constant over a run
  std::vector<double> volume;  // per neighbor pair; 0 = no bond
  CapillaryColumns bridges;    // per neighbor pair, meaningful where volume > 0
  // Method 2: whether the pair touched at the last force evaluation, so that only a contact made
  // since then counts as new ("used only if a new contact is formed"): a contact whose bond was
  // removed (Fig. 17) or broke stays dry until the grains part and meet again. Not checkpointed:
  // it follows from the positions of the last evaluation, which a restored state recomputes.
  std::vector<std::uint8_t> touching;

  void resize(std::size_t pairs) {
    volume.assign(pairs, 0.0);
    bridges.assign(pairs);
    touching.assign(pairs, 0);
  }
  void set_bond(std::size_t pair, double bond_volume, double radius_i, double radius_j) {
    volume[pair] = bond_volume;
    bridges.set(pair, make_capillary_bridge(radius_i, radius_j, bond_volume, liquid));
  }
  std::size_t bond_count() const;
  double volume_in_bonds() const;
  double largest_rupture_gap() const;
};

// Every pair of the list within its de-bonding distance gets a bond with V_b = lambda d_i d_j l_ij and
// the bond volumes add up to all the water (free liquid is reset to zero). The set is the fixed
// point of docs/physics.md, found exactly: a pair joins once lambda >= its threshold (gap / c)^3, where
// delta_max = c lambda^(1/3) and c = (1 + theta/2) (d_i d_j l_ij)^(1/3), so one pass over the sorted
// thresholds, adding each pair that the set's lambda with it still covers, gives a self-consistent
// set (every bond within its rupture distance, total volume V_w) that no further pair could join.
// `eligible` (per pair of the list, or null for every pair): only pairs that touch or are marked may
// join (Redistribution::global_from_contacts).
AttributionReport attribute_bonds(Particles& particles, const NeighborList& list, LiquidBridges& bridges,
                                  const std::vector<std::uint8_t>* eligible = nullptr);

// Splits a released volume between two grains in proportion to their diameters (method 2's rule; also
// where a broken bond's liquid waits for the next global re-attribution under method 1).
inline void release_to_grains(Particles& particles, Index i, Index j, double released) {
  const double share_i = released * particles.radius[i] / (particles.radius[i] + particles.radius[j]);
  particles.free_liquid[i] += share_i;
  particles.free_liquid[j] += released - share_i;
}

// Removes `fraction` of the bonds at random (paper Fig. 17); their liquid goes to their grains as free
// liquid, so the water content is unchanged. Returns the number removed.
std::size_t remove_bonds_at_random(Particles& particles, const NeighborList& list, LiquidBridges& bridges,
                                   double fraction, std::uint64_t seed);

// The bond lifecycle between rebuilds of the neighbor list: a force evaluation records, per slot
// and in pair order, the bonds stretched past their rupture distance and, under method 2, the new
// contacts; apply() then releases each broken bond's liquid to its grains and forms method 2's new
// bonds from their grains' free liquid (docs/physics.md, "Water content and bond volumes").
class BondEvents {
 public:
  void start(std::size_t slots);
  // The pairs [begin, end) of the evaluation just done, by their gaps (m); `any_stretched`: the
  // kernel counted a bond past rupture among them. Updates method 2's touching flags.
  void record(LiquidBridges& bonds, const Particles& grains, const NeighborList& list, const double* gap,
              std::size_t begin, std::size_t end, std::size_t slot, bool any_stretched);
  // Applies what was recorded, in pair order (the same for any thread count). A new bond must not
  // outrun the list: `reach` (m) widens to 1.1 times its rupture distance; returns whether it did.
  bool apply(LiquidBridges& bonds, Particles& grains, const NeighborList& list, double& reach);

 private:
  std::vector<std::vector<Index>> broken_, touching_;  // per slot (a block of pairs), in pair order
  std::vector<Index> new_contacts_of_grain_;
  std::vector<double> even_share_of_grain_;
};

// Method 2's bonds and touching contacts across a neighbor-list rebuild, by grain pair (method 1
// keeps none: it re-attributes all the liquid at the rebuild).
class KeptBonds {
 public:
  static KeptBonds remember(const LiquidBridges& bonds, const NeighborList& list);
  // Puts them into `bonds`, already sized to the rebuilt list; returns the grains of the first bond
  // the new list lacks (its reach fell short of the bond's rupture distance), if any.
  std::optional<std::pair<Index, Index>> restore(LiquidBridges& bonds, const NeighborList& list) const;

 private:
  struct Bond {
    Index i, j;
    double volume;
    CapillaryBridge bridge;
  };
  std::vector<Bond> bonds_;
  std::vector<std::pair<Index, Index>> touching_;
};

// |bonds + free liquid - V_w| / V_w, summed with compensation so the check is exact to rounding.
double liquid_balance_error(const Particles& particles, const LiquidBridges& bridges);

}  // namespace pendular
