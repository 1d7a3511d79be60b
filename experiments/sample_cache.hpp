#pragma once
// The sample cache: one prepared sample per water content, kept in DIR/samples/ under the digest of
// the inputs that shape it and reused by every case (and every later run) with the same inputs;
// prepared, checkpointed and resumed otherwise. Every sample of a manifest deposits the same dry bed,
// so the first that deposits shares its bed with the others.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "experiments/run_context.hpp"

namespace pendular::run {

struct SampleSet {
  std::vector<double> waters;
  std::vector<std::optional<PreparedSample>> samples;  // one per water content; empty when not here
  std::vector<std::string> failures;                   // why a sample could not be prepared
  std::size_t index_of(double water_content) const;
};

// Prepares or reuses the sample of each water content over the pool (this rank's share). With
// several ranks every rank then waits for all and loads from the store the samples that
// `needed_here(k)` says its own work needs.
SampleSet prepare_samples(RunContext& context, std::vector<double> water_contents,
                          const std::function<bool(std::size_t)>& needed_here);

// The samples of the manifest's water contents that this rank's share of `cases` shears (and the
// tally's case count).
SampleSet prepare_samples_for_cases(RunContext& context, const std::vector<ShearCase>& cases);

// Whether a case of this rank's share shears the sample of `water_content`.
bool any_case_needs(const RunContext& context, const std::vector<ShearCase>& cases, double water_content);

// For a kind that works on one sample (the first): the summary when this rank's sample failed.
std::optional<RunSummary> failed_sample(RunContext& context, const SampleSet& samples, bool runs_here);

}  // namespace pendular::run
