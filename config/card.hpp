#pragma once
// A material card: grains, liquid and the paper's reference values for one material.
#include <filesystem>
#include <optional>
#include <string>

#include "engine/capillary_law.hpp"
#include "engine/scenes/size_distribution.hpp"

namespace pendular {

// The paper's numbers for a material (Table II and the experiments' figures), with their source.
struct PaperReference {
  std::string source;
  std::optional<double> mean_diameter;             // <d> as Table II lists it, m
  std::optional<double> polydispersity;            // s
  std::optional<double> coordination;              // z
  std::optional<double> solid_fraction;            // phi
  std::optional<double> friction;                  // mu (internal)
  std::optional<double> friction_angle;            // rad
  std::optional<double> saturated_cohesion;        // c_m, Pa
  std::optional<double> saturation_water_content;  // w_m
  std::optional<double> theoretical_cohesion;      // c_th, Pa
};

struct MaterialCard {
  std::string file;
  std::string text;  // the card as read, once: what every result records and is compared with
  std::string name;
  std::string description;
  SizeDistribution sizes;
  bool reconstructed_sizes = false;  // the gradation is ours, built to reproduce the paper's moments
  std::string sizes_note;
  double grain_density = 0;   // kg/m^3
  double grain_friction = 0;  // mu between grains during shear
  LiquidProperties liquid;
  PaperReference paper;
};

// Loads and checks a card; throws config::ConfigError naming file, line and key.
MaterialCard load_material_card(const std::filesystem::path& file);
// The same from a card's text (as result files store it); `name` stands for the file in messages.
MaterialCard load_material_card_text(const std::string& text, const std::string& name);

// The polydispersity factor of Eq. sigma-th2: s = <d^1/2> <d> <d^3/2> / <d^3> over the number distribution.
double polydispersity_factor(const SizeDistribution& sizes);

}  // namespace pendular
