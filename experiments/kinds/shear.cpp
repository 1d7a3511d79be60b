// Kind shear (Figs. 9, 10, 17 and the method comparison): the manifest's cases, each a direct shear
// test of its water content's sample at its confining stress.
#include "experiments/case_runner.hpp"
#include "experiments/kinds/kinds.hpp"
#include "experiments/sample_cache.hpp"

namespace pendular {

RunSummary run_shear_experiment(const Manifest& manifest, const RunOptions& options) {
  run::RunContext context(manifest, options);
  const auto cases = expand_cases(manifest);
  const run::SampleSet samples = run::prepare_samples_for_cases(context, cases);
  if (const auto ended = context.ended_before_the_cases()) return *ended;
  context.pool.for_each(cases.size(), [&](std::size_t k) {
    if (context.stop_requested()) return;                                           // interrupted: start nothing new
    if (!context.pool.owns(case_file(manifest, cases[k], options.out), k)) return;  // another rank's case
    run::run_shear_case(context, cases, k, samples);
  });
  return context.summary();
}

}  // namespace pendular
