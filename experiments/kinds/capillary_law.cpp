// Kind capillary-law (Fig. 8): the capillary force law's curves f_c(gap) for each bridge volume.
#include <cmath>

#include <fmt/core.h>

#include "engine/capillary_law.hpp"
#include "experiments/kinds/kinds.hpp"
#include "experiments/run_context.hpp"

namespace pendular {

// Fig. 8: f_c(gap) for each bridge volume, with rupture distance, f_0 and kappa = f_0 / sqrt(R1 R2).
namespace {
RunSummary write_capillary_curves(const Manifest& m, const RunOptions& options) {
  const auto start = run::Clock::now();
  const CapillaryCurves& c = m.capillary;
  std::vector<double> gaps, forces, ruptures, f0, kappa;
  for (std::size_t k = 0; k < c.gap_count; ++k)
    gaps.push_back(c.gap_from +
                   (c.gap_to - c.gap_from) * static_cast<double>(k) / static_cast<double>(c.gap_count - 1));
  for (const double volume : c.volumes) {
    const CapillaryBridge bridge = make_capillary_bridge(c.radius_1, c.radius_2, volume, m.material.liquid);
    for (const double gap : gaps) forces.push_back(bridge.force(gap));
    ruptures.push_back(bridge.rupture_gap);
    f0.push_back(-bridge.contact_force);
    kappa.push_back(-bridge.contact_force / std::sqrt(c.radius_1 * c.radius_2));
  }
  const auto target = options.out / m.experiment / "curves.h5";
  run::write_atomically(target, [&](store::File& file) {
    run::write_provenance(file, m, 1);
    file.attribute("radius_1_m", c.radius_1);
    file.attribute("radius_2_m", c.radius_2);
    file.write("gap", gaps, 1, "m");
    file.write("volume", c.volumes, 1, "m^3");
    file.write("force", forces, gaps.size(), "N (rows: volumes, columns: gaps; negative = attractive)");
    file.write("rupture_gap", ruptures, 1, "m");
    file.write("f0", f0, 1, "N");
    file.write("kappa", kappa, 1, "N/m");
  });
  fmt::print(stderr, "{}: {} curves of {} gaps -> {}\n", m.experiment, c.volumes.size(), gaps.size(), target.string());
  RunSummary summary;
  summary.cases = summary.ran = 1;
  summary.wall_seconds = run::seconds_since(start);
  return summary;
}

}  // namespace

RunSummary run_capillary_law_experiment(const Manifest& m, const RunOptions& options) {
  return run::WorkPool(options).mine(0) ? write_capillary_curves(m, options) : RunSummary{};
}

}  // namespace pendular
