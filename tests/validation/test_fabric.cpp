#include <catch2/catch.hpp>
#include <cmath>

#include "engine/random.hpp"
#include "validation/fabric.hpp"

using namespace pendular;

TEST_CASE("fabric: isotropic directions have no anisotropy, aligned ones give their angle", "[validation][fabric]") {
  Random random(3);
  std::vector<double> branches, forces;
  for (int k = 0; k < 100000; ++k) {  // uniform on the sphere
    const double z = random.uniform(-1, 1), phi = random.uniform(0, 2 * 3.141592653589793);
    const double r = std::sqrt(1 - z * z);
    branches.insert(branches.end(), {r * std::cos(phi), r * std::sin(phi), z});
    forces.push_back(random.uniform(-0.2, 2.0));
  }
  const auto iso = bond_fabric(branches, forces);
  CHECK(iso[0].name == "all");
  CHECK(iso[0].tensor[0] == Approx(1.0 / 3.0).epsilon(0.02));  // <n_x n_x> = 1/3 when isotropic
  CHECK(iso[0].vertical_anisotropy < 0.02);
  CHECK(iso[0].horizontal_anisotropy < 0.02);
  CHECK(iso[3].bonds > 0);  // tensile class populated
  // All strong bonds along 135 deg in the xz plane, all tensile ones along 45 deg.
  const double c = std::sqrt(0.5);
  const auto aligned = bond_fabric({-c, 0, c, c, 0, c}, {5.0, -1.0});
  CHECK(aligned[1].vertical_angle == Approx(135.0));
  CHECK(aligned[1].vertical_anisotropy == Approx(1.0));
  CHECK(aligned[3].vertical_angle == Approx(45.0));
}
