#pragma once
// The report's "How good is the capillary law": the closed form's error map against the Young-Laplace
// bridge over the capillary-reference manifest's grid (kept beside the report and reused while the grid
// is the same), and the region the yield-loci runs' bonds visit (docs/capillary-reference.md).
#include <filesystem>
#include <vector>

#include "config/manifest.hpp"
#include "validation/results_analysis.hpp"
#include "validation/young_laplace.hpp"

namespace pendular {

struct CapillaryMap {
  std::vector<young_laplace::ErrorMapPoint> points;
  bool reused = false;  // read back from the stored map of the same grid
  double seconds = 0;   // wall time of the computation (0 when reused)
};
// Computes the map, or reads it back from `dir`/capillary-maps/ when that grid was computed there
// before; writes it as `dir`/capillary_error_map.csv (with its grid in capillary_error_map.key).
CapillaryMap capillary_error_map(const AnalysisSpec& grid, const std::filesystem::path& dir, int threads);

// The bonds of the last snapshot of every case of an experiment: radius ratio R2 / R1 >= 1, volume
// V / R2^3, and (bonds apart only) the gap as a fraction of the law's rupture distance at the case's
// contact angle; 5th and 95th percentiles of each.
struct VisitedBonds {
  std::size_t cases = 0, bonds = 0, apart = 0;
  double ratio_low = 0, ratio_high = 0, volume_low = 0, volume_high = 0, gap_low = 0, gap_high = 0;
};
VisitedBonds visited_bonds(const ExperimentAnalysis& experiment);

}  // namespace pendular
