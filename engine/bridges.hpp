#pragma once
// The liquid bond set: which grain pairs hold a bridge and with what volume, the attribution of a
// water content to bonds (docs/physics.md, "Water content and bond volumes"), the two redistribution
// methods, and the liquid budget. Bonds are stored aligned with the neighbor list's pairs.
#include <cstdint>
#include <vector>

#include "engine/capillary_law.hpp"
#include "engine/neighbors.hpp"
#include "engine/particles.hpp"

namespace pendular {

enum class Redistribution {
  global = 1,  // method 1: re-attribute all the water at every neighbor-list rebuild (paper default)
  local = 2,   // method 2: a broken bond's liquid stays on its grains until they touch another grain
};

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
AttributionReport attribute_bonds(Particles& particles, const NeighborList& list, LiquidBridges& bridges);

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

// |bonds + free liquid - V_w| / V_w, summed with compensation so the check is exact to rounding.
double liquid_balance_error(const Particles& particles, const LiquidBridges& bridges);

}  // namespace pendular
