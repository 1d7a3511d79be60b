// Kind capillary-law (Fig. 8): the capillary force law's curves f_c(gap) for each bridge volume.
#include <cmath>

#include <fmt/core.h>

#include "engine/capillary_law.hpp"
#include "experiments/kinds/kinds.hpp"
#include "experiments/run_context.hpp"
#include "store/experiment_layouts.hpp"

namespace pendular {

// Fig. 8: f_c(gap) for each bridge volume, with rupture distance, f_0 and kappa = f_0 / sqrt(R1 R2).
namespace {
RunSummary write_capillary_curves(const Manifest& m, const RunOptions& options) {
  const auto start = run::Clock::now();
  const CapillaryCurves& c = m.capillary;
  store::CapillaryCurveTable table;
  table.radius_1 = c.radius_1;
  table.radius_2 = c.radius_2;
  table.volume = c.volumes;
  for (std::size_t k = 0; k < c.gap_count; ++k)
    table.gap.push_back(c.gap_from +
                        (c.gap_to - c.gap_from) * static_cast<double>(k) / static_cast<double>(c.gap_count - 1));
  for (const double volume : c.volumes) {
    const CapillaryBridge bridge = make_capillary_bridge(c.radius_1, c.radius_2, volume, m.material.liquid);
    for (const double gap : table.gap) table.force.push_back(bridge.force(gap));
    table.rupture_gap.push_back(bridge.rupture_gap);
    table.f0.push_back(-bridge.contact_force);
    table.kappa.push_back(-bridge.contact_force / std::sqrt(c.radius_1 * c.radius_2));
  }
  const auto target = options.out / m.experiment / store::CapillaryCurveTable::file;
  run::write_atomically(target, [&](store::File& file) {
    run::write_provenance(file, m, 1);
    table.write(file);
  });
  fmt::print(stderr, "{}: {} curves of {} gaps -> {}\n", m.experiment, c.volumes.size(), table.gap.size(),
             target.string());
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
