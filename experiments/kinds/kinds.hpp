#pragma once
// The experiment kinds: one file each in experiments/kinds/, one row each in the registry
// (kinds.cpp) from the manifest's `kind:` to the function that runs it.
#include <span>

#include "experiments/orchestrator.hpp"

namespace pendular {

using ExperimentRunner = RunSummary (*)(const Manifest&, const RunOptions&);
struct ExperimentKind {
  ManifestKind kind;
  ExperimentRunner run;
};
std::span<const ExperimentKind> experiment_kinds();

RunSummary run_shear_experiment(const Manifest& manifest, const RunOptions& options);
RunSummary run_capillary_law_experiment(const Manifest& manifest, const RunOptions& options);
RunSummary run_bond_attribution_experiment(const Manifest& manifest, const RunOptions& options);
RunSummary run_analysis_experiment(const Manifest& manifest, const RunOptions& options);
RunSummary run_stability_experiment(const Manifest& manifest, const RunOptions& options);
RunSummary run_speed_accuracy_experiment(const Manifest& manifest, const RunOptions& options);

}  // namespace pendular
