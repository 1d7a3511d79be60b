#pragma once
// Fits over stored results: pure functions, tested on synthetic data.
#include <limits>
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
  // The mean's standard error corrected for the records' correlation (block_standard_error), with
  // its degrees of freedom (blocks - 1); NaN and 0 for fewer than two records. Not converged: too
  // few records for the blocks to outgrow the correlation, a lower bound.
  double standard_error = std::numeric_limits<double>::quiet_NaN(), error_dof = 0;
  bool error_converged = false;
};

// The standard error of the mean of a correlated series by block averaging (Flyvbjerg & Petersen,
// J. Chem. Phys. 91, 461, 1989): the series is averaged in blocks of 1, 2, 4, ... records; at each
// level the standard error of the mean is the block means' standard deviation over sqrt(blocks),
// itself uncertain by 1 / sqrt(2 (blocks - 1)) of it. It rises with the block while blocks are
// shorter than the correlation and stays once they are longer: the level taken is the first whose
// next level rises by no more than that next estimate's own error (`converged`); where none does
// before fewer than `fewest_blocks` remain, the last level's estimate, with converged false (a lower
// bound). dof: the chosen level's blocks - 1. For independent records it is sd / sqrt(n).
struct BlockError {
  double mean = 0, standard_error = std::numeric_limits<double>::quiet_NaN();
  double naive_error = std::numeric_limits<double>::quiet_NaN();  // sd / sqrt(n), as if independent
  std::size_t block_size = 1, blocks = 0;                         // records per block at the level taken
  double dof = 0;
  bool converged = false;
};
BlockError block_standard_error(const std::vector<double>& values, std::size_t fewest_blocks = 16);

// The mean of `value` over a window of shear distance `length` centred on each record (records whose
// distance lies within half of it either side), so a smoothing does not depend on the recording
// interval; NaN where the window runs past either end of the record.
std::vector<double> moving_mean_over_distance(const std::vector<double>& distance, const std::vector<double>& value,
                                              double length);

// The largest mean over consecutive blocks of shear distance `length` from the first record on (the
// last block, which may run past the end of the record, is left out), against the steady state's
// mean: a peak read without chasing the noise of single records. `block_noise`: the standard
// deviation of the block means that start at or after `steady_start` (what one block mean scatters
// by in the steady state), with `noise_dof` = those blocks - 1, or, where the steady state holds
// fewer than two blocks, its mean's block-averaged standard error scaled to a block's records
// (sqrt(n / m) of it, at its dof); `ratio_error` combines it with the steady mean's error.
struct BlockPeak {
  double peak = 0, at = 0;  // the largest block mean and its block's start
  double steady_mean = 0, ratio = 0;
  double block_noise = std::numeric_limits<double>::quiet_NaN(), noise_dof = 0;
  double ratio_error = std::numeric_limits<double>::quiet_NaN();
  std::size_t blocks = 0, steady_blocks = 0, records_per_block = 0;
};
BlockPeak largest_block_mean(const std::vector<double>& distance, const std::vector<double>& value, double length,
                             double steady_start);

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

// c_m as the level c saturates at: the inverse-variance-weighted mean of c over the water contents at
// and beyond w_m, w_m read from the dry side: the smallest w whose c reaches `fraction` of the mean
// over every wetter w (the wettest w alone where none does). Every w
// from w_m on is a member, so a wetter c that dips stays in the mean. Unlike the largest c, it does
// not pick the noise's largest excursion. Weights 1 / sigma^2 where every c has a standard error (standard error
// 1 / sqrt(sum 1 / sigma^2), dof by Welch-Satterthwaite over the members' fits); else the plain mean
// with the members' scatter (sd / sqrt(n), n - 1 dof), and no error for one member.
struct Plateau {
  double value = 0, standard_error = std::numeric_limits<double>::quiet_NaN(), dof = 0;
  double from_water = 0;             // the plateau's smallest w
  std::vector<std::size_t> members;  // indices into the inputs, from the wettest down
  std::vector<double> weights;       // each member's share of the mean (they sum to 1)
  bool weighted = false;             // inverse-variance weights
};
Plateau saturation_plateau(const std::vector<double>& water, const std::vector<double>& cohesion,
                           const std::vector<double>& errors, const std::vector<double>& dofs, double fraction = 0.9);

// w_m with 95 % intervals as saturation_interval above, against fraction x the plateau's c_m: each
// c - fraction x c_m is a linear combination of the independent c's (c_k less fraction x the
// plateau's weights, c_k among them when k is a member), so its standard error and its
// Welch-Satterthwaite dof follow from the c's own. Nothing where a c has no standard error.
std::optional<SaturationInterval> saturation_interval(const std::vector<double>& water,
                                                      const std::vector<double>& cohesion,
                                                      const std::vector<double>& errors,
                                                      const std::vector<double>& dofs, const Plateau& plateau,
                                                      double fraction = 0.9);

}  // namespace pendular
