// The Young-Laplace bridge by shooting (docs/capillary-reference.md): the meridian is integrated in
// arc length from the contact line on sphere 1, the pressure found so that it meets sphere 2 at the
// contact angle, the filling angle so that it holds the volume.
#include "validation/young_laplace.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <thread>
#include <tuple>

#include "engine/capillary_law.hpp"

namespace pendular::young_laplace {

namespace {
constexpr double pi = std::numbers::pi;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double golden_ratio = 0.6180339887498949;

// Lengths in units of the larger radius, pressure as dP / gamma in its inverse: the shooting works
// on numbers of order one whatever the grains' size.
struct Scaled {
  double r1, r2, gap, theta;
  double c1() const { return -r1 - 0.5 * gap; }  // centres on the x axis, the gap centred on x = 0
  double c2() const { return r2 + 0.5 * gap; }
};

struct State {
  double x, y, phi, volume;  // phi: the meridian's angle to the x axis; volume: pi y^2 dx so far
};

// Young-Laplace along the meridian: dP / gamma = cos(phi) / y - dphi/ds (both principal curvatures).
State slope(const State& s, double p) {
  const double c = std::cos(s.phi);
  return {c, std::sin(s.phi), c / s.y - p, pi * s.y * s.y * c};
}

State step(const State& s, double p, double h) {
  const auto add = [](const State& a, const State& d, double f) {
    return State{a.x + f * d.x, a.y + f * d.y, a.phi + f * d.phi, a.volume + f * d.volume};
  };
  const State k1 = slope(s, p), k2 = slope(add(s, k1, 0.5 * h), p), k3 = slope(add(s, k2, 0.5 * h), p),
              k4 = slope(add(s, k3, h), p);
  return {s.x + h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x), s.y + h / 6 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y),
          s.phi + h / 6 * (k1.phi + 2 * k2.phi + 2 * k3.phi + k4.phi),
          s.volume + h / 6 * (k1.volume + 2 * k2.volume + 2 * k3.volume + k4.volume)};
}

double cap_volume(double r, double filling_angle) {  // the sphere's part beyond its contact line's plane
  const double h = r * (1 - std::cos(filling_angle));
  return pi * h * h * (3 * r - h) / 3;
}

// The axial force across a section, over gamma: conserved along a Young-Laplace meridian.
double section_force(const State& s, double p) { return 2 * pi * s.y * std::cos(s.phi) - pi * s.y * s.y * p; }

enum class Outcome { hit, too_low, too_high };
struct Shot {
  Outcome outcome = Outcome::too_high;
  double approach = 0;  // signed distance to sphere 2 at its closest (a hit: minus the deepest dip), / r2 units
  double residual = 0;  // at the contact: the angle it meets sphere 2 at minus theta, rad
  double filling_angle_2 = 0, volume = 0, force_1 = 0, force_2 = 0, drift = 0, neck = 0, pressure = 0;
  std::vector<double> xs, ys;
};

// One meridian from sphere 1's contact line at filling angle b1 with pressure p. The contact on sphere 2
// is the first crossing of its surface or, for a meniscus that only grazes it, the closest approach.
Shot shoot(const Scaled& g, double b1, double p, int steps_per_chord, bool keep_profile) {
  Shot shot;
  State s{g.c1() + g.r1 * std::cos(b1), g.r1 * std::sin(b1), b1 + g.theta - pi / 2, 0.0};
  const auto distance = [&](const State& t) { return std::hypot(t.x - g.c2(), t.y) - g.r2; };
  const double h = distance(s) / steps_per_chord;
  shot.force_1 = section_force(s, p);
  shot.neck = s.y;
  const double x_start = s.x;
  if (keep_profile) shot.xs.push_back(s.x), shot.ys.push_back(s.y);
  const auto record = [&](const State& t) {
    shot.neck = std::min(shot.neck, t.y);
    shot.drift = std::max(shot.drift, std::abs(section_force(t, p) - shot.force_1) / std::abs(shot.force_1));
    if (keep_profile) shot.xs.push_back(t.x), shot.ys.push_back(t.y);
  };
  const auto contact = [&](const State& at) {  // the bridge's quantities with sphere 2's contact at `at`
    shot.filling_angle_2 = std::atan2(at.y, g.c2() - at.x);
    shot.residual = (pi / 2 - shot.filling_angle_2 - at.phi) - g.theta;
    shot.volume = at.volume - cap_volume(g.r1, b1) - cap_volume(g.r2, shot.filling_angle_2);
    shot.force_2 = section_force(at, p);
    record(at);
  };
  // The smallest distance over [0, span] from `from` (golden section): a closest approach inside a step.
  const auto closest_within = [&](const State& from, double span) {
    double lo = 0, hi = span, a = hi - golden_ratio * hi, b = golden_ratio * hi;
    double fa = distance(step(from, p, a)), fb = distance(step(from, p, b));
    for (int k = 0; k < 50; ++k) {
      if (fa < fb)
        hi = b, b = a, fb = fa, a = hi - golden_ratio * (hi - lo), fa = distance(step(from, p, a));
      else
        lo = a, a = b, fa = fb, b = lo + golden_ratio * (hi - lo), fb = distance(step(from, p, b));
    }
    return fa < fb ? std::pair{a, fa} : std::pair{b, fb};
  };
  // The first crossing from `from` within `span` (bisection), then the deepest dip past it.
  const auto enter = [&](const State& from, double span) {
    double lo = 0, hi = span;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      (distance(step(from, p, mid)) > 0 ? lo : hi) = mid;
    }
    State t = step(from, p, hi);
    shot.outcome = Outcome::hit;
    contact(t);
    double deepest = distance(t);
    for (int n = 0; n < steps_per_chord; ++n) {  // inside sphere 2 (not part of the bridge)
      const State next = step(t, p, h);
      if (distance(next) >= deepest || !(next.y > 0)) break;
      deepest = distance(next);
      t = next;
    }
    shot.approach = std::min(deepest, closest_within(t, std::min(h, 0.5 * h)).second);
  };
  State previous = s;
  double d_previous = distance(s), d_now = d_previous;
  State nearest = s;
  shot.approach = d_now;
  for (int n = 0; n < 6 * steps_per_chord; ++n) {
    const State next = step(s, p, h);
    const double d_next = distance(next);
    if (d_next <= 0) {
      enter(s, h);
      return shot;
    }
    if (!(next.y > 1e-9 * g.r2)) {  // reached the axis: the meniscus bends down too much
      shot.outcome = Outcome::too_low;
      break;
    }
    // At a closest approach the smallest distance over the last two steps decides: a meniscus that
    // nearly grazes sphere 2 (theta near 0) can dip in and out within one step.
    if (n > 0 && d_now < d_previous && d_now <= d_next) {
      const auto [at, least] = closest_within(previous, 2 * h);
      if (least <= 0) {
        enter(previous, at);
        return shot;
      }
      if (least < shot.approach) shot.approach = least, nearest = step(previous, p, at);
    }
    if (next.phi > pi || next.x < x_start - g.r2 || next.x > g.c2()) break;  // curled back or over sphere 2
    previous = s;
    d_previous = d_now;
    d_now = d_next;
    s = next;
    record(s);
  }
  if (shot.outcome != Outcome::too_low) shot.outcome = Outcome::too_high;
  contact(nearest);  // a grazing meniscus's contact is its closest approach
  return shot;
}

// The root of f between a and b (f(a), f(b) of opposite signs) by false position with the Illinois
// step, falling back to bisection when a step stalls: a handful of shots for a smooth f.
template <class F>
double root_between(F&& f, double a, double b, double fa, double fb, double tolerance = 1e-14) {
  int side = 0;
  for (int k = 0; k < 100 && std::abs(b - a) > tolerance * (std::abs(a) + std::abs(b) + 1e-300); ++k) {
    double c = (a * fb - b * fa) / (fb - fa);
    if (!(c > std::min(a, b) && c < std::max(a, b)) || k % 8 == 7) c = 0.5 * (a + b);
    // At least half the tolerance inside: next to an end whose f is nearly 0 a step would land on it
    // again and again without shrinking the bracket.
    const double least = 0.5 * tolerance * (std::abs(a) + std::abs(b) + 1e-300);
    c = std::clamp(c, std::min(a, b) + least, std::max(a, b) - least);
    const double fc = f(c);
    if (fc == 0) return c;
    if ((fc < 0) == (fb < 0)) {
      b = c, fb = fc;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = c, fa = fc;
      if (side == 1) fb *= 0.5;
      side = 1;
    }
  }
  return std::abs(fa) < std::abs(fb) ? a : b;
}

// A meniscus from sphere 1 at filling angle b1 meets sphere 2 for the pressures of one window: below
// it the meniscus curls back over sphere 2, above it it rises in the gap or reaches the axis. Where it
// just grazes sphere 2 at either end of the window it meets it at angle 0; inside, at a larger angle.
// So a filling angle has up to two menisci meeting sphere 2 at theta, one near each end of the window:
// branch a (the lower pressure: the bridge of grains in contact) and branch b, which joins branch a
// where the window closes and carries the family on towards rupture (docs/capillary-reference.md).
struct Window {
  double lo = 0, hit = 0, hi = 0;  // misses at lo and hi, a hit at `hit`
};

double pressure_estimate(const Scaled& g, double b1) {                     // the circle (toroidal) meniscus's
  const double b2 = std::asin(std::min(1.0, g.r1 * std::sin(b1) / g.r2));  // necks of about equal radius
  const double length = g.r1 * (1 - std::cos(b1)) + g.gap + g.r2 * (1 - std::cos(b2));
  const double rho_1 = length / std::max(1e-12, std::cos(b1 + g.theta) + std::cos(b2 + g.theta));
  double rho_2 = g.r1 * std::sin(b1) - rho_1 * (1 - std::sin(b1 + g.theta));
  if (rho_2 <= 0) rho_2 = 0.5 * g.r1 * std::sin(b1);
  return 1 / rho_2 - 1 / rho_1;
}

std::optional<Window> find_window(const Scaled& g, double b1, int steps, double guess) {
  const double width = 3 * std::abs(guess) + 10 / g.r1;
  const auto approach = [&](double p) { return shoot(g, b1, p, steps, false).approach; };
  // The closest approach to sphere 2 falls towards the window from either side: golden section on it,
  // stopped at the first hit.
  double lo = guess - width, hi = guess + width;
  double a = hi - golden_ratio * (hi - lo), b = lo + golden_ratio * (hi - lo), fa = approach(a), fb = approach(b);
  Window w;
  if (approach(guess) < 0) {
    w.hit = guess;
  } else {
    for (int k = 0; k < 80 && fa > 0 && fb > 0; ++k) {
      if (fa < fb)
        hi = b, b = a, fb = fa, a = hi - golden_ratio * (hi - lo), fa = approach(a);
      else
        lo = a, a = b, fa = fb, b = lo + golden_ratio * (hi - lo), fb = approach(b);
      if (hi - lo < 1e-13 * (std::abs(hi) + 1)) break;
    }
    if (fa > 0 && fb > 0) return std::nullopt;
    w.hit = fa <= 0 ? a : b;
  }
  // The first miss on either side, in steps growing from a small one, so that each end is the window's
  // own (further out the closest approach can fall to zero again where the meniscus reaches the axis).
  const double first_step = 0.02 * (std::abs(w.hit) + 1 / g.r1);
  double step = first_step;
  w.lo = w.hit - step;
  for (int k = 0; k < 60 && approach(w.lo) <= 0; ++k) w.lo -= (step *= 1.5);
  step = first_step;
  w.hi = w.hit + step;
  for (int k = 0; k < 60 && approach(w.hi) <= 0; ++k) w.hi += (step *= 1.5);
  return w;
}

struct Branches {
  std::optional<double> a, b;  // the pressure of each branch's meniscus, where it has one
};

Branches branch_pressures(const Scaled& g, double b1, int steps, double guess) {
  Branches out;
  const auto window = find_window(g, b1, steps, guess);
  if (!window) return out;
  const auto approach = [&](double p) { return shoot(g, b1, p, steps, false).approach; };
  const double at_hit = approach(window->hit);
  // The window's ends: where the meniscus just grazes sphere 2 (the closest approach is smooth in p).
  const double end_a = root_between(approach, window->lo, window->hit, approach(window->lo), at_hit);
  const double end_b = root_between(approach, window->hi, window->hit, approach(window->hi), at_hit);
  // A grazing end is a meniscus at theta = 0; an end where the meniscus instead reaches the axis or
  // jumps to another crossing meets sphere 2 at a finite angle there and is none.
  const auto accept = [&](double p, double tolerance) -> std::optional<double> {
    const Shot s = shoot(g, b1, p, steps, false);
    if (std::abs(s.approach) < 1e-9 * g.r2 + 1e-12 && std::abs(s.residual) < tolerance) return p;
    return std::nullopt;
  };
  if (g.theta == 0) {
    out.a = accept(end_a, 1e-4);
    if (std::abs(end_b - end_a) > 1e-12 * (std::abs(end_a) + 1)) out.b = accept(end_b, 1e-4);
    return out;
  }
  // theta > 0: the meniscus meets sphere 2 at 0 at the ends, at more inside; the largest angle (golden
  // section), then a root on each side of it. A miss counts as meeting it at minus its distance.
  const auto angle = [&](double p) {
    const Shot s = shoot(g, b1, p, steps, false);
    return s.approach <= 0 ? s.residual : -g.theta - s.approach;
  };
  double lo = end_a, hi = end_b;
  double a = hi - golden_ratio * (hi - lo), b = lo + golden_ratio * (hi - lo), fa = angle(a), fb = angle(b);
  for (int k = 0; k < 100 && std::max(fa, fb) <= 0 && std::abs(hi - lo) > 1e-12 * (std::abs(hi) + 1); ++k) {
    if (fa > fb)
      hi = b, b = a, fb = fa, a = hi - golden_ratio * (hi - lo), fa = angle(a);
    else
      lo = a, a = b, fa = fb, b = lo + golden_ratio * (hi - lo), fb = angle(b);
  }
  if (std::max(fa, fb) <= 0) return out;  // meets sphere 2 at less than theta everywhere
  const double peak = fa > fb ? a : b, at_peak = std::max(fa, fb);
  const auto check = [&](double p) -> std::optional<double> {
    const Shot s = shoot(g, b1, p, steps, false);
    if (s.outcome == Outcome::hit && std::abs(s.residual) < 1e-8) return p;
    return std::nullopt;
  };
  out.a = check(root_between(angle, end_a, peak, angle(end_a), at_peak));
  out.b = check(root_between(angle, end_b, peak, angle(end_b), at_peak));
  return out;
}

enum class Branch { a, b };

std::optional<Shot> solve_pressure(const Scaled& g, double b1, Branch branch, int steps, bool keep_profile) {
  const Branches p = branch_pressures(g, b1, steps, pressure_estimate(g, b1));
  const std::optional<double>& chosen = branch == Branch::a ? p.a : p.b;
  if (!chosen) return std::nullopt;
  Shot shot = shoot(g, b1, *chosen, steps, keep_profile);
  shot.pressure = *chosen;
  return shot;
}

Bridge to_bridge(double b1, const Shot& shot, double length, double surface_tension) {
  Bridge b;
  const double p = shot.pressure;
  b.volume = shot.volume * length * length * length;
  b.force = shot.force_1 * surface_tension * length;
  b.force_second_contact = shot.force_2 * surface_tension * length;
  b.largest_force_drift = shot.drift;
  b.pressure = p * surface_tension / length;
  b.filling_angle_1 = b1;
  b.filling_angle_2 = shot.filling_angle_2;
  b.neck_radius = shot.neck * length;
  for (const double x : shot.xs) b.profile_x.push_back(x * length);
  for (const double y : shot.ys) b.profile_y.push_back(y * length);
  return b;
}

Scaled scaled(const Spheres& s, double length) {
  return {s.radius_1 / length, s.radius_2 / length, s.gap / length, s.contact_angle};
}

// Filling angles the family is searched over (rad): from a thread to a hemisphere.
constexpr double smallest_filling_angle = 1e-3, largest_filling_angle = 1.5;
constexpr int scan_points = 12;

// The bridges of one gap as one family: branch a from the largest filling angle down, then, where its
// window closes (`closing`) before its volume stops falling, branch b back up. The volume falls along
// it from the largest bridge to the smallest this gap holds (the fold); past the fold the bridges are
// unstable at a given volume, so the family below stops there. With theta = 0 the fold is on branch b;
// with theta > 0 it is usually on branch a, whose pressure turns positive before it.
struct Family {
  const Scaled& g;
  int steps;
  double closing = nan;  // smallest filling angle of branch a's scanned run
  double fold = nan;     // filling angle of the smallest volume
  Branch fold_branch = Branch::a;
  double smallest = nan;                 // the smallest volume
  double low_a = nan;                    // where the stable part of branch a ends (the fold or `closing`)
  std::vector<double> angles, volume_a;  // branch a on the scan grid (NaN: none)

  double volume(double b1, Branch branch) const {
    const auto shot = solve_pressure(g, b1, branch, steps, false);
    return shot ? shot->volume : nan;
  }
  // Golden section for the smallest volume of a branch over [lo, hi]: (angle, volume).
  std::pair<double, double> least(Branch branch, double lo, double hi) const {
    const auto v = [&](double b1) {
      const double value = volume(b1, branch);
      return std::isfinite(value) ? value : std::numeric_limits<double>::infinity();
    };
    double a = hi - golden_ratio * (hi - lo), b = lo + golden_ratio * (hi - lo), fa = v(a), fb = v(b);
    for (int k = 0; k < 30; ++k) {  // the volume is flat at its minimum: 30 steps leave it to ~1e-12
      if (fa < fb)
        hi = b, b = a, fb = fa, a = hi - golden_ratio * (hi - lo), fa = v(a);
      else
        lo = a, a = b, fa = fb, b = lo + golden_ratio * (hi - lo), fb = v(b);
    }
    return fa < fb ? std::pair{a, fa} : std::pair{b, fb};
  }

  Family(const Scaled& gap, int steps_per_chord) : g(gap), steps(steps_per_chord) {
    for (int k = 0; k < scan_points; ++k) {
      angles.push_back(smallest_filling_angle *
                       std::pow(largest_filling_angle / smallest_filling_angle, double(k) / (scan_points - 1)));
      volume_a.push_back(volume(angles.back(), Branch::a));
    }
    int top = scan_points - 1;  // the largest angle with a meniscus (at large theta not a hemisphere's)
    while (top >= 0 && !std::isfinite(volume_a[std::size_t(top)])) --top;
    if (top < 0) return;
    int last = top;  // down the run of scanned angles with a meniscus
    while (last > 0 && std::isfinite(volume_a[std::size_t(last - 1)])) --last;
    // The first minimum coming down from the largest bridge: past it the bridges are unstable, and
    // further down the scan can meet menisci of other families (one pinched to a neck of 1e-3 R2).
    int lowest = top;
    while (lowest > last && volume_a[std::size_t(lowest - 1)] < volume_a[std::size_t(lowest)]) --lowest;
    const auto at = [&](int k) { return angles[std::size_t(k)]; };
    if (lowest > last) {  // the fold inside branch a's run
      std::tie(fold, smallest) = least(Branch::a, at(lowest - 1), at(std::min(lowest + 1, top)));
      fold_branch = Branch::a;
      low_a = closing = fold;
      return;
    }
    if (last == 0) {  // a meniscus down to a thread: this gap holds any small bridge
      closing = low_a = at(0);
      smallest = volume_a.front();
      return;
    }
    double none = at(last - 1), some = at(last);
    for (int k = 0; k < 26; ++k) {  // to 2^-26 of a scan interval: far below what moves the fold's volume
      const double mid = 0.5 * (none + some);
      (std::isfinite(volume(mid, Branch::a)) ? some : none) = mid;
    }
    closing = some;
    const double upper = last < top ? at(last + 1) : at(last);
    const auto [fold_a, least_a] = least(Branch::a, closing, upper);
    // Coming down from the largest bridge, the family's first minimum is the fold. One inside the
    // interval, clear of `closing` by a hundredth of it, is branch a's own; one at `closing` is the
    // volume still falling into branch b. The volumes there do not decide: within a few 1e-4 rad of
    // the window's edge the search can meet a meniscus of another family, with far less liquid or a
    // little more (one moved a theta > 0 rupture distance by 46 %, docs/capillary-reference.md).
    const double margin = 1e-2 * (upper - closing);
    if (fold_a > closing + margin && fold_a < upper - margin) {  // branch a's volume turns up again before it closes
      fold = low_a = fold_a, smallest = least_a, fold_branch = Branch::a;
      return;
    }
    const double at_closing = volume(closing, Branch::a);
    low_a = closing;
    smallest = at_closing;
    // Branch b's smallest volume: over [closing, the next scan angle up], widened while it still falls.
    double hi = at(last) > closing * 1.0001 ? at(last) : closing * 1.5;
    for (int k = 0; k < 20 && volume(hi, Branch::b) < volume(closing + 0.9 * (hi - closing), Branch::b); ++k)
      hi = closing + 2 * (hi - closing);
    const auto [fold_b, least_b] = least(Branch::b, closing, hi);
    if (least_b < at_closing) fold = fold_b, smallest = least_b, fold_branch = Branch::b;
  }

  // The stable bridge of this volume: (filling angle, branch), if the family holds it.
  std::optional<std::pair<double, Branch>> find(double target) const {
    if (!std::isfinite(low_a) || !(target >= smallest)) return std::nullopt;
    const double at_low = volume(low_a, Branch::a);
    if (target >= at_low || fold_branch == Branch::a || !std::isfinite(fold)) {
      // On branch a, whose volume grows with the filling angle above its low end.
      double lo = low_a, hi = nan;
      for (std::size_t k = 0; k < angles.size(); ++k)
        if (angles[k] > low_a && std::isfinite(volume_a[k])) {
          if (volume_a[k] >= target) {
            hi = angles[k];
            break;
          }
          lo = angles[k];
        }
      if (!std::isfinite(hi)) return std::nullopt;  // more than a pendular bridge holds
      const auto excess = [&](double b1) {          // smooth in the filling angle: false position converges fast
        const double v = volume(b1, Branch::a);
        return std::isfinite(v) ? std::log(v / target) : -1.0;
      };
      const double f_lo = lo == low_a && target == smallest ? 0.0 : excess(lo);
      if (f_lo >= 0) return std::pair{lo, Branch::a};
      return std::pair{root_between(excess, lo, hi, f_lo, excess(hi), 1e-12), Branch::a};
    }
    // On branch b between the closing angle and the fold, where the volume falls.
    const auto excess = [&](double b1) {
      const double v = volume(b1, Branch::b);
      return std::isfinite(v) ? std::log(v / target) : 1.0;
    };
    return std::pair{root_between(excess, closing, fold, excess(closing), excess(fold), 1e-12), Branch::b};
  }
};
}  // namespace

std::optional<Bridge> solve_for_filling_angle(const Spheres& spheres, double filling_angle_1, double surface_tension,
                                              const Accuracy& accuracy) {
  const double length = std::max(spheres.radius_1, spheres.radius_2);
  const Scaled g = scaled(spheres, length);
  const auto shot = solve_pressure(g, filling_angle_1, Branch::a, accuracy.steps_per_chord, true);
  if (!shot) return std::nullopt;
  return to_bridge(filling_angle_1, *shot, length, surface_tension);
}

std::optional<Bridge> solve(const Spheres& spheres, double volume, double surface_tension, const Accuracy& accuracy) {
  const double length = std::max(spheres.radius_1, spheres.radius_2);
  const Scaled g = scaled(spheres, length);
  const Family family(g, accuracy.steps_per_chord);
  const auto found = family.find(volume / (length * length * length));
  if (!found) return std::nullopt;
  const auto shot = solve_pressure(g, found->first, found->second, accuracy.steps_per_chord, true);
  if (!shot) return std::nullopt;
  // A bridge that misses the volume is none: close to rupture the window search can lose branch a
  // before it meets branch b, and a volume between their ends has no meniscus the search can reach.
  if (!(std::abs(shot->volume * length * length * length / volume - 1) < 1e-6)) return std::nullopt;
  return to_bridge(found->first, *shot, length, surface_tension);
}

double rupture_gap(const Spheres& spheres, double volume, const Accuracy& accuracy) {
  const double length = std::max(spheres.radius_1, spheres.radius_2);
  const double target = volume / (length * length * length);
  // Rupture: the gap whose smallest bridge holds just the volume. That smallest volume grows smoothly
  // with the gap, so false position on its logarithm, from a bracket about Lian et al.'s estimate.
  const auto excess = [&](double gap) {
    Scaled g = scaled(spheres, length);
    g.gap = gap;
    const Family family(g, accuracy.steps_per_chord);
    return std::isfinite(family.smallest) ? std::log(family.smallest / target) : 10.0;
  };
  double lo = 0.8 * lian_rupture_gap(target, spheres.contact_angle), hi = 1.25 * lo / 0.8;
  double f_lo = excess(lo), f_hi = excess(hi);
  for (int k = 0; k < 20 && f_lo > 0; ++k) hi = lo, f_hi = f_lo, lo *= 0.5, f_lo = excess(lo);
  for (int k = 0; k < 20 && f_hi < 0; ++k) lo = hi, f_lo = f_hi, hi *= 1.5, f_hi = excess(hi);
  if (f_lo > 0 || f_hi < 0) return nan;
  return root_between(excess, lo, hi, f_lo, f_hi, 1e-9) * length;  // a nanometre in a metre
}

double lian_rupture_gap(double volume, double contact_angle) { return rupture_distance(volume, contact_angle); }

double willett_rupture_gap(double radius, double volume, double contact_angle) {
  const double v = volume / (radius * radius * radius);
  return (1 + 0.5 * contact_angle) * (std::cbrt(v) + 0.1 * std::cbrt(v * v)) * radius;
}

double derjaguin_contact_force(double radius_1, double radius_2, double contact_angle, double surface_tension) {
  return 4 * pi * surface_tension * std::cos(contact_angle) * radius_1 * radius_2 / (radius_1 + radius_2);
}

std::vector<ErrorMapPoint> error_map(const ErrorMapGrid& grid, int threads, const Accuracy& accuracy) {
  struct Line {
    double ratio, volume, theta;
  };
  std::vector<Line> lines;
  for (const double ratio : grid.radius_ratios)
    for (const double volume : grid.volumes)
      for (const double theta : grid.contact_angles) lines.push_back({ratio, volume, theta});
  std::vector<std::vector<ErrorMapPoint>> results(lines.size());
  const auto work = [&](std::size_t line_index) {
    const Line& line = lines[line_index];
    // R2 = 1 and R1 = 1 / ratio: the closed form's own scaling (V* = V / R2^3, delta* = gap / R2).
    Spheres spheres{1.0 / line.ratio, 1.0, 0.0, line.theta};
    const double rupture = rupture_gap(spheres, line.volume, accuracy);
    LiquidProperties liquid;
    liquid.surface_tension = 1.0;
    liquid.contact_angle = line.theta;
    const CapillaryBridge closed = make_capillary_bridge(spheres.radius_1, spheres.radius_2, line.volume, liquid);
    const double unit = pi * std::sqrt(spheres.radius_1 * spheres.radius_2);  // pi gamma sqrt(R1 R2), gamma = 1
    for (const double fraction : grid.gap_fractions) {
      ErrorMapPoint point;
      point.radius_ratio = line.ratio;
      point.volume = line.volume;
      point.contact_angle = line.theta;
      point.gap_fraction = fraction;
      point.gap = fraction * rupture;
      point.rupture_reference = rupture;
      point.rupture_closed_form = closed.rupture_gap;
      point.force_closed_form = -closed.force(point.gap) / unit;
      spheres.gap = point.gap;
      const auto bridge = std::isfinite(rupture) ? solve(spheres, line.volume, 1.0, accuracy) : std::nullopt;
      if (!std::isfinite(rupture)) {
        point.force_reference = point.relative_error = nan;
        point.note = "rupture distance not found";
      } else if (bridge) {
        point.force_reference = bridge->force / unit;
        point.relative_error = point.force_closed_form / point.force_reference - 1;
      } else {
        point.force_reference = point.relative_error = nan;
        point.note = "no pendular bridge found";
      }
      results[line_index].push_back(point);
    }
  };
  // The lines are independent, so the map does not depend on the threads. Each thread takes the next
  // line of a queue, the costliest first: above a contact angle of 0 every meniscus needs a search for
  // its largest angle, and the rupture search can meet a jump in the smallest volume that it bisects.
  std::vector<std::size_t> queue(lines.size());
  std::iota(queue.begin(), queue.end(), std::size_t{0});
  std::stable_sort(queue.begin(), queue.end(), [&](std::size_t a, std::size_t b) {
    return std::pair{lines[a].theta, lines[a].volume} > std::pair{lines[b].theta, lines[b].volume};
  });
  std::atomic<std::size_t> next{0};
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(lines.size())));
  std::vector<std::thread> pool;
  for (int t = 0; t < n; ++t)
    pool.emplace_back([&] {
      for (std::size_t k = next++; k < queue.size(); k = next++) work(queue[k]);
    });
  for (auto& thread : pool) thread.join();
  std::vector<ErrorMapPoint> out;
  for (auto& r : results) out.insert(out.end(), r.begin(), r.end());
  return out;
}

std::string grid_key(const ErrorMapGrid& grid, const Accuracy& accuracy) {
  std::string key = fmt::format("young-laplace map v4; steps per chord {}", accuracy.steps_per_chord);
  const auto list = [&key](const char* name, const std::vector<double>& values) {
    key += fmt::format("; {}", name);
    for (const double v : values) key += fmt::format(" {:.17g}", v);
  };
  list("ratios", grid.radius_ratios);
  list("volumes", grid.volumes);
  list("angles", grid.contact_angles);
  list("gaps", grid.gap_fractions);
  return key;
}

}  // namespace pendular::young_laplace
