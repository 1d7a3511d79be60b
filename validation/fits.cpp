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

namespace {
// The continued fraction of I_x(a, b) (Numerical Recipes' betacf), converging fast for x < (a + 1) / (a + b + 2).
double beta_continued_fraction(double x, double a, double b) {
  constexpr double tiny = 1e-300, precision = 1e-15;
  const double sum = a + b, up = a + 1, down = a - 1;
  double c = 1, d = 1 - sum * x / up;
  d = 1 / (std::abs(d) < tiny ? tiny : d);
  double h = d;
  const auto step = [&](double term) {  // one convergent further; returns its factor on h
    d = 1 + term * d;
    d = 1 / (std::abs(d) < tiny ? tiny : d);
    c = 1 + term / c;
    if (std::abs(c) < tiny) c = tiny;
    h *= d * c;
    return d * c;
  };
  for (int m = 1; m <= 1000; ++m) {
    const double m2 = 2.0 * m;
    step(m * (b - m) * x / ((down + m2) * (a + m2)));
    if (std::abs(step(-(a + m) * (sum + m) * x / ((a + m2) * (up + m2))) - 1) < precision) break;
  }
  return h;
}
}  // namespace

double regularized_incomplete_beta(double x, double a, double b) {
  if (!(a > 0 && b > 0) || !(x >= 0 && x <= 1))
    throw std::invalid_argument("regularized_incomplete_beta: bad argument");
  if (x == 0 || x == 1) return x;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  return x < (a + 1) / (a + b + 2) ? front * beta_continued_fraction(x, a, b) / a
                                   : 1 - front * beta_continued_fraction(1 - x, b, a) / b;
}

double student_t_cdf(double t, double dof) {
  if (!(dof > 0)) throw std::invalid_argument("student_t_cdf: dof must be positive");
  // P(|T| < t) = I_{t^2 / (dof + t^2)}(1/2, dof/2): precise for large dof, where 1 - x would lose digits.
  const double inside = regularized_incomplete_beta(t * t / (dof + t * t), 0.5, 0.5 * dof);
  return t >= 0 ? 0.5 + 0.5 * inside : 0.5 - 0.5 * inside;
}

double student_t_quantile(double probability, double dof) {
  if (!(probability > 0 && probability < 1) || !(dof > 0))
    throw std::invalid_argument("student_t_quantile: need 0 < probability < 1 and dof > 0");
  if (probability < 0.5) return -student_t_quantile(1 - probability, dof);
  double low = 0, high = 1;
  while (student_t_cdf(high, dof) < probability) low = high, high *= 2;  // bracket it: the cdf rises with t
  for (int k = 0; k < 200 && high - low > 1e-13 * high; ++k) {           // bisection: slow, but never astray
    const double mid = 0.5 * (low + high);
    (student_t_cdf(mid, dof) < probability ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

double t_factor_95(double dof) {
  return dof > 0 ? student_t_quantile(0.975, dof) : std::numeric_limits<double>::quiet_NaN();
}

double welch_satterthwaite_dof(const std::vector<double>& errors, const std::vector<double>& dofs) {
  if (errors.size() != dofs.size() || errors.empty())
    throw std::invalid_argument("welch_satterthwaite_dof: bad series");
  double variance = 0, spread = 0;
  for (std::size_t k = 0; k < errors.size(); ++k) {
    const double v = errors[k] * errors[k];
    variance += v;
    spread += v * v / dofs[k];
  }
  // All errors zero: the estimates are exact, and the smallest dof is as good a count as any.
  return spread > 0 ? variance * variance / spread : *std::min_element(dofs.begin(), dofs.end());
}

std::optional<SaturationInterval> saturation_interval(const std::vector<double>& water,
                                                      const std::vector<double>& cohesion,
                                                      const std::vector<double>& errors,
                                                      const std::vector<double>& dofs, double fraction) {
  if (water.size() != cohesion.size() || water.size() != errors.size() || water.size() != dofs.size() || water.empty())
    throw std::invalid_argument("saturation: bad series");
  for (std::size_t k = 0; k < water.size(); ++k)
    if (!std::isfinite(errors[k]) || !(dofs[k] > 0)) return std::nullopt;
  const auto largest = static_cast<std::size_t>(std::max_element(cohesion.begin(), cohesion.end()) - cohesion.begin());
  const double threshold = fraction * cohesion[largest];
  std::vector<double> half_width(water.size());  // of the 95 % interval of c - threshold
  for (std::size_t k = 0; k < water.size(); ++k) {
    const bool self = k == largest;  // c_m against a fraction of itself: one estimate, not two
    const double error = self ? (1 - fraction) * errors[k] : std::hypot(errors[k], fraction * errors[largest]);
    const double dof =
        self ? dofs[k] : welch_satterthwaite_dof({errors[k], fraction * errors[largest]}, {dofs[k], dofs[largest]});
    half_width[k] = t_factor_95(dof) * error;
  }
  std::vector<std::size_t> order(water.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return water[a] > water[b]; });
  // The smallest w from which on every c - threshold + shift x half width is >= 0, scanning from the wettest.
  const auto from_on = [&](double shift, bool* below) {
    double w = std::numeric_limits<double>::infinity();
    for (const std::size_t k : order) {
      if (cohesion[k] - threshold + shift * half_width[k] < 0) {
        if (below) *below = true;
        break;
      }
      w = water[k];
    }
    return w;
  };
  SaturationInterval out;
  out.earliest = from_on(+1, &out.resolved);
  out.central = from_on(0, nullptr);
  out.latest = from_on(-1, nullptr);
  return out;
}

}  // namespace pendular
