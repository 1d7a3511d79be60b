#pragma once
// Fabric of the bond network (paper Fig. 14): directions of bonds by class, their polar histograms
// in the vertical plane along the shear direction and in the shear plane, and the second-order
// fabric tensor's principal direction and anisotropy. Frame: x is the shear direction, z is up
// (the paper's figures draw y up).
#include <array>
#include <string>
#include <vector>

namespace pendular {

struct FabricClass {
  std::string name;  // all, strong (f > <f>), weak (0 < f <= <f>), tensile (f < 0)
  std::size_t bonds = 0;
  std::array<double, 6> tensor{};            // <n_i n_j>: xx yy zz xy xz yz
  double vertical_angle = 0;                 // deg in [0, 180), principal direction in the xz plane, from +x towards +z
  double vertical_anisotropy = 0;            // (l1 - l2) / (l1 + l2) of the xz projection
  double horizontal_anisotropy = 0;          // the same in the xy (shear) plane
  std::vector<double> vertical_histogram;    // P(angle) over [0, 180) in the xz plane, normalized to mean 1
  std::vector<double> horizontal_histogram;  // over [0, 180) in the xy plane
};

// `branches`: x y z per bond (from the first grain to the second); `forces`: normal forces.
std::vector<FabricClass> bond_fabric(const std::vector<double>& branches, const std::vector<double>& forces,
                                     int bins = 18);

}  // namespace pendular
