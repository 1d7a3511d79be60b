#include "validation/results_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <tuple>

#include "config/config.hpp"
#include "engine/capillary_law.hpp"
#include "store/case_layout.hpp"
#include "store/hdf5_file.hpp"
#include "validation/cohesion_model.hpp"

namespace pendular {

namespace {

double steady_mean(const std::vector<double>& distance, const std::vector<double>& values, double start) {
  return steady_state(distance, values, start).mean;
}
}  // namespace

CaseStrength read_case(const std::filesystem::path& file) {
  const store::File h5 = store::File::open(file);
  CaseStrength c;
  c.file = file;
  c.experiment = h5.string_attribute("experiment");
  // The case's name is its file's stem, never an attribute's text: figures and CSVs are named by it.
  c.id = file.stem().string();
  if (!config::is_plain_name(c.id) || h5.string_attribute("case") != c.id)
    throw store::IntegrityError(file.string() +
                                ": the file's name and its attribute 'case' differ, or the name is "
                                "not a plain case name: not a case file as pendular wrote it");
  c.confining_stress = h5.double_attribute("confining_stress_Pa");
  c.water_content = h5.double_attribute("water_content");
  c.method = static_cast<int>(h5.double_attribute("redistribution_method"));
  c.bond_removal_fraction = h5.double_attribute("bond_removal_fraction");
  c.mean_diameter = h5.double_attribute("mean_diameter_m");
  // Files written before the law became a parameter (2026-12-18) ran the viscous law.
  c.tangential_law = h5.has_attribute("tangential_law") ? h5.string_attribute("tangential_law") : "viscous";
  const store::Group series = h5.open_group(store::series_group);
  const auto distance = store::read_column(series, &store::SeriesColumns::shear_distance);
  // docs/physics.md: tau_m is the mean over the steady state, delta_l >= <d>, to the end of the run.
  c.tau_series = store::read_column(series, &store::SeriesColumns::tau);
  c.tau = steady_state(distance, c.tau_series, c.mean_diameter);
  c.sigma = steady_mean(distance, store::read_column(series, &store::SeriesColumns::sigma), c.mean_diameter);
  c.z_gap = steady_mean(distance, store::read_column(series, &store::SeriesColumns::z_gap), c.mean_diameter);
  c.z_contact_tensile =
      steady_mean(distance, store::read_column(series, &store::SeriesColumns::z_contact_tensile), c.mean_diameter);
  c.z_contact_compressive =
      steady_mean(distance, store::read_column(series, &store::SeriesColumns::z_contact_compressive), c.mean_diameter);
  c.gap_fraction =
      steady_mean(distance, store::read_column(series, &store::SeriesColumns::gap_bond_fraction), c.mean_diameter);
  c.solid_fraction = h5.double_attribute("sample_solid_fraction");
  c.sheared_solid_fraction =
      steady_mean(distance, store::read_column(series, &store::SeriesColumns::solid_fraction), c.mean_diameter);
  if (h5.has_attribute("bond_candidates")) c.bond_candidates = h5.string_attribute("bond_candidates");
  c.distance = distance;
  c.wall_time = h5.double_attribute("wall_time_s");
  c.grains = h5.double_attribute("grains");
  c.steps = h5.double_attribute("steps");
  c.threads = h5.double_attribute("threads");
  return c;
}

namespace {
SnapshotForces read_snapshot_forces(const store::Group& snap) {
  SnapshotForces out;
  out.normal_force = store::read_column(snap, &store::Snapshot::pair_normal_force);
  out.shear_distance = snap.double_attribute(store::snapshot_distance);
  const auto position = store::read_column(snap, &store::Snapshot::position);
  const auto pairs = store::read_snapshot_pairs(snap);  // one pair a force, grains within the positions
  for (std::size_t p = 0; p < out.normal_force.size(); ++p)
    for (int a = 0; a < 3; ++a)
      out.branch.push_back(position[3 * static_cast<std::size_t>(pairs[2 * p + 1]) + a] -
                           position[3 * static_cast<std::size_t>(pairs[2 * p]) + a]);
  return out;
}
}  // namespace

SnapshotForces last_snapshot_forces(const std::filesystem::path& case_file) {
  const auto all = all_snapshot_forces(case_file);
  return all.empty() ? SnapshotForces{} : all.back();
}

std::vector<SnapshotForces> all_snapshot_forces(const std::filesystem::path& case_file) {
  const store::File h5 = store::File::open(case_file);
  std::vector<SnapshotForces> out;
  if (!h5.has(store::snapshots_group)) return out;
  const store::Group snapshots = h5.open_group(store::snapshots_group);
  for (std::size_t n = 0, count = store::snapshot_count(snapshots); n < count; ++n)
    out.push_back(read_snapshot_forces(snapshots.open_group(store::snapshot_name(n))));
  return out;
}

std::optional<SnapshotBonds> last_snapshot_bonds(const std::filesystem::path& case_file) {
  const store::File h5 = store::File::open(case_file);
  if (!h5.has(store::snapshots_group)) return std::nullopt;
  const store::Group snapshots = h5.open_group(store::snapshots_group);
  const std::size_t count = store::snapshot_count(snapshots);
  if (count == 0) return std::nullopt;
  const store::Group snap = snapshots.open_group(store::snapshot_name(count - 1));
  return SnapshotBonds{
      store::read_column(snap, &store::Snapshot::radius),
      store::read_column(snap, &store::Snapshot::pair_bond_volume),
      store::read_column(snap, &store::Snapshot::pair_gap),
      store::read_column(snap, &store::Snapshot::pair_normal_force),
      store::read_snapshot_pairs(snap),
      load_material_card_text(h5.string_attribute("material_card"), case_file.string() + " (its material card)")};
}

std::optional<TensileScale> tensile_scale(const std::filesystem::path& case_file) {
  // Keyed as snapshot_pdf_fits is: by the file as it is now.
  using Key = std::tuple<std::filesystem::path, std::uintmax_t, std::filesystem::file_time_type>;
  static std::mutex mutex;
  static std::map<Key, std::optional<TensileScale>> known;
  const Key key{case_file, std::filesystem::file_size(case_file), std::filesystem::last_write_time(case_file)};
  std::lock_guard lock(mutex);
  if (const auto found = known.find(key); found != known.end()) return found->second;
  const auto bonds = last_snapshot_bonds(case_file);
  std::optional<TensileScale> out;
  if (bonds && !bonds->normal_force.empty()) {
    TensileScale t;
    t.forces = bonds->normal_force.size();
    for (std::size_t p = 0; p < t.forces; ++p) {
      t.mean_force += bonds->normal_force[p];
      t.tensile_fraction += bonds->normal_force[p] < 0 ? 1.0 : 0.0;
      if (!(bonds->volume[p] > 0)) continue;
      const double a = bonds->radius[static_cast<std::size_t>(bonds->pairs[2 * p])];
      const double b = bonds->radius[static_cast<std::size_t>(bonds->pairs[2 * p + 1])];
      t.mean_threshold -= make_capillary_bridge(a, b, bonds->volume[p], bonds->card.liquid).contact_force;
      ++t.bonds;
    }
    t.mean_force /= static_cast<double>(t.forces);
    t.tensile_fraction /= static_cast<double>(t.forces);
    if (t.bonds > 0) t.mean_threshold /= static_cast<double>(t.bonds);
    out = t;
  }
  return known.emplace(key, out).first->second;
}

std::vector<const CaseStrength*> cases_like(const ExperimentAnalysis& runs, const CaseStrength& like) {
  std::vector<const CaseStrength*> out;
  for (const auto& c : runs.cases)
    if (c.water_content == like.water_content && c.method == like.method &&
        c.bond_removal_fraction == like.bond_removal_fraction)
      out.push_back(&c);
  return out;
}

const CaseStrength* case_at_tensile_extent(const ExperimentAnalysis& runs, const CaseStrength& like, double extent) {
  const CaseStrength* nearest = nullptr;
  double distance = INFINITY;
  for (const CaseStrength* c : cases_like(runs, like)) {
    const auto scale = tensile_scale(c->file);
    if (!scale || !(scale->mean_force > 0)) continue;
    const double d = std::abs(scale->mean_threshold / scale->mean_force - extent);
    if (d < distance) distance = d, nearest = c;
  }
  return nearest;
}

const std::vector<SnapshotPdfFit>& snapshot_pdf_fits(const std::filesystem::path& case_file) {
  // Keyed by the file as it is now (path, size, modification time): a file rewritten in the same
  // process is fitted again, never answered from its former content.
  using Key = std::tuple<std::filesystem::path, std::uintmax_t, std::filesystem::file_time_type>;
  static std::mutex mutex;
  static std::map<Key, std::vector<SnapshotPdfFit>> fitted;
  const Key key{case_file, std::filesystem::file_size(case_file), std::filesystem::last_write_time(case_file)};
  std::lock_guard lock(mutex);
  const auto found = fitted.find(key);
  if (found != fitted.end()) return found->second;
  std::vector<SnapshotPdfFit> fits;
  const auto snapshots = all_snapshot_forces(case_file);
  for (std::size_t n = 0; n < snapshots.size(); ++n) {
    const SnapshotForces& s = snapshots[n];
    if (s.normal_force.size() < 100) continue;  // too few forces for three fits
    double mean = 0;
    for (double f : s.normal_force) mean += f;
    mean /= static_cast<double>(s.normal_force.size());
    fits.push_back(
        {s.shear_distance, s.normal_force.size(), n + 1 == snapshots.size(), fit_force_pdf(s.normal_force, mean)});
  }
  return fitted.emplace(key, std::move(fits)).first->second;
}

const CaseStrength* analysed_case(const std::vector<ExperimentAnalysis>& analyses, const AnalysisSpec& spec) {
  for (const auto& a : analyses)
    if (a.experiment == spec.of && !a.cases.empty())
      return std::isnan(spec.water_content) ? &a.cases.front()
                                            : force_pdf_case(a, spec.water_content, spec.confining_stress);
  return nullptr;
}

const CaseStrength* force_pdf_case(const ExperimentAnalysis& a, double water_content, double confining_stress) {
  // The water content nearest the target (on a log scale), then the stress nearest 400 Pa.
  const CaseStrength* pick = nullptr;
  auto distance = [&](const CaseStrength& c) {
    const double dw = c.water_content > 0 ? std::abs(std::log(c.water_content / water_content)) : 1e9;
    return std::pair{dw, std::abs(c.confining_stress - confining_stress)};
  };
  for (const auto& c : a.cases)
    if (c.bond_removal_fraction == 0.0 && (!pick || distance(c) < distance(*pick))) pick = &c;
  return pick;
}

std::vector<ExperimentAnalysis> analyze_results(const std::filesystem::path& results) {
  std::vector<ExperimentAnalysis> out;
  std::vector<std::filesystem::path> dirs;
  for (const auto& entry : std::filesystem::directory_iterator(results))
    if (entry.is_directory() && entry.path().filename() != "samples") dirs.push_back(entry.path());
  std::sort(dirs.begin(), dirs.end());
  for (const auto& dir : dirs) {
    ExperimentAnalysis a;
    a.experiment = dir.filename().string();
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.path().extension() == ".h5" && entry.path().filename().string().rfind("sigma-", 0) == 0)
        files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      try {
        a.cases.push_back(read_case(f));
      } catch (const std::exception& e) {  // e.g. a run shorter than <d> has no steady state
        a.skipped.push_back(f.filename().string() + ": " + e.what());
      }
    }
    if (a.cases.empty() && a.skipped.empty()) continue;
    // Mohr-Coulomb per water content and method (all bonds kept), over two or more confining stresses.
    struct Points {
      std::vector<double> sigma, tau, load, top;  // top: each case's N / S
    };
    std::map<std::pair<double, int>, Points> groups;
    for (const auto& c : a.cases)
      if (c.bond_removal_fraction == 0.0) {
        Points& g = groups[{c.water_content, c.method}];
        g.sigma.push_back(c.sigma);
        g.top.push_back(c.confining_stress);
        g.tau.push_back(c.tau.mean);
        if (std::find(g.load.begin(), g.load.end(), c.confining_stress) == g.load.end())
          g.load.push_back(c.confining_stress);
      }
    std::vector<double> water, cohesion, cohesion_error, cohesion_dof;
    for (const auto& [key, g] : groups) {
      if (g.load.size() < 2) continue;
      // docs/physics.md, "Mohr-Coulomb": sigma = N/S + the weight above the plane over S, as the paper
      // defines it for its experiments; the fit against N/S alone is kept beside it.
      a.cohesion.push_back({key.first, key.second, fit_line(g.sigma, g.tau), fit_line(g.top, g.tau)});
      water.push_back(key.first);
      cohesion.push_back(a.cohesion.back().fit.intercept);
      cohesion_error.push_back(a.cohesion.back().fit.intercept_error);
      cohesion_dof.push_back(static_cast<double>(a.cohesion.back().fit.points) - 2);
    }
    if (!water.empty()) {
      a.plateau = saturation_plateau(water, cohesion, cohesion_error, cohesion_dof);
      a.saturated_cohesion = a.plateau.value;
      a.largest_cohesion = *std::max_element(cohesion.begin(), cohesion.end());
      a.saturation_water_content = saturation_water_content(water, cohesion);
      a.saturation_within_errors = pendular::saturation_within_errors(water, cohesion, cohesion_error);
      a.saturation_interval = pendular::saturation_interval(water, cohesion, cohesion_error, cohesion_dof, a.plateau);
      a.saturation_interval_largest = pendular::saturation_interval(water, cohesion, cohesion_error, cohesion_dof);
    }
    out.push_back(std::move(a));
  }
  return out;
}

std::optional<MeasuredCohesion> measured_cohesion(const ExperimentAnalysis& a, const MaterialCard& card,
                                                  SaturatedBy saturated) {
  if (a.cohesion.empty()) return std::nullopt;
  const bool largest = saturated == SaturatedBy::largest_c;
  const double saturated_from = largest ? a.saturation_water_content : a.plateau.from_water;
  MeasuredCohesion m;
  const double lines = static_cast<double>(a.cohesion.size());
  double mu_variance = 0;
  std::vector<double> mu_parts, mu_dofs;
  for (const auto& p : a.cohesion) {
    m.mu += p.fit.slope / lines;
    mu_variance += p.fit.slope_error * p.fit.slope_error / (lines * lines);
    mu_parts.push_back(p.fit.slope_error / lines);
    mu_dofs.push_back(static_cast<double>(p.fit.points) - 2);
  }
  if (std::isfinite(mu_variance) && std::all_of(mu_dofs.begin(), mu_dofs.end(), [](double d) { return d > 0; }))
    m.mu_error = std::sqrt(mu_variance), m.mu_dof = welch_satterthwaite_dof(mu_parts, mu_dofs);
  std::vector<double> z;
  for (const auto& c : a.cases) {
    if (c.bond_removal_fraction != 0.0 || c.water_content <= 0.0 || c.water_content < saturated_from) continue;
    z.push_back(c.z_gap + c.z_contact_tensile + c.z_contact_compressive);
    m.z += z.back();
    m.phi += c.solid_fraction;
    ++m.cases;
  }
  if (m.cases == 0) return std::nullopt;
  m.z /= static_cast<double>(m.cases);
  m.phi /= static_cast<double>(m.cases);
  if (z.size() >= 2) {
    double squares = 0;
    for (double v : z) squares += (v - m.z) * (v - m.z);
    const double n = static_cast<double>(z.size());
    m.z_error = std::sqrt(squares / (n - 1) / n), m.z_dof = n - 1;
  }
  m.s = polydispersity_factor(card.sizes);
  m.kappa = kappa_of(card.liquid);
  m.mean_diameter = card.sizes.volume_mean_diameter();
  m.c_th = theoretical_cohesion(m.mu, m.s, m.kappa, m.phi, m.z, m.mean_diameter);  // Eq. cth
  m.c_m = largest ? a.largest_cohesion : a.saturated_cohesion;
  m.c_m_error = a.plateau.standard_error, m.c_m_dof = a.plateau.dof;
  if (largest)
    for (const auto& p : a.cohesion)
      if (p.fit.intercept == a.largest_cohesion)
        m.c_m_error = p.fit.intercept_error, m.c_m_dof = static_cast<double>(p.fit.points) - 2;
  if (m.mu_dof > 0 && m.z_dof > 0 && m.mu != 0 && m.z != 0) {  // c_th is proportional to mu z
    const std::vector<double> parts{m.mu_error / m.mu, m.z_error / m.z};
    m.c_th_error = std::abs(m.c_th) * std::hypot(parts[0], parts[1]);
    m.c_th_dof = welch_satterthwaite_dof(parts, {m.mu_dof, m.z_dof});
  }
  return m;
}

std::optional<MeasuredCohesion> measured_cohesion(const ExperimentAnalysis& a, SaturatedBy saturated) {
  if (a.cases.empty()) return std::nullopt;
  const store::File h5 = store::File::open(a.cases.front().file);
  const MaterialCard card = load_material_card_text(h5.string_attribute("material_card"),
                                                    a.cases.front().file.string() + " (its material card)");
  return measured_cohesion(a, card, saturated);
}

}  // namespace pendular
