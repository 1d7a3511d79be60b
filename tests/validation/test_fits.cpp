#include <catch2/catch.hpp>
#include <cmath>

#include "engine/random.hpp"
#include "validation/fits.hpp"

using namespace pendular;

TEST_CASE("Mohr-Coulomb fit recovers mu and c within their standard errors", "[validation][fits]") {
  // tau = 0.48 sigma + 120 Pa plus Gaussian noise of 5 Pa at 12 stresses, over 200 independent draws:
  // the estimates fall within 2 standard errors of the truth about 95 % of the time.
  Random random(17);
  int within = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> sigma, tau;
    for (int k = 0; k < 12; ++k) {
      const double s = 200.0 + 50.0 * k;
      // Box-Muller from the engine's fixed generator, so the test is the same everywhere.
      const double u1 = std::max(random.uniform(), 1e-300), u2 = random.uniform();
      const double noise = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.141592653589793 * u2);
      sigma.push_back(s);
      tau.push_back(0.48 * s + 120.0 + 5.0 * noise);
    }
    const LineFit fit = fit_line(sigma, tau);
    if (std::abs(fit.slope - 0.48) < 2 * fit.slope_error && std::abs(fit.intercept - 120.0) < 2 * fit.intercept_error)
      ++within;
  }
  CHECK(within > 0.85 * trials);
  // Exact data: exact fit, zero errors.
  const LineFit exact = fit_line({200, 400, 600}, {216, 312, 408});
  CHECK(exact.slope == Approx(0.48));
  CHECK(exact.intercept == Approx(120.0));
  CHECK(exact.slope_error == Approx(0.0).margin(1e-12));
}

TEST_CASE("steady state and saturation water content", "[validation][fits]") {
  const SteadyState s = steady_state({0.0, 0.5, 1.0, 1.5, 2.0}, {0.0, 80.0, 100.0, 110.0, 90.0}, 1.0);
  CHECK(s.samples == 3);
  CHECK(s.mean == Approx(100.0));
  CHECK(s.standard_deviation == Approx(10.0));
  CHECK(s.peak == 110.0);
  // c(w) = 20, 80, 115, 120, 118: c_m = 120, 90 % of it (108) is first reached at w = 0.001.
  CHECK(saturation_water_content({0.0002, 0.0005, 0.001, 0.01, 0.02}, {20, 80, 115, 120, 118}) == 0.001);
  // With errors, by hand: c_m = 102.7 +- 4 at w = 0.01, threshold 0.9 c_m = 92.43; at w = 0.001,
  // 81.4 + 2 sqrt(6.7^2 + (0.9 x 4)^2) = 81.4 + 15.2 = 96.6 reaches it, at 1e-4, 40 + 12.3 does not.
  const SaturationEstimate rising = saturation_within_errors({1e-4, 1e-3, 1e-2}, {40, 81.4, 102.7}, {5, 6.7, 4});
  CHECK(rising.water_content == 1e-3);
  CHECK(rising.resolved);                                                          // 1e-4 lies clearly below
  CHECK(saturation_water_content({1e-4, 1e-3, 1e-2}, {40, 81.4, 102.7}) == 1e-2);  // point values: not yet at 1e-3
  CHECK(saturation_within_errors({1e-4, 1e-3, 1e-2}, {40, 81.4, 102.7}, {NAN, NAN, NAN}).water_content ==
        1e-2);  // no error: the point reading
  // A dip clearly below the threshold (50 +- 1 against 0.9 x 110 = 99) at 1e-2: saturated only from 2e-2,
  // where the point reading takes the first w to reach it (1e-3).
  CHECK(saturation_within_errors({1e-3, 1e-2, 2e-2}, {100, 50, 110}, {1, 1, 1}).water_content == 2e-2);
  // Errors that hide the rise: 60 + 2 sqrt(30^2 + 27^2) = 140.7 reaches 90, nothing is clearly below.
  const SaturationEstimate hidden = saturation_within_errors({1e-3, 1e-2}, {60, 100}, {30, 30});
  CHECK(hidden.water_content == 1e-3);
  CHECK_FALSE(hidden.resolved);
  CHECK(saturation_water_content({1e-3, 1e-2, 2e-2}, {100, 50, 110}) == 1e-3);
}
