#include "experiments/orchestrator.hpp"

#include <stdexcept>

#include "experiments/kinds/kinds.hpp"

namespace pendular {

RunSummary run_manifest(const Manifest& manifest, const RunOptions& options) {
  if (options.ranks > 1 && !options.barrier) throw std::invalid_argument("run_manifest: several ranks need a barrier");
  for (const ExperimentKind& kind : experiment_kinds())
    if (kind.kind == manifest.kind) return kind.run(manifest, options);
  throw std::logic_error("run_manifest: no runner for this manifest's kind (experiments/kinds/kinds.cpp)");
}

}  // namespace pendular
