#include "config/card.hpp"

#include <cmath>

#include "config/config.hpp"

namespace pendular {

using config::Quantity;
using config::Section;

double polydispersity_factor(const SizeDistribution& sizes) {
  return sizes.number_moment(0.5) * sizes.number_moment(1.0) * sizes.number_moment(1.5) / sizes.number_moment(3.0);
}

namespace {

// Grain diameters a card may give: far wider than any wet granular test (the paper's grains are
// 0.1 to 2 mm), and narrow enough that d^3 and the number fractions (f / d^3) stay well inside a
// double (a diameter of 1e-120 m made them overflow and read as "fractions sum to zero").
constexpr double smallest_grain = 1e-6, largest_grain = 0.1;  // m
const char* const grain_range = "must lie between 1 um and 10 cm";

SizeDistribution read_sizes(Section& section) {
  SizeDistribution sizes;
  const std::string basis = section.choice("basis", {"volume", "number"});
  sizes.basis = basis == "volume" ? FractionBasis::volume : FractionBasis::number;
  if (section.has("classes")) {
    for (Section entry : section.sections("classes")) {
      const double diameter = entry.number("diameter", Quantity::length);
      const double fraction = entry.number("fraction");
      entry.require(diameter >= smallest_grain && diameter <= largest_grain, "diameter", grain_range);
      entry.require(fraction >= 0.0 && fraction <= 1.0, "fraction", "must lie in [0, 1]");
      entry.finish();
      sizes.classes.push_back({diameter, fraction});
    }
  } else {
    // A continuous law over a range, discretized into equal-width classes at their midpoints.
    Section law = section.section("uniform");
    const double lo = law.number("min", Quantity::length), hi = law.number("max", Quantity::length);
    const long count = law.integer_or("classes", 64);
    law.require(lo >= smallest_grain && lo <= largest_grain, "min", grain_range);
    law.require(hi > lo && hi <= largest_grain, "max", "must exceed min and be at most 10 cm");
    law.require(count >= 1 && count <= 10000, "classes", "must lie in 1 .. 10000");
    law.finish();
    for (long k = 0; k < count; ++k)
      sizes.classes.push_back({lo + (hi - lo) * (static_cast<double>(k) + 0.5) / static_cast<double>(count), 1.0});
  }
  double total = 0.0;
  for (const auto& c : sizes.classes) total += c.fraction;
  if (!(std::abs(total - 1.0) < 1e-6) && section.has("classes"))
    section.fail("classes", "fractions must add up to 1, they add up to " + std::to_string(total));
  return sizes;
}

std::optional<double> maybe(Section& s, const std::string& key, Quantity q = Quantity::dimensionless) {
  if (!s.has(key)) return std::nullopt;
  return s.number(key, q);
}

}  // namespace

namespace {
MaterialCard parse_material_card(const std::string& text, const std::string& file) {
  Section root = Section::load_string(text, file);
  MaterialCard card;
  card.file = file;
  card.text = text;
  card.name = root.text("name");
  card.description = root.text_or("description", "");

  Section grains = root.section("grains");
  card.grain_density = grains.number("density", Quantity::density);
  grains.require(card.grain_density > 0.0, "density", "must be positive");
  card.grain_friction = grains.number("friction");
  grains.require(card.grain_friction >= 0.0 && card.grain_friction <= 10.0, "friction", "must lie in [0, 10]");
  Section sizes = grains.section("size_distribution");
  card.sizes = read_sizes(sizes);
  card.reconstructed_sizes = sizes.flag_or("reconstructed", false);
  card.sizes_note = sizes.text_or("note", "");
  sizes.finish();
  grains.finish();

  Section liquid = root.section("liquid");
  card.liquid.surface_tension = liquid.number("surface_tension", Quantity::surface_tension);
  liquid.require(card.liquid.surface_tension > 0.0, "surface_tension", "must be positive");
  card.liquid.contact_angle = liquid.number("contact_angle", Quantity::angle);
  liquid.require(card.liquid.contact_angle >= 0.0 && card.liquid.contact_angle < std::acos(0.0), "contact_angle",
                 "must lie in [0, 90 deg) (a bare number is in radians)");
  card.liquid.density = liquid.number("density", Quantity::density);
  liquid.require(card.liquid.density > 0.0, "density", "must be positive");
  liquid.finish();

  if (auto paper = root.optional_section("paper")) {
    card.paper.source = paper->text("source");
    card.paper.mean_diameter = maybe(*paper, "mean_diameter", Quantity::length);
    card.paper.polydispersity = maybe(*paper, "s");
    card.paper.coordination = maybe(*paper, "z");
    card.paper.solid_fraction = maybe(*paper, "phi");
    card.paper.friction = maybe(*paper, "mu");
    card.paper.friction_angle = maybe(*paper, "friction_angle", Quantity::angle);
    card.paper.saturated_cohesion = maybe(*paper, "c_m", Quantity::stress);
    card.paper.saturation_water_content = maybe(*paper, "w_m");
    card.paper.theoretical_cohesion = maybe(*paper, "c_th", Quantity::stress);
    paper->finish();
  }
  root.finish();
  return card;
}
}  // namespace

MaterialCard load_material_card(const std::filesystem::path& file) {
  return parse_material_card(config::read_input(file), file.string());
}

MaterialCard load_material_card_text(const std::string& text, const std::string& name) {
  return parse_material_card(text, name);
}

}  // namespace pendular
