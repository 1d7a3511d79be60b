#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>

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
