#include "validation/cohesion_model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pendular {

double theoretical_cohesion(double friction, double polydispersity, double kappa, double solid_fraction,
                            double coordination, double mean_diameter) {
  return 3.0 / (4.0 * std::numbers::pi) * friction * polydispersity * kappa * solid_fraction * coordination /
         mean_diameter;  // Eq. cth
}

double kappa_of(const LiquidProperties& liquid, double reduced_volume) {
  // f_0 for R1 = R2 = 1 m: the law depends on V* and theta only, so this is kappa itself.
  return -capillary_force(0.0, 1.0, 1.0, reduced_volume, liquid);
}

CohesionModelRow cohesion_model_row(const MaterialCard& card) {
  const PaperReference& paper = card.paper;
  if (!paper.coordination || !paper.solid_fraction || !paper.friction)
    throw std::invalid_argument(card.file + ": the paper section needs z, phi and mu for the cohesion model");
  CohesionModelRow row;
  row.material = card.name;
  row.d_mean_number = card.sizes.number_mean_diameter();
  row.d_mean_volume = card.sizes.volume_mean_diameter();
  row.s = polydispersity_factor(card.sizes);
  row.z = *paper.coordination;
  row.phi = *paper.solid_fraction;
  row.mu = *paper.friction;
  row.kappa = kappa_of(card.liquid);
  row.c_th_number = theoretical_cohesion(row.mu, row.s, row.kappa, row.phi, row.z, row.d_mean_number);
  row.c_th_volume = theoretical_cohesion(row.mu, row.s, row.kappa, row.phi, row.z, row.d_mean_volume);
  // Table II lists a number mean for the experiments and the volume-weighted mean for the simulation
  // mix (docs/experiments.md, Table II): use whichever of ours matches the listed <d>.
  const double listed = paper.mean_diameter.value_or(row.d_mean_number);
  const bool volume = std::abs(row.d_mean_volume - listed) < std::abs(row.d_mean_number - listed);
  row.mean_used = volume ? "volume" : "number";
  row.c_th = volume ? row.c_th_volume : row.c_th_number;
  row.paper_s = paper.polydispersity.value_or(NAN);
  row.paper_c_th = paper.theoretical_cohesion.value_or(NAN);
  row.paper_c_m = paper.saturated_cohesion.value_or(NAN);
  return row;
}

}  // namespace pendular
