#include "validation/fabric.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pendular {

namespace {
// Principal angle (deg, [0, 180)) and anisotropy of the 2-D tensor [[a, c], [c, b]].
std::pair<double, double> principal(double a, double b, double c) {
  const double half_difference = 0.5 * (a - b);
  const double radius = std::hypot(half_difference, c);
  double angle = 0.5 * std::atan2(2.0 * c, a - b) * 180.0 / std::numbers::pi;
  if (angle < 0.0) angle += 180.0;
  return {angle, a + b > 0.0 ? 2.0 * radius / (a + b) : 0.0};
}

void add_to_histogram(std::vector<double>& h, double u, double v) {
  double angle = std::atan2(v, u) * 180.0 / std::numbers::pi;  // a direction, not a vector: fold to [0, 180)
  if (angle < 0.0) angle += 180.0;
  if (angle >= 180.0) angle -= 180.0;
  const auto bin = static_cast<std::size_t>(angle / 180.0 * static_cast<double>(h.size()));
  h[std::min(bin, h.size() - 1)] += 1.0;
}
}  // namespace

std::vector<FabricClass> bond_fabric(const std::vector<double>& branches, const std::vector<double>& forces, int bins) {
  if (branches.size() != 3 * forces.size()) throw std::invalid_argument("bond_fabric: one branch per force");
  double mean = 0;
  for (double f : forces) mean += f;
  mean = forces.empty() ? 0.0 : mean / static_cast<double>(forces.size());
  std::vector<FabricClass> classes(4);
  const char* names[] = {"all", "strong", "weak", "tensile"};
  for (std::size_t k = 0; k < classes.size(); ++k) classes[k].name = names[k];
  for (auto& c : classes) {
    c.vertical_histogram.assign(bins, 0.0);
    c.horizontal_histogram.assign(bins, 0.0);
  }
  for (std::size_t b = 0; b < forces.size(); ++b) {
    const double x = branches[3 * b], y = branches[3 * b + 1], z = branches[3 * b + 2];
    const double length = std::sqrt(x * x + y * y + z * z);
    if (length == 0.0) continue;
    const double n[3] = {x / length, y / length, z / length};
    const double f = forces[b];
    for (auto& c : classes) {
      const bool member = c.name == "all" || (c.name == "strong" && f > mean) ||
                          (c.name == "weak" && f > 0.0 && f <= mean) || (c.name == "tensile" && f < 0.0);
      if (!member) continue;
      ++c.bonds;
      c.tensor[0] += n[0] * n[0];
      c.tensor[1] += n[1] * n[1];
      c.tensor[2] += n[2] * n[2];
      c.tensor[3] += n[0] * n[1];
      c.tensor[4] += n[0] * n[2];
      c.tensor[5] += n[1] * n[2];
      add_to_histogram(c.vertical_histogram, n[0], n[2]);
      add_to_histogram(c.horizontal_histogram, n[0], n[1]);
    }
  }
  for (auto& c : classes) {
    if (c.bonds == 0) continue;
    for (auto& t : c.tensor) t /= static_cast<double>(c.bonds);
    const auto [angle, anisotropy] = principal(c.tensor[0], c.tensor[2], c.tensor[4]);
    c.vertical_angle = angle;
    c.vertical_anisotropy = anisotropy;
    c.horizontal_anisotropy = principal(c.tensor[0], c.tensor[1], c.tensor[3]).second;
    for (auto* h : {&c.vertical_histogram, &c.horizontal_histogram}) {
      double total = 0;
      for (double v : *h) total += v;
      for (double& v : *h) v *= static_cast<double>(bins) / total;  // mean 1: an isotropic set is a circle of radius 1
    }
  }
  return classes;
}

}  // namespace pendular
