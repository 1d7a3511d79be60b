#pragma once
// The case runner: one shear case from its sample to its stored file. A stored case made from the
// same inputs is kept; a checkpoint of the same inputs is resumed (with --resume) bit for bit; the
// case's series and snapshots go to DIR/<experiment>/<case>.h5 (store/case_layout.hpp).
#include <vector>

#include "experiments/run_context.hpp"
#include "experiments/sample_cache.hpp"
#include "store/hdf5_file.hpp"

namespace pendular::run {

// Runs cases[k] (its index names it in the progress lines) from its water content's sample; a
// failure or interruption is told on the board and counted in the context's tally.
void run_shear_case(RunContext& context, const std::vector<ShearCase>& cases, std::size_t k, const SampleSet& samples);

// Whether a stored case (or checkpoint) was made from these very inputs: what of the resolved
// manifest shapes a case, the material card's text, and its own stress and water content. Only such a
// case is kept (or resumed, or counted by `plan` at its recorded cost).
bool made_from_same_inputs(const store::File& h5, const Manifest& manifest, const ShearCase& c);

}  // namespace pendular::run
