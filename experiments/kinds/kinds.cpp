#include "experiments/kinds/kinds.hpp"

#include <array>

namespace pendular {

std::span<const ExperimentKind> experiment_kinds() {
  static constexpr std::array<ExperimentKind, 6> registry{{
      {ManifestKind::shear, run_shear_experiment},
      {ManifestKind::capillary_law, run_capillary_law_experiment},
      {ManifestKind::bond_attribution, run_bond_attribution_experiment},
      {ManifestKind::analysis, run_analysis_experiment},
      {ManifestKind::stability, run_stability_experiment},
      {ManifestKind::speed_accuracy, run_speed_accuracy_experiment},
  }};
  return registry;
}

}  // namespace pendular
