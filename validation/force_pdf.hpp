#pragma once
// The distribution of normal bond forces and the three fits of Eq. force_pdf (paper Fig. 13):
// exp(-beta f/<f>) for f > <f>, (f/<f>)^-alpha for 0 < f < <f>, gamma (f + f_0)/<f> + P_0 for -f_0 < f < 0.
#include <vector>

namespace pendular {

struct Histogram {
  std::vector<double> center, density;  // of f / <f>; density integrates to the window's share of forces
  std::vector<double> count;            // forces in each bin
};

// `forces` positive in compression; bins over [lo, hi] of f / mean, log-spaced when `log_bins`.
Histogram force_histogram(const std::vector<double>& forces, double mean, double lo, double hi, int bins,
                          bool log_bins);

struct PieceFit {
  double value = 0, error = 0;          // the exponent (alpha, beta) or slope (gamma), with its standard error
  double window_lo = 0, window_hi = 0;  // of f / <f>
  std::size_t bins = 0;                 // bins used (each with at least 5 forces)
};

struct ForcePdfFit {
  double mean = 0;  // <f_n>
  PieceFit alpha, beta, gamma;
};

// Fits relative to `mean` (pass <f_n>); the tensile window runs from the most tensile force to 0.
ForcePdfFit fit_force_pdf(const std::vector<double>& forces, double mean);

// The tensile extent x0 = f_0 / <f_n> for which Eq. force_pdf with these exponents and P_0 = 0 is a
// distribution of f / <f_n> with total 1 and mean 1 (the weak part continuous with the strong one at
// <f_n>): with A the weak part's prefactor, A (1/beta + 1/(1 - alpha)) + gamma x0^2 / 2 = 1 and
// A (1/beta + 1/beta^2 + 1/(2 - alpha)) - gamma x0^3 / 6 = 1. NaN when no x0 satisfies both.
double implied_tensile_extent(double alpha, double beta, double gamma);

}  // namespace pendular
