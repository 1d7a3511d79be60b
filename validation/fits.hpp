#pragma once
// Fits over stored results: pure functions, tested on synthetic data.
#include <optional>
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

// The regularized incomplete beta function I_x(a, b), by its continued fraction (Lentz's method).
double regularized_incomplete_beta(double x, double a, double b);
// Student's t distribution with `dof` degrees of freedom (any dof > 0, not only whole ones): the
// cumulative probability at t, and its inverse (the t below which `probability` of the mass lies).
double student_t_cdf(double t, double dof);
double student_t_quantile(double probability, double dof);
// The factor of a 95 % two-sided interval, estimate +- factor x standard error: t at 0.975 (12.71 at
// 1 dof, 4.30 at 2, 2.23 at 10, 1.96 for many). NaN below one degree of freedom's worth (dof <= 0).
double t_factor_95(double dof);
// Degrees of freedom of a sum of independent estimates with standard errors `errors` and `dofs`
// (Welch-Satterthwaite): (sum s^2)^2 / sum (s^4 / dof).
double welch_satterthwaite_dof(const std::vector<double>& errors, const std::vector<double>& dofs);

// w_m with 95 % two-sided intervals on each c: each c less fraction x c_m, with the standard error of
// that difference and its degrees of freedom (Welch-Satterthwaite over the two fits; the largest c
// against itself is (1 - fraction) c_m), lies in d +- t_factor_95 x error. `earliest`: the smallest w
// from which every c's interval reaches the threshold (c may be saturated there); `central`: the same
// for the values themselves; `latest`: the smallest w from which every c's interval lies at or above
// it (c is saturated there; infinity where none is). `resolved`: a w below `earliest` has a c whose
// interval lies wholly below the threshold (else w_m may lie before the sweep). Nothing where a c has
// no standard error (a line through two stresses).
struct SaturationInterval {
  double earliest = 0, central = 0, latest = 0;
  bool resolved = false;
};
std::optional<SaturationInterval> saturation_interval(const std::vector<double>& water,
                                                      const std::vector<double>& cohesion,
                                                      const std::vector<double>& errors,
                                                      const std::vector<double>& dofs, double fraction = 0.9);

}  // namespace pendular
