#include "report/capillary_reference.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "engine/capillary_law.hpp"
#include "render/plots.hpp"

namespace pendular {

namespace fs = std::filesystem;

namespace {
const char* const map_header =
    "radius_ratio,volume,contact_angle_deg,gap_fraction,gap,force_young_laplace,force_closed_form,relative_error,"
    "rupture_young_laplace,rupture_closed_form,note";
constexpr double degree = 3.14159265358979323846 / 180;

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The stored map, when its key is this grid's and every row reads back; otherwise nothing.
std::optional<std::vector<young_laplace::ErrorMapPoint>> stored_map(const fs::path& csv, const fs::path& key_file,
                                                                    const std::string& key) {
  if (!fs::is_regular_file(csv) || !fs::is_regular_file(key_file) || read_text(key_file) != key + "\n")
    return std::nullopt;
  std::istringstream lines(read_text(csv));
  std::string line;
  if (!std::getline(lines, line) || line != map_header) return std::nullopt;
  std::vector<young_laplace::ErrorMapPoint> points;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string field;
    std::vector<std::string> values;
    while (std::getline(fields, field, ',')) values.push_back(field);
    if (values.size() < 10) return std::nullopt;
    young_laplace::ErrorMapPoint p;
    try {
      p.radius_ratio = std::stod(values[0]), p.volume = std::stod(values[1]),
      p.contact_angle = std::stod(values[2]) * degree;
      p.gap_fraction = std::stod(values[3]), p.gap = std::stod(values[4]), p.force_reference = std::stod(values[5]);
      p.force_closed_form = std::stod(values[6]), p.relative_error = std::stod(values[7]);
      p.rupture_reference = std::stod(values[8]), p.rupture_closed_form = std::stod(values[9]);
    } catch (const std::exception&) {
      return std::nullopt;
    }
    if (values.size() > 10) p.note = values[10];
    points.push_back(p);
  }
  return points;
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(std::lround(q * static_cast<double>(values.size() - 1)))];
}
}  // namespace

CapillaryMap capillary_error_map(const AnalysisSpec& spec, const fs::path& dir, int threads) {
  young_laplace::ErrorMapGrid grid{spec.radius_ratios, spec.volumes, spec.contact_angles, spec.gap_fractions};
  const young_laplace::Accuracy accuracy;
  const std::string key = young_laplace::grid_key(grid, accuracy);
  // Every grid computed here is kept under capillary-maps/ by its key's digest, so that a quick report
  // after a paper one over the same results reads its own map back; the report links the current one.
  std::uint64_t digest = 1469598103934665603ull;  // FNV-1a of the key: a name, not a defence
  for (const unsigned char c : key) digest = (digest ^ c) * 1099511628211ull;
  const fs::path kept = dir / "capillary-maps" / fmt::format("{:016x}", digest);
  const fs::path csv = dir / "capillary_error_map.csv", key_file = dir / "capillary_error_map.key";
  CapillaryMap map;
  std::string text;
  if (auto stored = stored_map(fs::path(kept.string() + ".csv"), fs::path(kept.string() + ".key"), key)) {
    map.points = std::move(*stored);
    map.reused = true;
    text = read_text(kept.string() + ".csv");
  } else {
    const auto start = std::chrono::steady_clock::now();
    map.points = young_laplace::error_map(grid, threads, accuracy);
    map.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    text = std::string(map_header) + "\n";
    for (const auto& p : map.points)
      text += fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.9g},{:.9g},{:.9g},{:.6g},{:.9g},{:.9g},{}\n", p.radius_ratio,
                          p.volume, p.contact_angle / degree, p.gap_fraction, p.gap, p.force_reference,
                          p.force_closed_form, p.relative_error, p.rupture_reference, p.rupture_closed_form, p.note);
    fs::create_directories(kept.parent_path());
    fs::remove(kept.string() + ".key");  // the key last: a map without its key is computed again, never trusted
    plots::write_text(kept.string() + ".csv", text);
    plots::write_text(kept.string() + ".key", key + "\n");
  }
  fs::remove(key_file);
  plots::write_text(csv, text);
  plots::write_text(key_file, key + "\n");
  return map;
}

VisitedBonds visited_bonds(const ExperimentAnalysis& experiment) {
  VisitedBonds out;
  std::vector<double> ratios, volumes, gaps;
  for (const auto& c : experiment.cases) {
    const auto bonds = last_snapshot_bonds(c.file);
    if (!bonds) continue;
    ++out.cases;
    for (std::size_t p = 0; p < bonds->volume.size(); ++p) {
      if (!(bonds->volume[p] > 0)) continue;  // a contact without a bond
      const double a = bonds->radius[static_cast<std::size_t>(bonds->pairs[2 * p])];
      const double b = bonds->radius[static_cast<std::size_t>(bonds->pairs[2 * p + 1])];
      const double r1 = std::min(a, b), r2 = std::max(a, b);
      ratios.push_back(r2 / r1);
      volumes.push_back(bonds->volume[p] / (r2 * r2 * r2));
      // The case's own liquid: its rupture distances are the law's at its contact angle.
      if (bonds->gap[p] > 0)
        gaps.push_back(bonds->gap[p] / rupture_distance(bonds->volume[p], bonds->card.liquid.contact_angle));
    }
  }
  out.bonds = ratios.size();
  out.apart = gaps.size();
  out.ratio_low = percentile(ratios, 0.05), out.ratio_high = percentile(ratios, 0.95);
  out.volume_low = percentile(volumes, 0.05), out.volume_high = percentile(volumes, 0.95);
  out.gap_low = percentile(gaps, 0.05), out.gap_high = percentile(gaps, 0.95);
  return out;
}

}  // namespace pendular
