// Kind analysis (Figs. 11-14, Table II): nothing to run; the report and validate read the runs the
// manifest names.
#include <fmt/core.h>

#include "experiments/kinds/kinds.hpp"
#include "experiments/run_context.hpp"

namespace pendular {

RunSummary run_analysis_experiment(const Manifest& manifest, const RunOptions& options) {
  if (run::WorkPool(options).mine(0))
    fmt::print(stderr, "{}: an analysis of {}'s runs ({}), drawn and checked by the report\n", manifest.experiment,
               manifest.analysis.of, manifest.paper);
  return RunSummary{};
}

}  // namespace pendular
