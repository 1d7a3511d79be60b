#pragma once
// The paper's model of the saturated Coulomb cohesion (section "A microscopic analysis", Table II).
#include <string>

#include "config/card.hpp"

namespace pendular {

// Eq. cth: c_th = (3 / 4 pi) mu s kappa phi z / <d>.
double theoretical_cohesion(double friction, double polydispersity, double kappa, double solid_fraction,
                            double coordination, double mean_diameter);

// kappa = f_0 / sqrt(R1 R2) = pi gamma_s (e^B + C) of Eq. cohesion-law at a representative V* = 1e-2
// (it varies by -1.6 % to +3.2 % over V* = 1e-1 .. 1e-4; the paper rounds it to 0.4 N/m).
double kappa_of(const LiquidProperties& liquid, double reduced_volume = 1e-2);

// One column of Table II computed from a card: its distribution's moments, the paper's z, phi, mu.
struct CohesionModelRow {
  std::string material;
  double d_mean_number = 0, d_mean_volume = 0;  // m
  double s = 0;
  double z = 0, phi = 0, mu = 0, kappa = 0;
  std::string mean_used;   // "number" or "volume": the mean matching the paper's listed <d>
  double c_th = 0;         // Pa, with that mean
  double c_th_number = 0;  // Pa, with the number mean
  double c_th_volume = 0;  // Pa, with the volume-weighted mean
  double paper_s = 0, paper_c_th = 0, paper_c_m = 0;
};

CohesionModelRow cohesion_model_row(const MaterialCard& card);

}  // namespace pendular
