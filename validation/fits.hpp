#pragma once
// Fits over stored results: pure functions, tested on synthetic data.
#include <vector>

namespace pendular {

struct LineFit {
  double slope = 0, intercept = 0;
  double slope_error = 0, intercept_error = 0;  // standard errors (need 3 points or more)
  std::size_t points = 0;
};

// Least squares y = slope x + intercept; for Mohr-Coulomb, tau_m = mu sigma + c (Eq. Mohr-Coulomb).
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

struct SteadyState {
  double mean = 0, standard_deviation = 0;  // over shear distance >= start
  double peak = 0;                          // largest value over the whole run
  std::size_t samples = 0;
};

// tau_m: mean and spread of `value` once `distance` >= `start` (docs/physics.md: start = <d>).
SteadyState steady_state(const std::vector<double>& distance, const std::vector<double>& value, double start);

// w_m: the smallest water content whose cohesion reaches `fraction` of the largest (c_m).
double saturation_water_content(const std::vector<double>& water, const std::vector<double>& cohesion,
                                double fraction = 0.9);
// The same judged with each cohesion's standard error: the smallest water content from which on c
// is not told apart from fraction x c_m, i.e. c + standard_errors x sqrt(sigma_c^2 + (fraction
// sigma_c_m)^2) reaches fraction x c_m there and at every larger w (saturation is a state c stays
// in). Resolved when a smaller w has a c clearly below (the rise is seen, not hidden by the errors).
// A missing (NaN) error counts as zero.
struct SaturationEstimate {
  double water_content = 0;
  bool resolved = false;
};
SaturationEstimate saturation_within_errors(const std::vector<double>& water, const std::vector<double>& cohesion,
                                            const std::vector<double>& errors, double fraction = 0.9,
                                            double standard_errors = 2.0);

}  // namespace pendular
