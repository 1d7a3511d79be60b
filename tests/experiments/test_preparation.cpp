// Sample preparation for every card (issue 38 item 1): the placement, and the bed after consolidation.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "config/manifest.hpp"
#include "engine/scenes/placement.hpp"
#include "engine/scenes/shear_cell.hpp"
#include "experiments/run_context.hpp"

using namespace pendular;

namespace {
const std::filesystem::path root(PENDULAR_SOURCE_DIR);

// The largest overlap among the grains (m, 0 when none touch), by all pairs.
double largest_overlap(const std::vector<Vec3>& centers, const std::vector<double>& radii) {
  double largest = 0.0;
  for (std::size_t i = 0; i < centers.size(); ++i)
    for (std::size_t j = i + 1; j < centers.size(); ++j)
      largest = std::max(largest, radii[i] + radii[j] - (centers[i] - centers[j]).norm());
  return largest;
}

// One card's test cell: tests/lab/tiny-shear.yaml with the card, the cell scaled to the card's grains,
// the stiffness and time step to the smallest grain's mass, and the target the cell's walls allow.
struct CardCell {
  const char* card;
  const char* geometry;
  const char* stiffness;
  const char* time_step;
  const char* target;
};

Manifest card_manifest(const CardCell& cell) {
  const auto file = std::filesystem::temp_directory_path() / (std::string("pendular-card-") + cell.card + ".yaml");
  std::ofstream(file) << "experiment: card-preparation\npaper: test\nmaterial: "
                      << (root / "materials/cards" / cell.card).string() << "\ngeometry: " << cell.geometry
                      << "\ncontact: {normal_stiffness: " << cell.stiffness
                      << ", restitution: 0.3, wall_friction: 0}\npreparation: {seed: 3, consolidation_stress: 300 Pa, "
                      << "target_solid_fraction: " << cell.target << ", time_step: " << cell.time_step
                      << "}\nshear: {velocity: 50 mm/s, distance: 1.5 mm, time_step: " << cell.time_step
                      << ", redistribution: 1}\nrecord: {interval: 0.05 mm}\n"
                      << "sweep: {confining_stress: [300 Pa], water_content: [0]}\nprofiles: {quick: {}}\n";
  return load_manifest(file, "quick");
}

// tests/lab/tiny-shear.yaml with `keys` added to its preparation, and its card by its absolute path.
Manifest tiny_with(const std::string& keys, const std::string& name) {
  std::ifstream in(root / "tests/lab/tiny-shear.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string end = "max_consolidation_time: 50 ms}";
  REQUIRE(text.find(end) != std::string::npos);
  text.replace(text.find(end), end.size(), "max_consolidation_time: 50 ms" + keys + "}");
  const std::string card = "../../materials/cards/simulation-mix.yaml";
  REQUIRE(text.find(card) != std::string::npos);
  text.replace(text.find(card), card.size(), (root / "materials/cards/simulation-mix.yaml").string());
  const auto file = std::filesystem::temp_directory_path() / ("pendular-tiny-" + name + ".yaml");
  std::ofstream(file) << text;
  return load_manifest(file, "quick");
}

const char* const tiny_cell =
    "{diameter: 14 mm, lower_height: 5 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}";
}  // namespace

TEST_CASE("the lattice places grains of any sizes without overlap, inside the cylinder, from the floor up",
          "[placement]") {
  std::vector<double> radii;
  for (int k = 0; k < 700; ++k) radii.push_back(k % 7 == 0 ? 0.5e-3 : 0.05e-3 + 0.01e-3 * (k % 5));
  PlacementRegion region;
  region.cylinder_radius = 3e-3;
  region.box = {Vec3(-3e-3, -3e-3, 0.0), Vec3(3e-3, 3e-3, 0.0)};  // the top is no bound for the lattice
  const auto centers = place_on_lattice(radii, region, 11);
  REQUIRE(centers.size() == radii.size());
  CHECK(largest_overlap(centers, radii) <= 0.0);
  for (std::size_t i = 0; i < centers.size(); ++i) {
    CHECK(centers[i].head<2>().norm() + radii[i] <= region.cylinder_radius);
    CHECK(centers[i].z() - radii[i] >= 0.0);
  }
  CHECK(place_on_lattice(radii, region, 11) == centers);  // a seed gives one placement
  CHECK(place_on_lattice(radii, region, 12) != centers);
  // Full layers from the floor up: the 700 grains stand in ceil(700 / sites) layers of 1.25 largest diameters.
  const std::size_t sites = lattice_sites_per_layer(0.5e-3, region);
  REQUIRE(sites > 1);
  const double layers = std::ceil(700.0 / static_cast<double>(sites)), spacing = 1.25e-3;
  double top = 0.0, highest_center = 0.0;
  for (std::size_t i = 0; i < centers.size(); ++i) {
    top = std::max(top, centers[i].z() + radii[i]);
    highest_center = std::max(highest_center, centers[i].z());
  }
  CHECK(top <= layers * spacing + 1e-12);
  CHECK(highest_center >= (layers - 1.0) * spacing + 0.5e-3 - 1e-12);
}

TEST_CASE("the placement stays random for the simulation mix and takes the lattice for equal beads", "[placement]") {
  Manifest mix = load_manifest(root / "tests/lab/tiny-shear.yaml", "quick");
  const PlacedGrains automatic = place_grains(mix.preparation);
  CHECK(automatic.used == PlacementMethod::random);
  mix.preparation.placement = PlacementMethod::random;
  const PlacedGrains random = place_grains(mix.preparation);
  CHECK(automatic.particles.position == random.particles.position);  // the stored samples' placement
  CHECK(automatic.top == random.top);

  Manifest beads = card_manifest({"gb3.yaml", tiny_cell, "1000 N/m", "2 us", "0.6"});
  const PlacedGrains lattice = place_grains(beads.preparation);
  CHECK(lattice.used == PlacementMethod::lattice);
  CHECK(lattice.particles.size() == sample_grain_count(beads.preparation));
  beads.preparation.placement = PlacementMethod::random;
  CHECK_THROWS_AS(place_grains(beads.preparation), NoFreeSpot);  // what the lattice stands in for
}

TEST_CASE("a sample's identity holds the placement's keys where they differ from their defaults", "[placement]") {
  const Manifest tiny = load_manifest(root / "tests/lab/tiny-shear.yaml", "quick");
  const std::string stored = run::sample_identity(tiny, 0.01);  // what the stored samples were made under
  CHECK(run::sample_identity(tiny_with(", placement: auto, placement_solid_fraction: 0.35", "defaults"), 0.01) ==
        stored);
  CHECK(run::sample_identity(tiny_with(", placement: lattice", "lattice"), 0.01) != stored);
  CHECK(run::sample_identity(tiny_with(", placement: random", "random"), 0.01) != stored);
  CHECK(run::sample_identity(tiny_with(", placement_solid_fraction: 0.3", "looser"), 0.01) != stored);
}

// The walls hold a small cell's bed below 0.6 (frictionless, 0.5 s of consolidation: gb1 0.589 in a 5 mm
// cell, gb2 0.596 in 7 mm, gb3 0.599 in the 14 mm one), so those cells ask for 0.58; the equal beads
// reach the paper's 0.6 in the quick profile's 20 mm cell (3,600 grains), the mix and the sand in theirs.
TEST_CASE("every material card prepares in its test cell to the target solid fraction", "[lab][cards]") {
  const CardCell cells[] = {
      {"simulation-mix.yaml", tiny_cell, "1000 N/m", "2 us", "0.6"},
      {"gb3.yaml", "{diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}",
       "1000 N/m", "2 us", "0.6"},
      {"gb2.yaml", "{diameter: 7 mm, lower_height: 2.5 mm, upper_sample_height: 2 mm, upper_ring_height: 6 mm}",
       "400 N/m", "1 us", "0.58"},
      {"gb1.yaml", "{diameter: 5 mm, lower_height: 2 mm, upper_sample_height: 1.5 mm, upper_ring_height: 4.5 mm}",
       "400 N/m", "1 us", "0.58"},
      {"sand.yaml", "{diameter: 2 mm, lower_height: 1 mm, upper_sample_height: 0.8 mm, upper_ring_height: 2.5 mm}",
       "100 N/m", "0.4 us", "0.6"},
  };
  for (const CardCell& cell : cells) {
    const Manifest m = card_manifest(cell);
    const auto start = std::chrono::steady_clock::now();
    const PreparedSample sample = prepare_sample(m.preparation);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    INFO(cell.card << ": " << sample.particles.size() << " grains, placed "
                   << (place_grains(m.preparation).used == PlacementMethod::lattice ? "on the lattice" : "at random")
                   << ", phi " << sample.solid_fraction << " after " << sample.consolidation_time << " s, " << wall
                   << " s of wall time");
    CHECK(sample.particles.size() == sample_grain_count(m.preparation));
    CHECK(sample.reached_target);
    CHECK(sample.solid_fraction >= m.preparation.target_solid_fraction);
  }
}
