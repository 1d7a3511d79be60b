#include "validation/fits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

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
  if (out.samples > 1) {
    std::vector<double> steady;
    for (std::size_t k = 0; k < value.size(); ++k)
      if (distance[k] >= start) steady.push_back(value[k]);
    const BlockError error = block_standard_error(steady);
    out.standard_error = error.standard_error;
    out.error_dof = error.dof;
    out.error_converged = error.converged;
  }
  return out;
}

namespace {
// Mean and sample standard deviation (n - 1) of a series of two or more values.
std::pair<double, double> mean_and_sd(const std::vector<double>& v) {
  const double n = static_cast<double>(v.size());
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  double squares = 0;
  for (double x : v) squares += (x - mean) * (x - mean);
  return {mean, std::sqrt(squares / (n - 1))};
}
}  // namespace

BlockError block_standard_error(const std::vector<double>& values, std::size_t fewest_blocks) {
  BlockError out;
  out.blocks = values.size();
  if (values.empty()) return out;
  out.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  if (values.size() < 2) return out;
  fewest_blocks = std::max<std::size_t>(fewest_blocks, 2);
  // The standard error at each level of blocks 1, 2, 4, ... while `fewest_blocks` or more remain
  // (always level 0, whatever its count).
  std::vector<double> level = values, errors;
  std::vector<std::size_t> counts;
  while (level.size() >= 2 && (errors.empty() || level.size() >= fewest_blocks)) {
    errors.push_back(mean_and_sd(level).second / std::sqrt(static_cast<double>(level.size())));
    counts.push_back(level.size());
    std::vector<double> halved(level.size() / 2);
    for (std::size_t k = 0; k < halved.size(); ++k) halved[k] = 0.5 * (level[2 * k] + level[2 * k + 1]);
    level = std::move(halved);
  }
  out.naive_error = errors.front();
  std::size_t taken = errors.size() - 1;
  for (std::size_t l = 0; l + 1 < errors.size(); ++l) {
    const double next_error = errors[l + 1] / std::sqrt(2.0 * (static_cast<double>(counts[l + 1]) - 1));
    if (errors[l + 1] <= errors[l] + next_error) {  // no rise beyond the next estimate's own error: a plateau
      taken = l + 1;
      out.converged = true;
      break;
    }
  }
  out.standard_error = errors[taken];
  out.blocks = counts[taken];
  out.block_size = std::size_t{1} << taken;
  out.dof = static_cast<double>(counts[taken]) - 1;
  return out;
}

std::vector<double> moving_mean_over_distance(const std::vector<double>& distance, const std::vector<double>& value,
                                              double length) {
  if (distance.size() != value.size()) throw std::invalid_argument("moving_mean_over_distance: bad series");
  std::vector<double> out(value.size(), std::numeric_limits<double>::quiet_NaN());
  if (value.empty()) return out;
  const double half = 0.5 * length;
  std::size_t low = 0, high = 0;  // the window [low, high) of records, sliding with k (distance rises)
  double sum = 0;
  for (std::size_t k = 0; k < value.size(); ++k) {
    while (high < value.size() && distance[high] <= distance[k] + half) sum += value[high++];
    while (distance[low] < distance[k] - half) sum -= value[low++];
    if (distance[k] - half >= distance.front() && distance[k] + half <= distance.back())
      out[k] = sum / static_cast<double>(high - low);
  }
  return out;
}

BlockPeak largest_block_mean(const std::vector<double>& distance, const std::vector<double>& value, double length,
                             double steady_start) {
  if (distance.size() != value.size() || value.empty() || !(length > 0))
    throw std::invalid_argument("largest_block_mean: bad series");
  BlockPeak out;
  std::vector<double> steady_blocks, steady_records;
  std::size_t records = 0;
  std::size_t k = 0;
  for (std::size_t block = 0; k < value.size(); ++block) {
    const double start = distance.front() + static_cast<double>(block) * length;  // not summed: no drift
    double sum = 0;
    std::size_t n = 0;
    for (; k < value.size() && distance[k] < start + length; ++k) sum += value[k], ++n;
    if (k == value.size()) break;  // the block runs past the end of the record: a shorter one is left out
    if (n > 0) {
      const double mean = sum / static_cast<double>(n);
      if (out.blocks == 0 || mean > out.peak) out.peak = mean, out.at = start;
      ++out.blocks;
      records += n;
      if (start >= steady_start - 1e-9 * length) steady_blocks.push_back(mean);  // a start at it, to rounding
    }
  }
  if (out.blocks == 0) throw std::invalid_argument("largest_block_mean: the record is shorter than one block");
  for (std::size_t j = 0; j < value.size(); ++j)
    if (distance[j] >= steady_start) steady_records.push_back(value[j]);
  if (steady_records.empty()) throw std::invalid_argument("largest_block_mean: no record in the steady state");
  const BlockError steady = block_standard_error(steady_records);
  out.steady_mean = steady.mean;
  out.ratio = out.peak / out.steady_mean;
  out.records_per_block = records / out.blocks;
  out.steady_blocks = steady_blocks.size();
  if (steady_blocks.size() >= 2) {
    out.block_noise = mean_and_sd(steady_blocks).second;
    out.noise_dof = static_cast<double>(steady_blocks.size()) - 1;
  } else if (std::isfinite(steady.standard_error) && steady.dof > 0) {
    // Too short a steady state for two blocks: a block of m records scatters by the steady mean's
    // correlated error scaled from its n records to m, sqrt(n / m) x its standard error.
    out.block_noise =
        steady.standard_error * std::sqrt(static_cast<double>(steady_records.size()) /
                                          static_cast<double>(std::max<std::size_t>(out.records_per_block, 1)));
    out.noise_dof = steady.dof;
  }
  if (std::isfinite(out.block_noise))
    out.ratio_error = std::abs(out.ratio) * std::hypot(out.block_noise / out.peak, steady.standard_error / steady.mean);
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

namespace {
// w_m's interval from each c's 95 % half width about `threshold`: the smallest w from which on every
// c - threshold + shift x half width is >= 0, scanning from the wettest, at shift +1, 0 and -1.
SaturationInterval interval_from_half_widths(const std::vector<double>& water, const std::vector<double>& cohesion,
                                             double threshold, const std::vector<double>& half_width) {
  std::vector<std::size_t> order(water.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return water[a] > water[b]; });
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
}  // namespace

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
  return interval_from_half_widths(water, cohesion, threshold, half_width);
}

Plateau saturation_plateau(const std::vector<double>& water, const std::vector<double>& cohesion,
                           const std::vector<double>& errors, const std::vector<double>& dofs, double fraction) {
  if (water.size() != cohesion.size() || water.size() != errors.size() || water.size() != dofs.size() || water.empty())
    throw std::invalid_argument("saturation_plateau: bad series");
  std::vector<std::size_t> order(water.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return water[a] > water[b]; });
  const auto has_error = [&](std::size_t k) { return std::isfinite(errors[k]) && errors[k] > 0 && dofs[k] > 0; };
  const bool weighted = std::all_of(order.begin(), order.end(), has_error);
  // The mean the estimator takes over the `count` wettest water contents (weights 1 / sigma^2, or equal).
  const auto mean_of_wettest = [&](std::size_t count) {
    double sum = 0, total = 0;
    for (std::size_t m = 0; m < count; ++m) {
      const double weight = weighted ? 1 / (errors[order[m]] * errors[order[m]]) : 1.0;
      sum += weight * cohesion[order[m]], total += weight;
    }
    return sum / total;
  };
  // w_m from the dry side: the smallest w whose c reaches fraction x the mean over every wetter w.
  // Every w from there on is a member, a wetter c that dips below included: membership decided by
  // w, not by each c's own draw, which would keep the high draws and bias the mean upwards. The
  // candidate stays out of the mean it is held against: with inverse-variance weights a precise dry c
  // would otherwise make that mean its own and a rising c(w) read as saturated from its first point.
  std::size_t count = 1;
  for (std::size_t m = order.size(); m-- > 1;)
    if (cohesion[order[m]] >= fraction * mean_of_wettest(m)) {
      count = m + 1;
      break;
    }
  Plateau out;
  out.members.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count));
  out.from_water = water[out.members.back()];
  out.weighted = weighted;
  const double n = static_cast<double>(out.members.size());
  if (out.weighted) {
    double total = 0;
    for (const std::size_t k : out.members) total += 1 / (errors[k] * errors[k]);
    std::vector<double> parts, part_dofs;
    for (const std::size_t k : out.members) {
      const double a = 1 / (errors[k] * errors[k]) / total;
      out.weights.push_back(a);
      out.value += a * cohesion[k];
      parts.push_back(a * errors[k]);
      part_dofs.push_back(dofs[k]);
    }
    out.standard_error = 1 / std::sqrt(total);
    out.dof = welch_satterthwaite_dof(parts, part_dofs);
  } else {
    for (const std::size_t k : out.members) out.weights.push_back(1 / n), out.value += cohesion[k] / n;
    if (out.members.size() >= 2) {
      double squares = 0;
      for (const std::size_t k : out.members) squares += (cohesion[k] - out.value) * (cohesion[k] - out.value);
      out.standard_error = std::sqrt(squares / (n - 1) / n);
      out.dof = n - 1;
    }
  }
  return out;
}

std::optional<SaturationInterval> saturation_interval(const std::vector<double>& water,
                                                      const std::vector<double>& cohesion,
                                                      const std::vector<double>& errors,
                                                      const std::vector<double>& dofs, const Plateau& plateau,
                                                      double fraction) {
  if (water.size() != cohesion.size() || water.size() != errors.size() || water.size() != dofs.size() || water.empty())
    throw std::invalid_argument("saturation: bad series");
  for (std::size_t k = 0; k < water.size(); ++k)
    if (!std::isfinite(errors[k]) || !(dofs[k] > 0)) return std::nullopt;
  const double threshold = fraction * plateau.value;
  std::vector<double> half_width(water.size());  // of the 95 % interval of c - threshold
  for (std::size_t k = 0; k < water.size(); ++k) {
    // c_k - fraction sum_j a_j c_j = sum_j (delta_jk - fraction a_j) c_j over independent c_j.
    std::vector<double> coefficient(water.size(), 0.0);
    coefficient[k] = 1;
    for (std::size_t m = 0; m < plateau.members.size(); ++m)
      coefficient[plateau.members[m]] -= fraction * plateau.weights[m];
    std::vector<double> parts, part_dofs;
    double variance = 0;
    for (std::size_t j = 0; j < water.size(); ++j) {
      if (coefficient[j] == 0) continue;
      parts.push_back(std::abs(coefficient[j]) * errors[j]);
      part_dofs.push_back(dofs[j]);
      variance += parts.back() * parts.back();
    }
    half_width[k] = t_factor_95(welch_satterthwaite_dof(parts, part_dofs)) * std::sqrt(variance);
  }
  return interval_from_half_widths(water, cohesion, threshold, half_width);
}

}  // namespace pendular
