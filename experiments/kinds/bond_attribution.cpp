// Kind bond-attribution (Fig. 16): z(w) from the paper's attribution, every water content on one
// prepared dry sample.
#include <omp.h>

#include <fmt/core.h>

#include "experiments/kinds/kinds.hpp"
#include "experiments/run_context.hpp"
#include "experiments/sample_cache.hpp"
#include "store/experiment_layouts.hpp"

namespace pendular {

RunSummary run_bond_attribution_experiment(const Manifest& manifest, const RunOptions& options) {
  run::RunContext context(manifest, options);
  auto& board = context.board;
  const auto cases = expand_cases(manifest);
  context.tally([&](run::RunContext::Tally& t) { t.summary.cases = cases.size(); });
  // The attribution runs where its dry sample is made.
  const bool here = context.pool.owns(sample_file(manifest, 0.0, options.out), 0);
  const run::SampleSet samples = run::prepare_samples(
      context, {0.0}, [&](std::size_t) { return here || run::any_case_needs(context, cases, 0.0); });
  if (const auto ended = context.ended_before_the_cases()) return *ended;
  if (const auto failed = run::failed_sample(context, samples, here)) return *failed;
  if (!here) return context.summary();
  // The paper's attribution on the prepared (consolidated, dry) sample, for each water content.
  const PreparedSample& dry = *samples.samples[0];
  const double skin = manifest.preparation.skin_fraction * manifest.material.sizes.number_mean_diameter();
  const std::vector<AttributionReport> reports = attribute_on_dry_sample(
      dry.particles, manifest.preparation.material.grain_law, manifest.material.liquid, skin, manifest.water_contents);
  std::vector<double> z, bonds, lambda, rupture, passes;
  for (std::size_t k = 0; k < reports.size(); ++k) {
    const AttributionReport& report = reports[k];
    z.push_back(report.coordination);
    bonds.push_back(static_cast<double>(report.bonds));
    lambda.push_back(report.lambda);
    rupture.push_back(report.largest_rupture_gap);
    passes.push_back(static_cast<double>(report.passes));
    board.line(fmt::format("w = {:g}: z = {:.3f} ({} bonds, {} pass(es))", manifest.water_contents[k],
                           report.coordination, report.bonds, report.passes));
  }
  const auto target = options.out / manifest.experiment / store::AttributionTable::file;
  run::write_atomically(target, [&](store::File& file) {
    run::write_provenance(file, manifest, omp_get_max_threads());
    file.attribute("grains", static_cast<std::int64_t>(dry.particles.size()));
    file.attribute("sample_solid_fraction", dry.solid_fraction);
    file.attribute("sample_file", sample_file(manifest, 0.0, options.out).string());
    store::AttributionTable{manifest.water_contents, z, bonds, lambda, rupture, passes}.write(file);
  });
  board.line(fmt::format("{} water contents -> {}", manifest.water_contents.size(), target.string()));
  context.tally([](run::RunContext::Tally& t) { t.summary.cases = t.summary.ran = 1; });
  return context.summary();
}

}  // namespace pendular
