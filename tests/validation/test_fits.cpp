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

TEST_CASE("Student's t: the 95 % two-sided factor at 1, 2, 10 and many degrees of freedom", "[validation][fits]") {
  // Tabulated t_0.975 (e.g. Abramowitz & Stegun, Table 26.10): 12.706, 4.303, 2.228; the normal's 1.960.
  CHECK(t_factor_95(1) == Approx(12.7062).epsilon(1e-5));
  CHECK(t_factor_95(2) == Approx(4.30265).epsilon(1e-5));
  CHECK(t_factor_95(10) == Approx(2.22814).epsilon(1e-5));
  CHECK(t_factor_95(1e6) == Approx(1.95996).epsilon(1e-5));
  // At 1 dof t is Cauchy (t = tan(pi (p - 1/2))), at 2 dof t = (2p - 1) sqrt(2 / (1 - (2p - 1)^2)): closed forms.
  CHECK(student_t_quantile(0.9, 1) == Approx(std::tan(3.141592653589793 * 0.4)).epsilon(1e-9));
  CHECK(student_t_quantile(0.99, 2) == Approx(0.98 * std::sqrt(2 / (1 - 0.98 * 0.98))).epsilon(1e-9));
  CHECK(student_t_quantile(0.025, 10) == Approx(-2.22814).epsilon(1e-5));  // symmetric
  CHECK(student_t_cdf(0, 3) == Approx(0.5));
  CHECK(std::isnan(t_factor_95(0)));  // a line through two points has no error to scale
  // I_x(a, 1) = x^a and I_x(1, b) = 1 - (1 - x)^b.
  CHECK(regularized_incomplete_beta(0.3, 2.5, 1) == Approx(std::pow(0.3, 2.5)).epsilon(1e-12));
  CHECK(regularized_incomplete_beta(0.7, 1, 3.5) == Approx(1 - std::pow(0.3, 3.5)).epsilon(1e-12));
  // Welch-Satterthwaite: two equal errors at 1 dof each make 2 dof; one dominant error keeps its own.
  CHECK(welch_satterthwaite_dof({3, 3}, {1, 1}) == Approx(2));
  CHECK(welch_satterthwaite_dof({10, 1e-3}, {4, 1}) == Approx(4).epsilon(1e-6));
}

TEST_CASE("saturation water content as a 95 % interval", "[validation][fits]") {
  // c = 70, 81.4, 102.7 with errors 5, 6.7, 4; threshold 0.9 x 102.7 = 92.43. A difference of two fits at n dof
  // each has between n and 2n (Welch-Satterthwaite), so at 10 dof its t lies between 2.09 and 2.23.
  // At 1e-3: 81.4 - 92.43 = -11.03, error sqrt(6.7^2 + 3.6^2) = 7.61: -11.03 + 2.09 x 7.61 > 0, c may be saturated,
  // though not as a value. At 1e-4: -22.43 + 2.23 x sqrt(5^2 + 3.6^2) = -22.43 + 13.7 < 0, clearly below.
  // At 1e-2, c_m against 0.9 of itself: 10.27 - 2.23 x 0.4 > 0, clearly saturated.
  const auto rising = saturation_interval({1e-4, 1e-3, 1e-2}, {70, 81.4, 102.7}, {5, 6.7, 4}, {10, 10, 10});
  REQUIRE(rising);
  CHECK(rising->earliest == 1e-3);
  CHECK(rising->central == 1e-2);
  CHECK(rising->latest == 1e-2);
  CHECK(rising->resolved);
  // The same at 1 dof (three stresses), t from 4.30 to 12.71: 1e-4 may be saturated too (-22.43 + 4.30 x 6.16 > 0),
  // nothing is clearly below, and c_m, 10.27 against 12.71 x 0.4 = 5.08, is still clearly above 0.9 c_m.
  const auto one_dof = saturation_interval({1e-4, 1e-3, 1e-2}, {70, 81.4, 102.7}, {5, 6.7, 4}, {1, 1, 1});
  REQUIRE(one_dof);
  CHECK(one_dof->earliest == 1e-4);
  CHECK_FALSE(one_dof->resolved);
  CHECK(one_dof->central == 1e-2);
  CHECK(one_dof->latest == 1e-2);
  // c_m with an error over a tenth of itself / t: saturation is seen nowhere (10.27 < 12.71 x 1.0).
  CHECK(std::isinf(saturation_interval({1e-3, 1e-2}, {100, 102.7}, {10, 10}, {1, 1})->latest));
  // Two stresses: no standard error, no interval.
  CHECK_FALSE(saturation_interval({1e-3, 1e-2}, {60, 100}, {NAN, NAN}, {0, 0}));
}
