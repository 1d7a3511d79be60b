// `pendular capillary`: the capillary force law (Eq. cohesion-law) tabulated over gaps, as CSV; with
// --model young-laplace, the numerical Young-Laplace bridge of the same volume beside it.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "engine/capillary_law.hpp"
#include "validation/young_laplace.hpp"

namespace pendular::cli {

namespace {
struct CapillaryOptions {
  double r1 = 0, r2 = 0, volume = 0;
  double theta = 0.0, gamma = 0.0728;
  std::vector<double> gaps;
  std::string range;
  std::string model = "closed-form";
};

// "start:stop:count" -> count evenly spaced gaps, both ends included.
std::vector<double> parse_range(const std::string& text) {
  const auto a = text.find(':'), b = text.find(':', a == std::string::npos ? a : a + 1);
  if (a == std::string::npos || b == std::string::npos)
    throw CLI::ValidationError("--gaps", "expected <start>:<stop>:<count>, got '" + text + "'");
  std::size_t used = 0;
  double start = 0, stop = 0;
  long count = 0;
  try {
    start = std::stod(text.substr(0, a), &used);
    if (used != a) throw std::invalid_argument("start");
    stop = std::stod(text.substr(a + 1, b - a - 1), &used);
    if (used != b - a - 1) throw std::invalid_argument("stop");
    count = std::stol(text.substr(b + 1), &used);
    if (used != text.size() - b - 1) throw std::invalid_argument("count");
  } catch (const std::exception&) {
    throw CLI::ValidationError("--gaps", "expected <start>:<stop>:<count> with numbers, got '" + text + "'");
  }
  if (count < 1) throw CLI::ValidationError("--gaps", "count must be at least 1, got " + std::to_string(count));
  // The same bound as a capillary-law manifest's gaps.count: a table, not a memory test.
  if (count > 100000)
    throw CLI::ValidationError("--gaps", "count must be at most 100000, got " + std::to_string(count));
  if (!std::isfinite(start) || !std::isfinite(stop))
    throw CLI::ValidationError("--gaps", "start and stop must be finite");
  std::vector<double> gaps;
  for (long k = 0; k < count; ++k)
    gaps.push_back(count == 1 ? start
                              : start + (stop - start) * static_cast<double>(k) / static_cast<double>(count - 1));
  return gaps;
}

int run_capillary(const CapillaryOptions& options) {
  LiquidProperties liquid;
  liquid.surface_tension = options.gamma;
  liquid.contact_angle = options.theta;
  const CapillaryBridge bridge = make_capillary_bridge(options.r1, options.r2, options.volume, liquid);
  const std::vector<double> gaps = options.range.empty() ? options.gaps : parse_range(options.range);
  if (options.model != "young-laplace") {
    fmt::print("gap_m,force_N,rupture_gap_m\n");
    for (const double gap : gaps) fmt::print("{:.9g},{:.9g},{:.9g}\n", gap, bridge.force(gap), bridge.rupture_gap);
    return 0;
  }
  // The reference: the same sign as the law (negative = attractive); zero past its own rupture; in
  // contact (gap <= 0) the bridge at contact, as the law holds its contact value there. Where the
  // solver finds no bridge short of rupture (close to it, docs/capillary-reference.md), or finds no
  // rupture distance, there is no answer: the force and the difference are empty and the last column
  // says "no solution", never a 0 that reads as rupture; "past rupture" is a 0 by definition.
  young_laplace::Spheres spheres{options.r1, options.r2, 0.0, options.theta};
  const double reference_rupture = young_laplace::rupture_gap(spheres, options.volume);
  fmt::print(
      "gap_m,force_N,rupture_gap_m,young_laplace_force_N,young_laplace_rupture_gap_m,relative_difference,"
      "young_laplace_solution\n");
  for (const double gap : gaps) {
    spheres.gap = std::max(gap, 0.0);
    const double law = bridge.force(gap);
    const bool past_rupture = std::isfinite(reference_rupture) && spheres.gap >= reference_rupture;
    const auto reference = std::isfinite(reference_rupture) && !past_rupture
                               ? young_laplace::solve(spheres, options.volume, options.gamma)
                               : std::optional<young_laplace::Bridge>{};
    if (!past_rupture && !reference) {
      fmt::print("{:.9g},{:.9g},{:.9g},,{:.9g},,no solution\n", gap, law, bridge.rupture_gap, reference_rupture);
      continue;
    }
    const double force = reference ? -reference->force : 0.0;
    const double difference =
        force != 0.0 ? law / force - 1 : (law == 0.0 ? 0.0 : std::numeric_limits<double>::infinity());
    fmt::print("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6g},{}\n", gap, law, bridge.rupture_gap, force, reference_rupture,
               difference, reference ? "solved" : "past rupture");
  }
  return 0;
}
}  // namespace

void register_capillary(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<CapillaryOptions>();
  CLI::App* cmd =
      app.add_subcommand("capillary", "Capillary force f_c(gap) of one liquid bridge (Eq. cohesion-law), CSV");
  cmd->footer(
      "Examples (two 1 mm grains, a 1e-11 m^3 bridge, five gaps from contact to 0.2 mm):\n  build/pendular capillary "
      "--r1 1e-3 --r2 1e-3 --volume 1e-11 --gaps 0:2e-4:5\n  build/pendular capillary --r1 1e-3 --r2 1e-3 --volume "
      "1e-11 --gaps 0:2e-4:5 --model young-laplace");
  using config::Quantity;
  // Each takes a unit as a card does ("0.5 mm", "30 deg"); a bare number is SI (m, m^3, rad, N/m).
  cmd->add_option("--r1", options->r1, "Radius of the first grain (bare: m)")
      ->required()
      ->transform(in_units(Quantity::length))
      ->check(positive_number);
  cmd->add_option("--r2", options->r2, "Radius of the second grain (bare: m)")
      ->required()
      ->transform(in_units(Quantity::length))
      ->check(positive_number);
  cmd->add_option("--volume", options->volume, "Bridge volume V_b (bare: m^3)")
      ->required()
      ->transform(in_units(Quantity::volume))
      ->check(positive_number);
  cmd->add_option("--theta", options->theta, "Contact angle (bare: rad; or e.g. 30 deg)")
      ->transform(in_units(Quantity::angle))
      ->check(CLI::Validator(
          [](std::string& input) -> std::string {
            const double radians = std::stod(input);
            return radians >= 0.0 && radians <= 1.5707963267948966
                       ? std::string()
                       : "must lie between 0 and 90 deg (pi/2 rad), got " + input + " rad";
          },
          "0 TO 90 DEG"));
  cmd->add_option("--gamma", options->gamma, "Surface tension (bare: N/m; default water's)")
      ->transform(in_units(Quantity::surface_tension))
      ->check(positive_number);
  cmd->add_option(
         "--model", options->model,
         "closed-form (Eq. cohesion-law), or young-laplace to print the numerical Young-Laplace bridge beside it "
         "(docs/capillary-reference.md; a second or so per gap); its last column young_laplace_solution says solved, "
         "past rupture (force 0) or no solution (the solver found no bridge short of rupture: force empty)")
      ->check(CLI::IsMember({"closed-form", "young-laplace"}));
  auto* list = cmd->add_option("--gap", options->gaps, "Gap(s) (bare: m; negative = overlap)")
                   ->expected(1, -1)
                   ->transform(in_units(Quantity::length));
  auto* range = cmd->add_option("--gaps", options->range, "Evenly spaced gaps <start>:<stop>:<count>, m");
  list->excludes(range);
  range->excludes(list);
  cmd->callback([&run, options, cmd] {
    if (options->gaps.empty() && options->range.empty()) throw CLI::RequiredError("--gap or --gaps");
    if (!options->range.empty()) parse_range(options->range);  // report a bad range as a usage error
    for (const double gap : options->gaps)
      if (!std::isfinite(gap)) throw CLI::ValidationError("--gap", "every gap must be a finite number of metres");
    (void)cmd;
    run = [options] { return run_capillary(*options); };
  });
}

}  // namespace pendular::cli
