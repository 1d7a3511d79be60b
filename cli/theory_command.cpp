// `pendular theory`: Table II of the paper computed from the material cards (Eq. cth).
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/project_root.hpp"
#include "config/config.hpp"
#include "validation/cohesion_model.hpp"
#include "validation/results_analysis.hpp"

namespace pendular::cli {

namespace {
struct TheoryOptions {
  std::vector<std::string> cards;
  std::string format = "md";
  std::string results;  // when given: the simulation column with the runs' measured z, mu, phi
};

std::vector<std::string> default_cards() {
  const std::filesystem::path dir = project_root() / "materials" / "cards";
  std::vector<std::string> cards;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".yaml") cards.push_back(entry.path().string());
  std::sort(cards.begin(), cards.end());
  return cards;
}

int run_theory(const TheoryOptions& o) {
  std::vector<CohesionModelRow> rows;
  for (const auto& card : o.cards.empty() ? default_cards() : o.cards)
    rows.push_back(cohesion_model_row(load_material_card(card)));
  if (o.format == "csv") {
    fmt::print("material,d_mean_number_mm,d_mean_volume_mm,s,z,phi,mu,kappa_N_per_m,c_th_Pa,paper_s,paper_c_th_Pa\n");
    for (const auto& r : rows)
      fmt::print("{},{:.4f},{:.4f},{:.4f},{:g},{:g},{:g},{:.4f},{:.1f},{:g},{:g}\n", config::csv_field(r.material),
                 r.d_mean_number * 1e3, r.d_mean_volume * 1e3, r.s, r.z, r.phi, r.mu, r.kappa, r.c_th, r.paper_s,
                 r.paper_c_th);
  } else if (o.format == "json") {
    fmt::print("[");
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const auto& r = rows[k];
      fmt::print(
          "{}{{\"material\": {}, \"d_mean_number_mm\": {:.6g}, \"d_mean_volume_mm\": {:.6g}, \"s\": {:.6g}, "
          "\"z\": {:g}, \"phi\": {:g}, \"mu\": {:g}, \"kappa_N_per_m\": {:.6g}, \"mean_used\": {}, "
          "\"c_th_Pa\": {:.6g}, \"c_th_number_mean_Pa\": {:.6g}, \"c_th_volume_mean_Pa\": {:.6g}, "
          "\"paper_s\": {:g}, \"paper_c_th_Pa\": {:g}, \"paper_c_m_Pa\": {:g}}}",
          k ? ", " : "", config::json_string(r.material), r.d_mean_number * 1e3, r.d_mean_volume * 1e3, r.s, r.z, r.phi,
          r.mu, r.kappa, config::json_string(r.mean_used), r.c_th, r.c_th_number, r.c_th_volume, r.paper_s,
          r.paper_c_th, r.paper_c_m);
    }
    fmt::print("]\n");
  } else {
    fmt::print(
        "| material | <d> number (mm) | <d> volume (mm) | s | z | phi | mu | kappa (N/m) | c_th (Pa) | "
        "paper s | paper c_th (Pa) | paper c_m (Pa) |\n");
    fmt::print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    for (const auto& r : rows)
      fmt::print(
          "| {} | {:.3f} | {:.3f} | {:.3f} | {:g} | {:g} | {:g} | {:.3f} | {:.1f} ({} mean; other {:.1f}) | "
          "{:g} | {:g} | {:g} |\n",
          r.material, r.d_mean_number * 1e3, r.d_mean_volume * 1e3, r.s, r.z, r.phi, r.mu, r.kappa, r.c_th, r.mean_used,
          r.mean_used == "volume" ? r.c_th_number : r.c_th_volume, r.paper_s, r.paper_c_th, r.paper_c_m);
    fmt::print(
        "\nc_th = (3 / 4 pi) mu s kappa phi z / <d> (Eq. cth) with z, phi, mu as Table II lists them; kappa from\n"
        "Eq. cohesion-law at V* = 1e-2; s over the number distribution; <d> the mean matching Table II's.\n");
  }
  if (!o.results.empty()) {
    std::optional<MeasuredCohesion> m;
    for (const auto& a : analyze_results(o.results))
      if (a.experiment == "yield-loci") m = measured_cohesion(a);
    if (!m) {
      fmt::print(stderr, "theory: {} holds no yield-loci runs with a Mohr-Coulomb line at a saturated water content\n",
                 o.results);
      return 1;
    }
    if (o.format == "csv")
      fmt::print("{},,{:.4f},{:.4f},{:.3f},{:.4f},{:.4f},{:.4f},{:.1f},,\n",
                 config::csv_field("simulation (measured in " + o.results + ")"), m->mean_diameter * 1e3, m->s, m->z,
                 m->phi, m->mu, m->kappa, m->c_th);
    else
      fmt::print(
          "\nMeasured in {} ({} saturated yield-loci cases): z = {:.3f}, phi = {:.4f}, mu = {:.4f}, s = {:.3f}, "
          "kappa = {:.4f} N/m, <d> = {:.3f} mm (volume mean) -> c_th = {:.1f} Pa, against the runs' c_m = {:.1f} Pa\n",
          o.results, m->cases, m->z, m->phi, m->mu, m->s, m->kappa, m->mean_diameter * 1e3, m->c_th, m->c_m);
  }
  return 0;
}
}  // namespace

void register_theory(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<TheoryOptions>();
  CLI::App* cmd =
      app.add_subcommand("theory", "Table II: s and c_th (Eq. cth) for every material card, beside the paper's");
  cmd->footer("Examples:\n  build/pendular theory\n  build/pendular theory materials/cards/gb1.yaml --format csv");
  cmd->add_option("cards", o->cards, "Material cards (default: materials/cards/*.yaml)")->check(CLI::ExistingFile);
  cmd->add_option("--format", o->format, "md, csv or json")->check(CLI::IsMember({"md", "csv", "json"}));
  cmd->add_option("--results", o->results, "Also Eq. cth with the measured z, mu and phi of the yield-loci runs in DIR")
      ->check(CLI::ExistingDirectory);
  cmd->callback([&run, o] { run = [o] { return run_theory(*o); }; });
}

}  // namespace pendular::cli
