// `pendular analyze`: shear strengths and Mohr-Coulomb lines of a results directory, printed as
// Markdown and written as CSV under <results>/analysis/.
#include <fmt/core.h>
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/project_root.hpp"
#include "config/config.hpp"
#include "render/plots.hpp"
#include "store/experiment_layouts.hpp"
#include "validation/fits.hpp"
#include "validation/results_analysis.hpp"
#include "validation/speed_accuracy.hpp"

namespace pendular::cli {

namespace {
// A fitted value with the half width of its 95 % two-sided interval, Student's t at the fit's points - 2
// dof times its standard error, in two significant digits (a small one does not print as 0.0).
std::string with_interval(double value, double error, std::size_t points, int decimals) {
  if (points < 3 || !std::isfinite(error)) return fmt::format("{:.{}f} (no error: {} points)", value, decimals, points);
  return fmt::format("{:.{}f} +- {:.2g}", value, decimals, t_factor_95(static_cast<double>(points) - 2) * error);
}
// Every study under the results (speed-accuracy kind): one row per scene, printed and written as
// <results>/analysis/<study>_study.csv. Returns the number of studies.
std::size_t analyze_studies(const std::filesystem::path& results) {
  const StudyTolerances tolerances = study_tolerances(project_root() / "validation" / "references.yaml");
  std::size_t studies = 0;
  for (const auto& entry : std::filesystem::directory_iterator(results)) {
    if (!std::filesystem::exists(entry.path() / store::study_index_file)) continue;
    const auto study = analyze_study(entry.path(), tolerances);
    if (!study) continue;
    ++studies;
    const std::string name = entry.path().filename().string();
    std::string csv = "knob,value,scene,reference,cost_s,tau_dry_Pa,tau_wet_Pa,c_Pa,mu,c_change,tau_change,mu_change\n";
    fmt::print(
        "## Study {}\n\n| knob | value | cost (s) | tau_m dry / wet (Pa) | c (Pa) | mu | change of c | change of "
        "tau_m |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n",
        name);
    for (const StudyPoint& p : study->points) {
      fmt::print("| {} | {}{} | {:.1f} | {:.1f} / {:.1f} | {:.1f} | {:.3f} | {:+.1f} % | {:+.1f} % |\n", p.knob,
                 p.value, p.reference ? " (reference)" : "", p.cost_seconds, p.tau_dry, p.tau_wet, p.cohesion,
                 p.friction, 100 * p.cohesion_change, 100 * p.tau_change);
      csv += fmt::format("{},{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n",
                         config::csv_field(p.knob), config::csv_field(p.value), config::csv_field(p.scene), p.reference,
                         p.cost_seconds, p.tau_dry, p.tau_wet, p.cohesion, p.friction, p.cohesion_change, p.tau_change,
                         p.friction_change);
    }
    for (const auto& why : study->skipped) fmt::print("- not reduced: {}\n", why);
    fmt::print("\n");
    plots::write_text(results / "analysis" / (name + "_study.csv"), csv);
  }
  return studies;
}

int run_analyze(const std::string& results) {
  const auto analyses = analyze_results(results);
  const std::size_t studies = analyze_studies(results);
  if (analyses.empty()) {
    if (studies > 0) return 0;
    fmt::print(stderr, "analyze: no case files under {}\n", results);
    return 1;
  }
  std::string cases_csv =
      "experiment,case,confining_stress_Pa,sigma_Pa,water_content,method,bond_removal_fraction,"
      "tau_m_Pa,tau_sd_Pa,tau_peak_Pa,z_contact_compressive,z_contact_tensile,z_gap,gap_bond_fraction,"
      "sheared_solid_fraction,bond_candidates\n";
  std::string cohesion_csv =
      "experiment,water_content,method,mu,mu_error,c_Pa,c_error_Pa,points,mu_load_only,mu_load_only_error,c_load_only_"
      "Pa,"
      "c_load_only_error_Pa\n";
  for (const auto& a : analyses) {
    fmt::print(
        "## {}\n\n{} case file(s): {} reduced, {} skipped\n\n| case | sigma (Pa) | tau_m (Pa) | sd | peak | z c+ | z "
        "c- | z- | gap bonds |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n",
        a.experiment, a.cases.size() + a.skipped.size(), a.cases.size(), a.skipped.size());
    for (const auto& c : a.cases) {
      fmt::print("| {} | {:.1f} | {:.1f} | {:.1f} | {:.1f} | {:.2f} | {:.2f} | {:.2f} | {:.1f} % |\n", c.id, c.sigma,
                 c.tau.mean, c.tau.standard_deviation, c.tau.peak, c.z_contact_compressive, c.z_contact_tensile,
                 c.z_gap, 100 * c.gap_fraction);
      cases_csv += fmt::format(
          "{},{},{:g},{:.6g},{:g},{},{:g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{}\n", a.experiment,
          c.id, c.confining_stress, c.sigma, c.water_content, c.method, c.bond_removal_fraction, c.tau.mean,
          c.tau.standard_deviation, c.tau.peak, c.z_contact_compressive, c.z_contact_tensile, c.z_gap, c.gap_fraction,
          c.sheared_solid_fraction, c.bond_candidates);
    }
    for (const auto& problem : a.skipped) fmt::print("- skipped {}\n", problem);
    if (!a.cohesion.empty()) {
      // sigma two ways (docs/physics.md, "Mohr-Coulomb"): at the shear plane, N/S + the weight above
      // over S (what the checks use), and the load on top alone, N/S.
      fmt::print(
          "\n+-: 95 % two-sided (Student's t at the fit's stresses - 2 dof times its standard error)\n\n| w | method | "
          "mu | c (Pa) | mu, sigma = N/S | c (Pa), sigma = N/S |\n| --- | --- | --- | --- | --- | --- |\n");
      for (const auto& p : a.cohesion) {
        fmt::print("| {:g} | {} | {} | {} | {} | {} |\n", p.water_content, p.method,
                   with_interval(p.fit.slope, p.fit.slope_error, p.fit.points, 3),
                   with_interval(p.fit.intercept, p.fit.intercept_error, p.fit.points, 1),
                   with_interval(p.load_fit.slope, p.load_fit.slope_error, p.load_fit.points, 3),
                   with_interval(p.load_fit.intercept, p.load_fit.intercept_error, p.load_fit.points, 1));
        cohesion_csv += fmt::format("{},{:g},{},{:.6g},{:.6g},{:.6g},{:.6g},{},{:.6g},{:.6g},{:.6g},{:.6g}\n",
                                    a.experiment, p.water_content, p.method, p.fit.slope, p.fit.slope_error,
                                    p.fit.intercept, p.fit.intercept_error, p.fit.points, p.load_fit.slope,
                                    p.load_fit.slope_error, p.load_fit.intercept, p.load_fit.intercept_error);
      }
      const Plateau& plateau = a.plateau;
      const std::string c_m =
          plateau.dof > 0 && std::isfinite(plateau.standard_error)
              ? fmt::format("{:.1f} +- {:.2g}", plateau.value, t_factor_95(plateau.dof) * plateau.standard_error)
              : fmt::format("{:.1f} (no error)", plateau.value);
      fmt::print(
          "\nc_m = {} Pa (95 %; the plateau: {} mean of c over w >= {:g}, {} water contents); the largest c {:.1f} Pa, "
          "w_m = {:g} against it (smallest w with c >= 0.9 x the largest)\n",
          c_m, plateau.weighted ? "inverse-variance-weighted" : "plain", plateau.from_water, plateau.members.size(),
          a.largest_cohesion, a.saturation_water_content);
    }
    fmt::print("\n");
  }
  plots::write_text(std::filesystem::path(results) / "analysis" / "cases.csv", cases_csv);
  plots::write_text(std::filesystem::path(results) / "analysis" / "cohesion.csv", cohesion_csv);
  fmt::print(stderr, "analyze: CSV in {}/analysis/ (cases.csv, cohesion.csv)\n", results);
  return 0;
}
}  // namespace

void register_analyze(CLI::App& app, std::function<int()>& run) {
  auto results = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("analyze", "Shear strengths tau_m and Mohr-Coulomb fits of a results directory");
  cmd->footer("Example (after a run or a reproduction into results/):\n  build/pendular analyze results");
  cmd->add_option("results", *results, "Results directory (as written by run)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->callback([&run, results] { run = [results] { return run_analyze(*results); }; });
}

}  // namespace pendular::cli
