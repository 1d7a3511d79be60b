#include <catch2/catch.hpp>

#include <set>

#include "experiments/kinds/kinds.hpp"

using namespace pendular;

TEST_CASE("every manifest kind has exactly one runner in the registry", "[kinds]") {
  // ManifestKind's values run from shear to speed_accuracy (config/manifest.hpp); a kind added after
  // it must move this bound, and then needs its row.
  const int last = static_cast<int>(ManifestKind::speed_accuracy);
  std::multiset<int> rows;
  for (const ExperimentKind& kind : experiment_kinds()) {
    rows.insert(static_cast<int>(kind.kind));
    CHECK(kind.run != nullptr);
  }
  for (int k = 0; k <= last; ++k) {
    INFO("ManifestKind " << k);
    CHECK(rows.count(k) == 1);
  }
  CHECK(rows.size() == static_cast<std::size_t>(last + 1));
}
