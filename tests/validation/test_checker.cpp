#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>

#include "experiments/store/hdf5_file.hpp"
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
    if (c.measure == "theory.c_th") CHECK(c.verdict == Verdict::pass);
    else CHECK(c.verdict == Verdict::not_run);
  }
}

TEST_CASE("every manifest's checks exist, and every reference value is claimed by a manifest", "[validation][checker]") {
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
