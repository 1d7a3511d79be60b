#include "validation/fits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace pendular {

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) throw std::invalid_argument("fit_line: need two or more (x, y) pairs");
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n, my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
  }
  if (sxx == 0.0) throw std::invalid_argument("fit_line: all x are equal");
  LineFit fit;
  fit.points = x.size();
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  if (x.size() > 2) {
    double residual = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double r = y[k] - fit.intercept - fit.slope * x[k];
      residual += r * r;
    }
    const double variance = residual / (n - 2);
    fit.slope_error = std::sqrt(variance / sxx);
    fit.intercept_error = std::sqrt(variance * (1.0 / n + mx * mx / sxx));
  } else {
    fit.slope_error = fit.intercept_error = std::numeric_limits<double>::quiet_NaN();
  }
  return fit;
}

SteadyState steady_state(const std::vector<double>& distance, const std::vector<double>& value, double start) {
  if (distance.size() != value.size()) throw std::invalid_argument("steady_state: series of different lengths");
  SteadyState out;
  out.peak = value.empty() ? 0.0 : *std::max_element(value.begin(), value.end());
  double sum = 0, sum_sq = 0;
  for (std::size_t k = 0; k < value.size(); ++k) {
    if (distance[k] < start) continue;
    sum += value[k];
    sum_sq += value[k] * value[k];
    ++out.samples;
  }
  if (out.samples == 0) throw std::invalid_argument("steady_state: no record beyond the start of the steady state");
  const double n = static_cast<double>(out.samples);
  out.mean = sum / n;
  out.standard_deviation =
      out.samples > 1 ? std::sqrt(std::max(0.0, (sum_sq - n * out.mean * out.mean) / (n - 1))) : 0.0;
  return out;
}

double saturation_water_content(const std::vector<double>& water, const std::vector<double>& cohesion,
                                double fraction) {
  if (water.size() != cohesion.size() || water.empty()) throw std::invalid_argument("saturation: bad series");
  const double c_m = *std::max_element(cohesion.begin(), cohesion.end());
  double w_m = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < water.size(); ++k)
    if (cohesion[k] >= fraction * c_m) w_m = std::min(w_m, water[k]);
  return w_m;
}

SaturationEstimate saturation_within_errors(const std::vector<double>& water, const std::vector<double>& cohesion,
                                            const std::vector<double>& errors, double fraction,
                                            double standard_errors) {
  if (water.size() != cohesion.size() || water.size() != errors.size() || water.empty())
    throw std::invalid_argument("saturation: bad series");
  const auto largest = static_cast<std::size_t>(std::max_element(cohesion.begin(), cohesion.end()) - cohesion.begin());
  const auto error = [&](std::size_t k) { return std::isfinite(errors[k]) ? errors[k] : 0.0; };
  const double threshold = fraction * cohesion[largest];
  std::vector<std::size_t> order(water.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return water[a] > water[b]; });
  SaturationEstimate out{std::numeric_limits<double>::infinity(), false};
  for (const std::size_t k : order) {  // from the wettest down, while c stays within the band
    if (cohesion[k] + standard_errors * std::hypot(error(k), fraction * error(largest)) < threshold) {
      out.resolved = true;  // a smaller w clearly below: the rise is seen
      break;
    }
    out.water_content = water[k];
  }
  return out;
}

}  // namespace pendular
