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
  // Three steady records: no level of blocks beyond the first, sd / sqrt(3) at 2 dof, not converged.
  CHECK(s.standard_error == Approx(10.0 / std::sqrt(3.0)));
  CHECK(s.error_dof == 2);
  CHECK_FALSE(s.error_converged);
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

namespace {
// A standard normal draw from the engine's fixed generator (Box-Muller), so the tests are the same everywhere.
double normal(Random& random) {
  const double u1 = std::max(random.uniform(), 1e-300), u2 = random.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.141592653589793 * u2);
}
}  // namespace

TEST_CASE("block averaging: the standard error of an AR(1) series' mean, known analytically", "[validation][fits]") {
  // x_t = phi x_{t-1} + e_t with unit noise: var x = 1 / (1 - phi^2), and for n >> 1 / (1 - phi) the
  // variance of the mean is (var x / n) (1 + phi) / (1 - phi) = 1 / (n (1 - phi)^2). At phi = 0.9 and
  // n = 2^16: 10 / 256 = 0.0391, 4.36 times the 0.00897 that treating the records as independent gives.
  const double phi = 0.9;
  const std::size_t n = std::size_t{1} << 16;
  const double exact = 1 / (std::sqrt(static_cast<double>(n)) * (1 - phi));
  Random random(2006);
  double ratio_sum = 0;
  const int series = 20;
  for (int s = 0; s < series; ++s) {
    std::vector<double> x(n);
    double previous = normal(random) / std::sqrt(1 - phi * phi);  // drawn from the stationary state
    for (auto& v : x) v = previous = phi * previous + normal(random);
    const BlockError e = block_standard_error(x);
    CAPTURE(s, e.standard_error, e.block_size, e.blocks);
    CHECK(e.converged);
    CHECK(e.standard_error == Approx(exact).epsilon(0.3));                       // one series: its estimate's noise
    CHECK(e.naive_error == Approx(exact * std::sqrt(0.1 / 1.9)).epsilon(0.05));  // sd / sqrt(n), uncorrected
    CHECK(e.dof == Approx(static_cast<double>(e.blocks) - 1));
    ratio_sum += e.standard_error / exact;
  }
  CHECK(ratio_sum / series == Approx(1.0).epsilon(0.08));  // over 20 series the estimator is unbiased within 8 %
  // Independent records: the plateau from the first level on, sd / sqrt(n).
  std::vector<double> white(4096);
  for (auto& v : white) v = 3 + 2 * normal(random);
  const BlockError w = block_standard_error(white);
  CHECK(w.standard_error == Approx(2 / 64.0).epsilon(0.15));
  CHECK(w.mean == Approx(3).margin(0.1));
  // Too few records for blocks: level 0 alone, not converged (a lower bound); one record: no error.
  const BlockError few = block_standard_error({1, 2, 3, 4});
  CHECK(few.standard_error == Approx(std::sqrt(5.0 / 3 / 4)));
  CHECK_FALSE(few.converged);
  CHECK(std::isnan(block_standard_error({1}).standard_error));
}

TEST_CASE("the plateau of a saturating c(w): inverse-variance mean at and beyond w_m", "[validation][fits]") {
  // By hand: c = 40, 100, 121, 119, 120 with errors 5, 5, 2, 2, 1. From the wettest: 120; 119 and 121
  // reach 0.9 x their wetter mean; 100 < 0.9 x 120 = 108 ends the plateau. Weights 1, 1/4, 1/4 (sum 1.5):
  // c_m = (120 + 119 / 4 + 121 / 4) / 1.5 = 120, standard error 1 / sqrt(1.5) = 0.816.
  const std::vector<double> w{1e-4, 5e-4, 1e-3, 1e-2, 2e-2};
  const Plateau p = saturation_plateau(w, {40, 100, 121, 119, 120}, {5, 5, 2, 2, 1}, {10, 10, 10, 10, 10});
  CHECK(p.weighted);
  CHECK(p.value == Approx(120));
  CHECK(p.standard_error == Approx(1 / std::sqrt(1.5)));
  CHECK(p.from_water == 1e-3);
  CHECK(p.members.size() == 3);
  CHECK(p.dof > 10);  // three fits of 10 dof each, combined
  // Without errors (lines through two stresses): the plain mean, its scatter's error at n - 1 dof.
  const Plateau plain = saturation_plateau(w, {40, 100, 121, 119, 120}, {NAN, NAN, NAN, NAN, NAN}, {0, 0, 0, 0, 0});
  CHECK_FALSE(plain.weighted);
  CHECK(plain.value == Approx(120));
  CHECK(plain.standard_error == Approx(std::sqrt(1.0 / 3)));  // sd 1 over sqrt(3)
  CHECK(plain.dof == 2);

  // A c(w) still rising, its driest c the most precise (the paper profile's loci from contacts, issue 36:
  // 70 +- 1, 93 +- 2, 117 +- 5 Pa): 70 < 0.9 x the mean of the two wetter (96), 93 < 0.9 x 117, so the
  // plateau is the wettest alone. With the candidate inside the mean it is held against, 70 reached 0.9 of
  // a mean of 73 that it dominated, and c_m read 73 Pa from w = 0.001.
  const Plateau rising = saturation_plateau({1e-3, 1e-2, 4.9e-2}, {70, 93, 117}, {1, 2, 5}, {1, 1, 1});
  CHECK(rising.members.size() == 1);
  CHECK(rising.from_water == 4.9e-2);
  CHECK(rising.value == Approx(117));

  // A noisy saturating c(w) = 120 (1 - exp(-w / 1.5e-4)) Pa over the paper's sweep, 10 Pa of noise at 10 dof:
  // the plateau finds c_m = 120 on average and its 95 % interval holds it about 95 % of the time, where the
  // largest of the seven c is biased upwards by the noise's largest excursion (about +12 Pa for five draws).
  const std::vector<double> sweep{2e-4, 5e-4, 1e-3, 5e-3, 1e-2, 2e-2, 4.9e-2};
  Random random(51304);
  double plateau_sum = 0, largest_sum = 0;
  int covered = 0;
  const int trials = 400;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> c;
    for (double x : sweep) c.push_back(120 * (1 - std::exp(-x / 1.5e-4)) + 10 * normal(random));
    const Plateau q = saturation_plateau(sweep, c, std::vector<double>(7, 10.0), std::vector<double>(7, 10.0));
    plateau_sum += q.value;
    largest_sum += *std::max_element(c.begin(), c.end());
    if (std::abs(q.value - 120) <= t_factor_95(q.dof) * q.standard_error) ++covered;
  }
  CHECK(plateau_sum / trials == Approx(120).margin(1.5));
  CHECK(largest_sum / trials > 128);  // the estimator it replaces
  CHECK(covered > 0.9 * trials);
}

TEST_CASE("w_m against the plateau: the difference's error counts the c inside the mean once", "[validation][fits]") {
  // The by-hand plateau above (c_m = 120 +- 0.816 from w = 1e-3 on). Threshold 108. At 5e-4, c = 100 is outside
  // the plateau: error sqrt(5^2 + 0.9^2 x 0.667) = 5.06; at 10 dof against the plateau's many, t ~ 2.2, so
  // 100 - 108 + 2.2 x 5.06 > 0: it may be saturated, but its value is not. At 1e-4, 40 - 108 is clearly below.
  const std::vector<double> w{1e-4, 5e-4, 1e-3, 1e-2, 2e-2}, c{40, 100, 121, 119, 120}, e{5, 5, 2, 2, 1};
  const std::vector<double> dof(5, 10.0);
  const Plateau p = saturation_plateau(w, c, e, dof);
  const auto range = saturation_interval(w, c, e, dof, p);
  REQUIRE(range);
  CHECK(range->earliest == 5e-4);
  CHECK(range->central == 1e-3);
  CHECK(range->latest == 1e-3);  // 119 - 108 = 11 against t x ~1.9: clearly saturated
  CHECK(range->resolved);
  // One member alone: c against 0.9 of itself is (1 - 0.9) c's error, as saturation_interval with the largest c.
  const Plateau alone = saturation_plateau({1e-3, 1e-2}, {50, 100}, {4, 4}, {1, 1});
  REQUIRE(alone.members.size() == 1);
  const auto one = saturation_interval({1e-3, 1e-2}, {50, 100}, {4, 4}, {1, 1}, alone);
  const auto largest = saturation_interval({1e-3, 1e-2}, {50, 100}, {4, 4}, {1, 1});
  CHECK(one->earliest == largest->earliest);
  CHECK(one->latest == largest->latest);
  CHECK_FALSE(saturation_interval({1e-3, 1e-2}, {50, 100}, {NAN, NAN}, {0, 0}, alone));
}

TEST_CASE("a peak read from block means: a noisy flat record has none, a real one is found", "[validation][fits]") {
  // tau = 100 Pa plus 15 Pa of independent noise at 2,500 records over 5 <d> (<d> = 1): the largest record lies
  // some 3.5 sd above (a ratio near 1.5, over the 1.35 a peak must exceed), the largest of 50 block means of
  // 0.1 <d> (50 records, 2.1 Pa of noise each) only about 2.3 x 2.1 Pa above.
  Random random(73);
  std::vector<double> d, flat, peaked;
  for (int k = 0; k < 2500; ++k) {
    d.push_back(5.0 * k / 2500);
    flat.push_back(100 + 15 * normal(random));
    // The same noise on a peak of +60 Pa over 0.3 <d> around 0.5 <d>.
    peaked.push_back(flat.back() + (std::abs(d.back() - 0.5) < 0.15 ? 60.0 : 0.0));
  }
  const BlockPeak none = largest_block_mean(d, flat, 0.1, 1.0);
  CHECK(*std::max_element(flat.begin(), flat.end()) / 100 > 1.35);  // the record maximum the estimator replaces
  CHECK(none.ratio < 1.1);
  CHECK(none.ratio + t_factor_95(none.noise_dof) * none.ratio_error < 1.35);  // its whole interval: no peak
  CHECK(none.block_noise == Approx(15 / std::sqrt(50.0)).epsilon(0.3));
  CHECK(none.records_per_block == 50);
  CHECK(none.blocks == 49);  // the 50th block would run past the last record
  const BlockPeak found = largest_block_mean(d, peaked, 0.1, 1.0);
  CHECK(found.ratio == Approx(1.6).epsilon(0.05));
  CHECK(found.at >= 0.3);
  CHECK(found.at <= 0.6);
  CHECK(found.ratio - t_factor_95(found.noise_dof) * found.ratio_error > 1.35);
  // A record of 1.2 <d> holds one whole steady block (1.0 to 1.1; the last one runs to the end): its noise is
  // scaled from the 100 steady records' own error, 15 / sqrt(100) x sqrt(100 / 50) = 15 / sqrt(50) Pa.
  const std::vector<double> short_d(d.begin(), d.begin() + 600), short_tau(flat.begin(), flat.begin() + 600);
  const BlockPeak short_run = largest_block_mean(short_d, short_tau, 0.1, 1.0);
  CHECK(short_run.steady_blocks == 1);
  CHECK(short_run.block_noise == Approx(15 / std::sqrt(50.0)).epsilon(0.35));
  CHECK(short_run.noise_dof > 0);
}

TEST_CASE("moving mean over a window of shear distance, whatever the recording interval", "[validation][fits]") {
  // tau = distance on two recordings of [0, 1]: the centred mean of a line is the line itself, where the
  // window fits; NaN where it runs past either end.
  for (const int records : {11, 101}) {
    std::vector<double> d;
    for (int k = 0; k < records; ++k) d.push_back(static_cast<double>(k) / (records - 1));
    const auto m = moving_mean_over_distance(d, d, 0.25);
    CAPTURE(records);
    CHECK(std::isnan(m.front()));
    CHECK(std::isnan(m.back()));
    CHECK(m[static_cast<std::size_t>(records / 2)] == Approx(0.5));
    CHECK(m[static_cast<std::size_t>(3 * (records - 1) / 10)] == Approx(0.3));
  }
}
