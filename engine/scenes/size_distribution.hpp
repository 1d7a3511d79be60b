#pragma once
// Discrete grain-size classes and the moments the paper uses.
#include <cstdint>
#include <vector>

namespace pendular {

enum class FractionBasis { volume, number };

struct SizeClass {
  double diameter = 0;  // m
  double fraction = 0;  // of the basis, need not be normalized
};

struct SizeDistribution {
  std::vector<SizeClass> classes;
  FractionBasis basis = FractionBasis::volume;

  std::vector<double> number_fractions() const;  // normalized
  // <d^k> over the number distribution.
  double number_moment(double k) const;
  double number_mean_diameter() const { return number_moment(1.0); }
  // Volume-weighted mean <d^4>/<d^3>: the paper's <d> = 1.65 mm for the simulation mix.
  double volume_mean_diameter() const { return number_moment(4.0) / number_moment(3.0); }
  // Mean grain volume pi/6 <d^3>.
  double mean_grain_volume() const;
};

// Diameters of `count` grains: class counts from the number fractions by largest remainder, in a
// random order drawn from `seed`.
std::vector<double> draw_diameters(const SizeDistribution& distribution, std::size_t count, std::uint64_t seed);

}  // namespace pendular
