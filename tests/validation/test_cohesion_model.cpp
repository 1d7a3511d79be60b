#include <catch2/catch.hpp>
#include <filesystem>

#include "validation/cohesion_model.hpp"

using namespace pendular;

namespace {
const std::filesystem::path cards = std::filesystem::path(PENDULAR_SOURCE_DIR) / "materials" / "cards";
}

TEST_CASE("Eq. cth by hand", "[validation][theory]") {
  // GB1 with Table II's inputs: (3 / 4 pi) 0.58 * 0.99 * 0.4 * 0.6 * 6 / 0.45e-3
  //   = 0.2387324 * 0.58 * 0.99 * 0.4 * 0.6 * 6 / 0.45e-3 = 438.7 Pa (Table II: 438).
  CHECK(theoretical_cohesion(0.58, 0.99, 0.4, 0.6, 6, 0.45e-3) == Approx(438.66).epsilon(1e-4));
}

TEST_CASE("Table II's s and c_th from the cards alone", "[validation][theory]") {
  // GB1, GB2, GB3 within 1 % of Table II (the cards hold the paper's z, phi, mu; s and <d> come from
  // the size distributions; kappa from Eq. cohesion-law, 0.3998 N/m at V* = 1e-2).
  for (const auto& [file, s, c_th] : {std::tuple{"gb1.yaml", 0.99, 438.0}, std::tuple{"gb2.yaml", 0.91, 302.0},
                                      std::tuple{"gb3.yaml", 1.00, 158.0}}) {
    CAPTURE(file);
    const CohesionModelRow row = cohesion_model_row(load_material_card(cards / file));
    CHECK(row.s == Approx(s).epsilon(0.01));
    CHECK(row.c_th == Approx(c_th).epsilon(0.01));
    CHECK(row.mean_used == "number");
  }
  // The simulation mix: s = 0.796 from the number distribution; with the volume-weighted <d> = 1.65 mm
  // c_th = 119.4 Pa, within 1 % of the 118.5 Pa that s = 0.79 gives (Table II rounds to 118); with the
  // number mean 1.30 mm it would be 151 Pa (docs/experiments.md, Table II).
  const CohesionModelRow mix = cohesion_model_row(load_material_card(cards / "simulation-mix.yaml"));
  CHECK(mix.s == Approx(0.796).margin(0.0015));
  CHECK(mix.mean_used == "volume");
  CHECK(mix.c_th == Approx(118.5).epsilon(0.01));
  CHECK(mix.c_th_number == Approx(151.0).epsilon(0.01));
  // Sand, from its reconstructed gradation: <d> = 0.16 mm and s = 0.50 give Table II's 709 Pa.
  const CohesionModelRow sand = cohesion_model_row(load_material_card(cards / "sand.yaml"));
  CHECK(sand.c_th == Approx(709.0).epsilon(0.01));
}
