#include "validation/force_pdf.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "validation/fits.hpp"

namespace pendular {

Histogram force_histogram(const std::vector<double>& forces, double mean, double lo, double hi, int bins,
                          bool log_bins) {
  if (!(hi > lo) || bins < 1 || (log_bins && !(lo > 0.0))) throw std::invalid_argument("force_histogram: bad window");
  std::vector<double> edges(bins + 1);
  for (int k = 0; k <= bins; ++k)
    edges[k] = log_bins ? lo * std::pow(hi / lo, static_cast<double>(k) / bins) : lo + (hi - lo) * k / bins;
  std::vector<double> counts(bins, 0.0);
  for (const double f : forces) {
    const double x = f / mean;
    if (x < lo || x >= hi) continue;
    const auto at = std::upper_bound(edges.begin(), edges.end(), x) - edges.begin() - 1;
    if (at >= 0 && at < bins) counts[at] += 1.0;
  }
  Histogram h;
  const double total = static_cast<double>(forces.size());
  for (int k = 0; k < bins; ++k) {
    h.center.push_back(log_bins ? std::sqrt(edges[k] * edges[k + 1]) : 0.5 * (edges[k] + edges[k + 1]));
    h.density.push_back(counts[k] / (total * (edges[k + 1] - edges[k])));
    h.count.push_back(counts[k]);
  }
  return h;
}

namespace {
// Least squares over the bins holding at least 5 forces (their relative error is then below 45 %).
PieceFit fit_piece(const Histogram& h, double lo, double hi, bool log_x, bool log_y, double sign) {
  std::vector<double> x, y;
  for (std::size_t k = 0; k < h.center.size(); ++k) {
    if (h.count[k] < 5.0) continue;
    x.push_back(log_x ? std::log(h.center[k]) : h.center[k]);
    y.push_back(log_y ? std::log(h.density[k]) : h.density[k]);
  }
  PieceFit out;
  out.window_lo = lo;
  out.window_hi = hi;
  out.bins = x.size();
  if (x.size() < 3) return out;
  const LineFit line = fit_line(x, y);
  out.value = sign * line.slope;
  out.error = line.slope_error;
  return out;
}
}  // namespace

ForcePdfFit fit_force_pdf(const std::vector<double>& forces, double mean) {
  if (forces.empty() || !(mean > 0.0)) throw std::invalid_argument("fit_force_pdf: need forces with a positive mean");
  ForcePdfFit fit;
  fit.mean = mean;
  const double largest = *std::max_element(forces.begin(), forces.end()) / mean;
  const double most_tensile = *std::min_element(forces.begin(), forces.end()) / mean;
  // Strong forces, f > <f>: ln P = -beta f/<f> + const, over linear bins to where the counts thin out.
  const double strong_hi = std::max(2.0, std::min(largest, 8.0));
  fit.beta = fit_piece(force_histogram(forces, mean, 1.0, strong_hi, 14, false), 1.0, strong_hi, false, true, -1.0);
  // Weak forces, 0.1 <f> < f < <f> (one decade): ln P = -alpha ln(f/<f>) + const, over log bins.
  fit.alpha = fit_piece(force_histogram(forces, mean, 0.1, 1.0, 10, true), 0.1, 1.0, true, true, -1.0);
  // Tensile forces, -f_0 < f < 0: P = gamma f/<f> + const.
  if (most_tensile < 0.0)
    fit.gamma =
        fit_piece(force_histogram(forces, mean, most_tensile, 0.0, 10, false), most_tensile, 0.0, false, false, 1.0);
  return fit;
}

double implied_tensile_extent(double alpha, double beta, double gamma) {
  if (!(gamma > 0 && beta > 0 && alpha < 1)) return NAN;
  const auto excess = [&](double x0) {  // the mean's excess over 1 once the total is 1
    const double a = (1 - gamma * x0 * x0 / 2) / (1 / beta + 1 / (1 - alpha));
    return a * (1 / beta + 1 / (beta * beta) + 1 / (2 - alpha)) - gamma * x0 * x0 * x0 / 6 - 1;
  };
  double lo = 0, hi = std::sqrt(2 / gamma);  // the tensile ramp alone holds everything at hi
  if (!(excess(lo) > 0 && excess(hi) < 0)) return NAN;
  for (int k = 0; k < 100; ++k) (excess(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

}  // namespace pendular
