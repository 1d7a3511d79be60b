#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>

#include "config/config.hpp"
#include "store/case_layout.hpp"
#include "store/hdf5_file.hpp"
#include "validation/checker.hpp"

using namespace pendular;

namespace {
const std::filesystem::path root(PENDULAR_SOURCE_DIR);

// A results directory holding only a capillary-law file with the given kappa values.
std::filesystem::path crafted_results(const std::string& name, const std::vector<double>& kappa) {
  const auto dir = std::filesystem::temp_directory_path() / ("pendular-crafted-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "capillary-law");
  store::File file = store::File::create(dir / "capillary-law" / "curves.h5");
  file.write("kappa", kappa, 1, "N/m");
  file.close();  // seals it: a file without its content digest does not open
  return dir;
}

std::filesystem::path references() {
  const auto path = std::filesystem::temp_directory_path() / "pendular-crafted-references.yaml";
  std::ofstream(path) << R"(references:
  - {id: kappa, quantity: kappa, source: test, why: test, measure: capillary-law.kappa_mean, compare: relative, value: 0.4, tolerance: 0.03, ci: true, ci_why: test}
  - {id: methods, quantity: methods, source: test, why: test, measure: method-compare.relative_difference, compare: below, value: 0.1, ci: false, ci_why: test}
)";
  return path;
}
}  // namespace

TEST_CASE("checker: a passing value passes, a failing one fails, a missing one is not run", "[validation][checker]") {
  const auto cards = root / "materials" / "cards";
  const auto good = check_results(crafted_results("good", {0.39, 0.41}), references(), cards, {});
  REQUIRE(good.size() == 2);
  CHECK(good[0].verdict == Verdict::pass);
  CHECK(good[0].measured == Approx(0.40));
  CHECK(good[0].margin == Approx(0.03));  // |0.40 - 0.4| / 0.4 = 0 against 3 %
  CHECK(good[1].verdict == Verdict::not_run);

  const auto bad = check_results(crafted_results("bad", {0.5}), references(), cards, {});
  CHECK(bad[0].verdict == Verdict::fail);
  CHECK(bad[0].margin == Approx(0.03 - 0.25));  // 25 % off against 3 %
}

TEST_CASE("the repository's references load and every measurement exists", "[validation][checker]") {
  const auto checks = check_results(std::filesystem::temp_directory_path() / "pendular-no-results",
                                    root / "validation" / "references.yaml", root / "materials" / "cards",
                                    load_analysis_manifests(root / "experiments"));
  CHECK(checks.size() >= 10);
  for (const auto& c : checks) {
    CAPTURE(c.id);
    // Only Table II needs no run (it comes from the cards); it passes from the cards alone.
    if (c.measure == "theory.c_th")
      CHECK(c.verdict == Verdict::pass);
    else
      CHECK(c.verdict == Verdict::not_run);
  }
}

TEST_CASE("every manifest's checks exist, and every reference value is claimed by a manifest",
          "[validation][checker]") {
  std::set<std::string> references_ids, claimed;
  for (const auto& c : check_results(std::filesystem::temp_directory_path() / "pendular-no-results",
                                     root / "validation" / "references.yaml", root / "materials" / "cards", {}))
    references_ids.insert(c.id);
  for (const auto& entry : std::filesystem::directory_iterator(root / "experiments")) {
    if (entry.path().extension() != ".yaml") continue;
    for (const auto& id : load_manifest(entry.path(), "paper").checks) {
      CAPTURE(entry.path().filename().string(), id);
      CHECK(references_ids.count(id) == 1);
      claimed.insert(id);
    }
  }
  for (const auto& id : references_ids) {
    CAPTURE(id);
    CHECK(claimed.count(id) == 1);
  }
}

TEST_CASE("checker: Fig. 16's saturation as the paper's own 8 at w = 0.01 and 9 saturated allow",
          "[validation][checker]") {
  // z from 8 at w = 0.01 to 9 at the sweep's end rises by 9/8 - 1: exactly the bound, so the paper's
  // own numbers pass; 9.2 does not; a z that falls fails. The previous reading (last decade's rise
  // under a third of the first's) is judged with its own compare and value.
  const auto cards = root / "materials" / "cards";
  const auto refs = std::filesystem::temp_directory_path() / "pendular-crafted-fig16.yaml";
  std::ofstream(refs) << R"(references:
  - id: fig16
    quantity: z
    source: test
    why: test
    measure: bond-attribution.z_rise_beyond_0.01
    compare: below
    value: 0.125
    ci: false
    ci_why: test
    previous: {measure: bond-attribution.z_curve, compare: rises-then-saturates, value: 0.3333333333333333, reading: old, changed_because: test}
)";
  const auto crafted = [](const std::string& name, const std::vector<double>& z) {
    const auto dir = std::filesystem::temp_directory_path() / ("pendular-crafted-fig16-" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "bond-attribution");
    store::File file = store::File::create(dir / "bond-attribution" / "attribution.h5");
    file.write("water_content", std::vector<double>{1e-4, 1e-3, 0.01, 0.05}, 1, "1");
    file.write("coordination", z, 1, "bonds per grain");
    file.close();
    return dir;
  };
  const auto paper = check_results(crafted("paper", {5.0, 7.0, 8.0, 9.0}), refs, cards, {});
  REQUIRE(paper.size() == 1);
  CHECK(paper[0].verdict == Verdict::pass);
  CHECK(paper[0].measured == Approx(0.125));
  // The previous reading: first decade 5 -> 7 (+2), last decade z(0.005) -> 9; z(0.005) by log-w
  // interpolation between 7 and 8 is 7 + log10(5) = 7.699, so the last decade's rise is 1.301, 0.65 of the first's.
  REQUIRE(paper[0].previous_verdict);
  CHECK(*paper[0].previous_verdict == Verdict::fail);
  CHECK(paper[0].previous_measured == Approx(1.30103 / 2).epsilon(1e-4));
  CHECK(check_results(crafted("steep", {5.0, 7.0, 8.0, 9.2}), refs, cards, {})[0].verdict == Verdict::fail);
  const auto falling = check_results(crafted("falling", {9.0, 8.0, 8.0, 8.5}), refs, cards, {});
  CHECK(falling[0].verdict == Verdict::fail);
}

namespace {
// A shear case file of `experiment` whose steady state (from <d> = 1 mm on) holds tau, sigma = the
// confining stress, and the given z^- and gap-bond fraction.
void crafted_case(const std::filesystem::path& dir, const std::string& experiment, double stress, double water,
                  double tau, double z_gap = 0, double gap_fraction = 0) {
  std::filesystem::create_directories(dir / experiment);
  const std::string id = "sigma-" + std::to_string(static_cast<int>(stress)) + "Pa_w-" + std::to_string(water);
  store::File file = store::File::create(dir / experiment / (id + ".h5"));
  file.attribute("experiment", experiment);
  file.attribute("case", id);
  file.attribute("confining_stress_Pa", stress);
  file.attribute("water_content", water);
  file.attribute("redistribution_method", 1.0);
  file.attribute("bond_removal_fraction", 0.0);
  file.attribute("mean_diameter_m", 1e-3);
  file.attribute("sample_solid_fraction", 0.6);
  for (const char* cost : {"wall_time_s", "grains", "steps", "threads"}) file.attribute(cost, 1.0);
  store::SeriesColumns series;
  for (double d : {0.0, 1e-3, 2e-3}) {
    for (const auto& column : store::SeriesColumns::columns())
      for (std::size_t k = 0; k < column.width; ++k) (series.*column.values).push_back(0.0);
    series.shear_distance.back() = d, series.tau.back() = tau, series.sigma.back() = stress;
    series.z_gap.back() = z_gap, series.gap_bond_fraction.back() = gap_fraction;
  }
  series.write(file.create_group(store::series_group));
  file.close();
}

// Yield loci at one water content: tau = 0.5 sigma + c at 200, 400, 600 Pa, less the residuals
// (e, -2e, e), which are orthogonal to the line: the fit returns c and mu exactly, with residual variance
// 6 e^2 over 1 dof and intercept error sqrt(6 e^2 (1/3 + 400^2 / 80000)) = sqrt(14) e.
std::filesystem::path crafted_loci(const std::string& name, double c, double e) {
  const auto dir = std::filesystem::temp_directory_path() / ("pendular-crafted-loci-" + name);
  std::filesystem::remove_all(dir);
  const double residual[] = {e, -2 * e, e};
  for (int k = 0; k < 3; ++k) {
    const double stress = 200.0 + 200.0 * k;
    crafted_case(dir, "yield-loci", stress, 0.01, 0.5 * stress + c + residual[k]);
  }
  return dir;
}

std::filesystem::path cohesion_references(const std::string& extra = "") {
  const auto path = std::filesystem::temp_directory_path() / "pendular-crafted-cohesion.yaml";
  std::ofstream(path) << R"(references:
  - {id: c_m, quantity: c, source: test, why: test, measure: yield-loci.c_m, compare: relative, value: 120, tolerance: 0.3, ci: false, ci_why: test}
)" << extra;
  return path;
}
}  // namespace

TEST_CASE("checker: an interval inside the band passes, wholly outside fails, across an edge is unresolved",
          "[validation][checker]") {
  // Band 120 +- 30 %: 84 to 156 Pa. Three stresses: 1 dof, t = 12.706, half width 12.706 x sqrt(14) e = 47.54 e.
  const auto cards = root / "materials" / "cards";
  const auto inside = check_results(crafted_loci("inside", 120, 0.5), cohesion_references(), cards, {});
  REQUIRE(inside.size() == 1);
  CHECK(inside[0].measured == Approx(120));
  REQUIRE(inside[0].low);
  CHECK(*inside[0].low == Approx(120 - 23.77).epsilon(1e-3));  // 96.2 to 143.8: inside
  CHECK(*inside[0].high == Approx(120 + 23.77).epsilon(1e-3));
  CHECK(inside[0].verdict == Verdict::pass);
  CHECK(inside[0].uncertainty.find("95 % two-sided") != std::string::npos);
  CHECK(inside[0].one_packing);
  CHECK(packing_note(inside[0]) == "one packing");

  const auto outside = check_results(crafted_loci("outside", 200, 0.5), cohesion_references(), cards, {});
  CHECK(outside[0].verdict == Verdict::fail);  // 176.2 to 223.8, above 156

  const auto across = check_results(crafted_loci("across", 120, 1), cohesion_references(), cards, {});
  CHECK(*across[0].low == Approx(120 - 47.54).epsilon(1e-3));  // 72.5 to 167.5: both edges crossed
  CHECK(across[0].verdict == Verdict::unresolved);
  REQUIRE(across[0].point_verdict);
  CHECK(*across[0].point_verdict == Verdict::pass);  // the value alone sits at the band's centre

  const auto above_edge = check_results(crafted_loci("edge", 150, 0.5), cohesion_references(), cards, {});
  CHECK(above_edge[0].verdict == Verdict::unresolved);  // 126.2 to 173.8 straddles 156
  CHECK(*above_edge[0].point_verdict == Verdict::pass);
}

TEST_CASE("checker: a value without an uncertainty is compared as is, and says so", "[validation][checker]") {
  const auto cards = root / "materials" / "cards";
  const auto dir = std::filesystem::temp_directory_path() / "pendular-crafted-loci-two";
  std::filesystem::remove_all(dir);
  crafted_case(dir, "yield-loci", 200, 0.01, 100 + 100);  // c = 100 through two stresses: no standard error
  crafted_case(dir, "yield-loci", 400, 0.01, 200 + 100);
  const auto two = check_results(dir, cohesion_references(), cards, {});
  CHECK(two[0].verdict == Verdict::pass);
  CHECK_FALSE(two[0].low);
  CHECK_FALSE(two[0].point_verdict);
  CHECK(two[0].uncertainty.find("compared as is") != std::string::npos);
  // The capillary law measures no packing.
  const auto kappa = check_results(crafted_results("good", {0.39, 0.41}), references(), cards, {});
  CHECK_FALSE(kappa[0].one_packing);
  CHECK(kappa[0].uncertainty.find("compared as is") != std::string::npos);
}

TEST_CASE("checker: a conflict needs arithmetic on numbers of one state; numbers of two states are refused",
          "[validation][checker]") {
  const auto cards = root / "materials" / "cards";
  const auto results = crafted_loci("conflict", 120, 0.5);
  // The arithmetic the Fig. 12 checks were once declared conflicting on: z = 8 is the initial wet
  // coordination (Fig. 16's caption), the 15 % are during shear; the isostatic 6 holds in every state.
  const std::string mixed = R"(    conflict:
      arithmetic: 0.85 x 8 = 6.8 contacts per grain, above 6
      numbers:
        - {value: 8, what: z at w = 0.01, state: initial}
        - {value: 0.15, what: largest gap-bond fraction, state: during shear}
        - {value: 6, what: contacts of an isostatic packing, state: every state}
)";
  // One c_m check against 120 Pa +- 30 %, with the conflict block given, written to a file of its own.
  const auto with_conflict = [](const std::string& name, const std::string& conflict) {
    const auto path = std::filesystem::temp_directory_path() / ("pendular-crafted-conflict-" + name + ".yaml");
    std::ofstream(path) << R"(references:
  - id: c_m
    quantity: c
    source: test
    why: test
    measure: yield-loci.c_m
    compare: relative
    value: 120
    tolerance: 0.3
    ci: false
    ci_why: test
)" << conflict;
    return path;
  };
  CHECK_THROWS_AS(check_results(results, with_conflict("mixed", mixed), cards, {}), config::ConfigError);
  // The same numbers all of one state make a conflict: counted apart, with what the band alone gives.
  std::string same = mixed;
  same.replace(same.find("state: initial"), std::string("state: initial").size(), "state: during shear");
  const auto judged = check_results(results, with_conflict("same", same), cards, {});
  CHECK(judged[0].verdict == Verdict::conflict);
  REQUIRE(judged[0].band_verdict);
  CHECK(*judged[0].band_verdict == Verdict::pass);
  CHECK(judged[0].conflict.find("z at w = 0.01 = 8 (during shear)") != std::string::npos);
  // A conflict as bare words (no numbers with their states) is refused.
  const auto bare_path = std::filesystem::temp_directory_path() / "pendular-crafted-conflict-bare.yaml";
  std::ofstream(bare_path) << R"(references:
  - {id: c_m, quantity: c, source: test, why: test, measure: yield-loci.c_m, compare: relative, value: 120, tolerance: 0.3, ci: false, ci_why: test, conflict: "the paper contradicts itself"}
)";
  CHECK_THROWS_AS(check_results(results, bare_path, cards, {}), config::ConfigError);
}

TEST_CASE("the repository's Fig. 12 checks judge again, at Fig. 12's water content", "[validation][checker]") {
  // w = 0.01 at three stresses, z^- 0.8, 1.0, 1.2 and gap fractions up to 0.12: both pass; a wetter run
  // with 40 % gap bonds is another water content and moves neither (it moves their previous readings).
  const auto dir = std::filesystem::temp_directory_path() / "pendular-crafted-fig12";
  std::filesystem::remove_all(dir);
  crafted_case(dir, "yield-loci", 200, 0.01, 200, 0.8, 0.08);
  crafted_case(dir, "yield-loci", 400, 0.01, 300, 1.0, 0.10);
  crafted_case(dir, "yield-loci", 600, 0.01, 400, 1.2, 0.12);
  crafted_case(dir, "yield-loci", 400, 0.049, 330, 3.4, 0.40);
  const auto checks = check_results(dir, root / "validation" / "references.yaml", root / "materials" / "cards",
                                    load_analysis_manifests(root / "experiments"));
  int seen = 0;
  for (const auto& c : checks) {
    if (c.id != "fig12.gap_fraction" && c.id != "fig12.z_gap") continue;
    CAPTURE(c.id, c.detail);
    ++seen;
    CHECK(c.conflict.empty());
    CHECK(c.verdict == Verdict::pass);
    CHECK(c.measured == Approx(c.id == "fig12.z_gap" ? 1.0 : 0.12));
    REQUIRE(c.previous_verdict);
    CHECK(*c.previous_verdict == Verdict::fail);  // over every water content: 0.40 and (0.8 + 1 + 1.2 + 3.4) / 4 = 1.6
  }
  CHECK(seen == 2);
  // A z^- of 2.6 at one stress of w = 0.01 fails: the check can fail again.
  std::filesystem::remove(dir / "yield-loci" / "sigma-400Pa_w-0.010000.h5");
  crafted_case(dir, "yield-loci", 400, 0.01, 300, 2.6, 0.10);
  for (const auto& c : check_results(dir, root / "validation" / "references.yaml", root / "materials" / "cards",
                                     load_analysis_manifests(root / "experiments")))
    if (c.id == "fig12.z_gap") CHECK(c.verdict == Verdict::fail);  // (0.8 + 2.6 + 1.2) / 3 = 1.53
}

TEST_CASE("validate's exit status: a failure always, unresolved and not run only in the CI stage",
          "[validation][checker]") {
  const auto of = [](std::initializer_list<Verdict> verdicts) {
    std::vector<CheckResult> checks;
    for (const Verdict v : verdicts) checks.emplace_back().verdict = v;
    return checks;
  };
  CHECK(verdicts_exit_status(of({Verdict::pass, Verdict::pass}), true, 1).code == 0);
  CHECK(verdicts_exit_status(of({Verdict::pass, Verdict::pass}), true, 1).why.empty());
  CHECK(verdicts_exit_status(of({Verdict::pass, Verdict::fail}), false, 1).code == 1);
  CHECK(verdicts_exit_status(of({Verdict::pass, Verdict::unresolved, Verdict::not_run, Verdict::conflict}), false, 1)
            .code == 0);
  CHECK(verdicts_exit_status(of({Verdict::pass, Verdict::unresolved}), true, 1).code == 1);
  CHECK(verdicts_exit_status(of({Verdict::pass, Verdict::not_run}), true, 1).code == 1);
}

TEST_CASE("validate's exit status: nothing judged, or no result file to judge, is no pass (issue 42)",
          "[validation][checker]") {
  // --ci where references.yaml marks no check ci: nothing is judged, and the message says so.
  const ExitStatus none = verdicts_exit_status({}, true, 3);
  CHECK(none.code == 1);
  CHECK(none.why.find("no check is marked for the CI stage") != std::string::npos);
  CHECK(verdicts_exit_status({}, false, 3).code == 1);
  // A directory with no results: the card check passes, every other is not run; outside the CI
  // stage that was exit 0.
  std::vector<CheckResult> checks(3);
  checks[0].verdict = Verdict::pass;
  const ExitStatus nothing = verdicts_exit_status(checks, false, 0);
  CHECK(nothing.code == 1);
  CHECK(nothing.why.find("holds no result file") != std::string::npos);
  CHECK(verdicts_exit_status(checks, false, 1).code == 0);  // results no check reads: not run, as before
}

TEST_CASE("validate counts the result files of a results directory: not the samples, links or other files",
          "[validation][checker]") {
  const auto dir = std::filesystem::temp_directory_path() / "pendular-validate-count";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "samples");
  std::filesystem::create_directories(dir / "tiny-shear");
  CHECK(count_result_files(dir) == 0);
  std::ofstream(dir / "samples" / "sample-1.h5") << "x";
  std::ofstream(dir / "tiny-shear" / "notes.txt") << "x";
  std::ofstream(dir / "top.h5") << "x";
  std::filesystem::create_symlink(dir / "samples" / "sample-1.h5", dir / "tiny-shear" / "linked.h5");
  CHECK(count_result_files(dir) == 0);
  std::ofstream(dir / "tiny-shear" / "sigma-300Pa_w-0.01.h5") << "x";
  CHECK(count_result_files(dir) == 1);
  CHECK(count_result_files(dir / "no-such") == 0);
  std::filesystem::remove_all(dir);
}

namespace {
// A stress-strain case file whose series is the given tau over the given shear distance (<d> = 1 mm).
void crafted_series_case(const std::filesystem::path& dir, double water, const std::vector<double>& distance,
                         const std::vector<double>& tau) {
  std::filesystem::create_directories(dir / "stress-strain");
  const std::string id = "sigma-300Pa_w-" + std::to_string(water);
  store::File file = store::File::create(dir / "stress-strain" / (id + ".h5"));
  file.attribute("experiment", std::string("stress-strain"));
  file.attribute("case", id);
  file.attribute("confining_stress_Pa", 300.0);
  file.attribute("water_content", water);
  file.attribute("redistribution_method", 1.0);
  file.attribute("bond_removal_fraction", 0.0);
  file.attribute("mean_diameter_m", 1e-3);
  file.attribute("sample_solid_fraction", 0.6);
  for (const char* cost : {"wall_time_s", "grains", "steps", "threads"}) file.attribute(cost, 1.0);
  store::SeriesColumns series;
  for (std::size_t k = 0; k < distance.size(); ++k) {
    for (const auto& column : store::SeriesColumns::columns())
      for (std::size_t j = 0; j < column.width; ++j) (series.*column.values).push_back(0.0);
    series.shear_distance.back() = distance[k], series.tau.back() = tau[k], series.sigma.back() = 300.0;
  }
  series.write(file.create_group(store::series_group));
  file.close();
}

const CheckResult& check_named(const std::vector<CheckResult>& checks, const std::string& id) {
  for (const auto& c : checks)
    if (c.id == id) return c;
  throw std::runtime_error("no check " + id);
}
}  // namespace

TEST_CASE("the repository's fig9.no_wet_peak: a noisy flat wet record has no peak, its record maximum saw one",
          "[validation][checker]") {
  // tau = 100 Pa with uniform noise of 40 Pa sd (a fixed LCG) at 2,500 records over 5 mm: the largest record lies
  // near 100 + 40 sqrt(3) = 169 Pa, 1.69 tau_m (the previous reading fails), while the largest of the 49 block
  // means of 0.1 <d> (50 records, 40 / sqrt(50) = 5.7 Pa of noise each) lies some 2.3 x 5.7 = 13 Pa above 100,
  // and its interval (about 2 x 5.7 Pa more) below 1.35: a pass.
  const auto dir = std::filesystem::temp_directory_path() / "pendular-crafted-flat-peak";
  std::filesystem::remove_all(dir);
  std::vector<double> d, tau;
  std::uint64_t state = 37;
  for (int k = 0; k < 2500; ++k) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(state >> 11) * 0x1.0p-53;  // [0, 1)
    d.push_back(5e-3 * k / 2500);
    tau.push_back(100 + 40 * std::sqrt(12.0) * (u - 0.5));
  }
  crafted_series_case(dir, 0.01, d, tau);
  const auto checks = check_results(dir, root / "validation" / "references.yaml", root / "materials" / "cards",
                                    load_analysis_manifests(root / "experiments"));
  const CheckResult& peak = check_named(checks, "fig9.no_wet_peak");
  CAPTURE(peak.detail, peak.uncertainty);
  CHECK(peak.measured < 1.2);
  REQUIRE(peak.high);
  CHECK(*peak.high < 1.35);
  CHECK(peak.verdict == Verdict::pass);
  REQUIRE(peak.previous_verdict);
  CHECK(peak.previous_measured > 1.6);
  CHECK(*peak.previous_verdict == Verdict::fail);
}

TEST_CASE("the repository's fig10.c_m is the plateau, not the largest intercept, and w_m is read against it",
          "[validation][checker]") {
  // Three stresses at each of four water contents, the same residuals (e, -2e, e) with e = 0.5, so every
  // intercept has the same error and the plateau's weights are equal: c = 60, 118, 122, 120 Pa. From the
  // wettest: 120, 122, 118 reach 0.9 x the wetter mean, 60 does not: c_m = (118 + 122 + 120) / 3 = 120 Pa,
  // where the largest intercept is 122 (the previous reading). Each c's error sqrt(14) x 0.5 = 1.87 Pa at 1 dof.
  const auto dir = std::filesystem::temp_directory_path() / "pendular-crafted-loci-plateau";
  std::filesystem::remove_all(dir);
  const double residual[] = {0.5, -1.0, 0.5};
  const std::pair<double, double> points[] = {{2e-4, 60}, {1e-3, 118}, {1e-2, 122}, {2e-2, 120}};
  for (const auto& [w, c] : points)
    for (int k = 0; k < 3; ++k) {
      const double stress = 200.0 + 200.0 * k;
      crafted_case(dir, "yield-loci", stress, w, 0.5 * stress + c + residual[k]);
    }
  const auto checks = check_results(dir, root / "validation" / "references.yaml", root / "materials" / "cards",
                                    load_analysis_manifests(root / "experiments"));
  const CheckResult& c_m = check_named(checks, "fig10.c_m");
  CAPTURE(c_m.detail, c_m.uncertainty);
  CHECK(c_m.measured == Approx(120));
  CHECK(c_m.previous_measured == Approx(122));
  // The mean of three: error 1.87 / sqrt(3) = 1.08 Pa at 3 dof (three fits of 1 dof, equal parts): t = 3.18.
  REQUIRE(c_m.low);
  CHECK(*c_m.high - c_m.measured == Approx(3.182 * std::sqrt(14.0) * 0.5 / std::sqrt(3.0)).epsilon(1e-3));
  CHECK(c_m.verdict == Verdict::pass);
  const CheckResult& w_m = check_named(checks, "fig10.w_m");
  CAPTURE(w_m.detail, w_m.uncertainty);
  CHECK(w_m.measured == Approx(1e-3));  // 118 >= 108; 60 clearly below
  REQUIRE(w_m.previous_verdict);
}
