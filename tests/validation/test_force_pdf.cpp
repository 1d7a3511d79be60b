#include <catch2/catch.hpp>
#include <cmath>
#include <tuple>

#include "engine/random.hpp"
#include "validation/force_pdf.hpp"

using namespace pendular;

TEST_CASE("Eq. force_pdf fits recover alpha, beta and gamma from samples of the three-piece law", "[validation][pdf]") {
  // Forces in units of <f> drawn from: linear gamma (x + a) + P0 on [-a, 0] (a = 0.5, gamma = 0.15,
  // P0 = 0.05), x^-alpha on (0, 1] (alpha = 0.4), exp(-beta x) on (1, inf) (beta = 1.2), in
  // proportions 20 / 50 / 30 %, by inverse transform with the engine's fixed generator.
  const double a = 0.5, gamma = 0.15, p0 = 0.05, alpha = 0.4, beta = 1.2;
  Random random(23);
  std::vector<double> forces;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double u = random.uniform(), v = random.uniform();
    if (u < 0.2) {
      // Density proportional to gamma (x + a) + p0 on [-a, 0]: solve the quadratic CDF for y = x + a.
      const double total = 0.5 * gamma * a * a + p0 * a;
      const double target = v * total;
      const double y = (-p0 + std::sqrt(p0 * p0 + 2.0 * gamma * target)) / gamma;
      forces.push_back(y - a);
    } else if (u < 0.7) {
      forces.push_back(std::pow(v, 1.0 / (1.0 - alpha)));  // CDF x^(1 - alpha) on (0, 1]
    } else {
      forces.push_back(1.0 - std::log(1.0 - v) / beta);
    }
  }
  const ForcePdfFit fit = fit_force_pdf(forces, 1.0);
  CAPTURE(fit.alpha.value, fit.alpha.error, fit.beta.value, fit.beta.error, fit.gamma.value, fit.gamma.error);
  // Each within three of its standard errors, and the errors small at 2e5 forces.
  CHECK(std::abs(fit.alpha.value - alpha) < 3 * fit.alpha.error + 0.02);
  CHECK(std::abs(fit.beta.value - beta) < 3 * fit.beta.error + 0.02);
  // gamma is the slope of P itself; the sampled P on [-a, 0] is 0.2 (gamma (x + a) + p0) / total.
  const double scale = 0.2 / (0.5 * gamma * a * a + p0 * a);
  CHECK(std::abs(fit.gamma.value - gamma * scale) < 3 * fit.gamma.error + 0.02 * gamma * scale);
  CHECK(fit.alpha.bins >= 8);
  CHECK(fit.beta.bins >= 8);
}

TEST_CASE("the tensile extent the paper's exponents imply makes Eq. force_pdf a distribution of mean 1",
          "[validation][force-pdf]") {
  // alpha 0.4, beta 0.16, gamma 0.15, P_0 = 0: by hand, A (6.25 + 1.667) + 0.075 x0^2 = 1 and
  // A (6.25 + 39.06 + 0.625) - 0.025 x0^3 = 1 give 0.435 x0^2 + 0.025 x0^3 = 4.80, x0 = 3.06.
  const double x0 = implied_tensile_extent(0.4, 0.16, 0.15);
  CHECK(x0 == Approx(3.06).margin(0.01));
  // Property: with that extent both the total and the mean are 1, for other exponents too.
  for (const auto& [alpha, beta, gamma] :
       {std::tuple{0.4, 0.16, 0.15}, std::tuple{0.3, 0.5, 0.4}, std::tuple{0.2, 0.3, 1.0}}) {
    const double x = implied_tensile_extent(alpha, beta, gamma);
    REQUIRE(std::isfinite(x));
    const double a = (1 - gamma * x * x / 2) / (1 / beta + 1 / (1 - alpha));
    CHECK(a * (1 / beta + 1 / (1 - alpha)) + gamma * x * x / 2 == Approx(1.0));
    CHECK(a * (1 / beta + 1 / (beta * beta) + 1 / (2 - alpha)) - gamma * x * x * x / 6 == Approx(1.0).margin(1e-12));
  }
  CHECK(std::isnan(implied_tensile_extent(1.2, 0.16, 0.15)));  // no weak part of finite weight
}
