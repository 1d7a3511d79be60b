#include "validation/speed_accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "config/config.hpp"
#include "store/experiment_layouts.hpp"
#include "store/hdf5_file.hpp"
#include "validation/results_analysis.hpp"

namespace pendular {

StudyTolerances study_tolerances(const std::filesystem::path& references) {
  config::Section root = config::Section::load_file(references);
  StudyTolerances t;
  bool cohesion = false, friction = false;
  for (config::Section entry : root.sections("references")) {
    const std::string id = entry.text("id");
    if (id == "fig10.c_m") t.cohesion = entry.number("tolerance"), cohesion = true;
    if (id == "fig10.mu") t.friction = entry.number("tolerance"), friction = true;
  }
  if (!cohesion || !friction)
    throw config::ConfigError(references.string(), 0, "references",
                              "the speed/accuracy study needs the checks fig10.c_m and fig10.mu for its tolerances");
  return t;
}

std::vector<bool> pareto_front(const std::vector<double>& cost, const std::vector<double>& error) {
  std::vector<bool> front(cost.size(), true);
  for (std::size_t i = 0; i < cost.size(); ++i)
    for (std::size_t j = 0; j < cost.size() && front[i]; ++j)
      if (j != i && cost[j] <= cost[i] && error[j] <= error[i] && (cost[j] < cost[i] || error[j] < error[i]))
        front[i] = false;
  return front;
}

const StudyPoint* knob_reference(const std::vector<StudyPoint>& points, const StudyPoint& point) {
  for (const auto& q : points)
    if (q.knob_index == point.knob_index && q.reference) return &q;
  return nullptr;
}

std::optional<StudyAnalysis> analyze_study(const std::filesystem::path& dir, const StudyTolerances& tolerances) {
  const auto index = dir / store::study_index_file;
  if (!std::filesystem::exists(index)) return std::nullopt;
  StudyAnalysis out;
  out.tolerances = tolerances;
  const store::File h5 = store::File::open(index);
  const std::vector<store::StudyEntry> entries = store::read_study_entries(h5);
  // Each scene's reduction, once (the base scene stands for one value of every knob).
  struct Scene {
    bool ok = false;
    double tau_dry = 0, tau_wet = 0, sigma = 0, sigma_dry = 0, cost = 0, grains = 0, steps = 0, threads = 1;
  };
  std::map<std::string, Scene> scenes;
  auto scene = [&](const std::string& slug) -> const Scene& {
    auto it = scenes.find(slug);
    if (it != scenes.end()) return it->second;
    Scene s;
    try {
      const CaseStrength* dry = nullptr;
      std::vector<CaseStrength> cases;
      // The scene's folder is named in study.h5: it must be one plain name inside the study's folder.
      if (!config::is_plain_name(slug))
        throw std::runtime_error("study.h5 names a scene folder that is not a plain name inside " + dir.string());
      if (!std::filesystem::is_directory(dir / slug))
        throw std::runtime_error("no case file: both cases stopped on a fault (the run log says why) or have not run");
      for (const auto& e : std::filesystem::directory_iterator(dir / slug))
        if (e.path().extension() == ".h5" && e.path().filename().string().rfind("sigma-", 0) == 0)
          cases.push_back(read_case(e.path()));
      const CaseStrength* wet = nullptr;
      for (const auto& c : cases) (c.water_content == 0.0 ? dry : wet) = &c;
      if (!dry || !wet)
        throw std::runtime_error("expected a dry and a wet case, found " + std::to_string(cases.size()) +
                                 " case file(s): the other stopped on a fault (the run log says why) or has not run");
      s.tau_dry = dry->tau.mean;
      s.tau_wet = wet->tau.mean;
      s.sigma = wet->sigma;
      s.sigma_dry = dry->sigma;
      for (const auto* c : {dry, wet}) {
        s.cost += c->wall_time;
        s.grains = c->grains;
        s.steps = c->steps;
        s.threads = c->threads;
      }
      s.ok = true;
    } catch (const std::exception& e) {
      out.skipped.push_back(slug + ": " + e.what());
    }
    return scenes[slug] = s;
  };
  for (const store::StudyEntry& e : entries) {
    StudyPoint p;
    p.knob = e.knob;
    p.key = e.key;
    p.value = e.value;
    p.scene = e.scene;
    p.knob_index = e.knob_index;
    p.value_index = e.value_index;
    p.reference = e.reference;
    p.chosen = e.chosen;
    const Scene& s = scene(p.scene);
    if (!s.ok) continue;
    p.tau_dry = s.tau_dry;
    p.tau_wet = s.tau_wet;
    p.sigma = s.sigma;
    // Parallel wet and dry lines (mu independent of w, Table II): their gap at one stress is c.
    p.cohesion = s.tau_wet - s.tau_dry;
    p.friction = s.tau_dry / s.sigma_dry;  // a cohesionless line through the origin
    p.cost_seconds = s.cost;
    p.grains = s.grains;
    p.steps = s.steps;
    p.threads = s.threads;
    out.points.push_back(p);
  }
  // Sorted by knob and value in the index's order of scenes; the reference is value 0.
  std::sort(out.points.begin(), out.points.end(), [](const StudyPoint& a, const StudyPoint& b) {
    return a.knob_index != b.knob_index ? a.knob_index < b.knob_index : a.value_index < b.value_index;
  });
  std::vector<double> cost, error;
  for (auto& p : out.points) {
    const StudyPoint* ref = knob_reference(out.points, p);
    if (!ref) {
      p.error = NAN;  // the reference scene failed: nothing to compare with
      continue;
    }
    p.cohesion_change = (p.cohesion - ref->cohesion) / ref->cohesion;
    p.tau_change = (p.tau_wet - ref->tau_wet) / ref->tau_wet;
    p.friction_change = p.friction - ref->friction;
    p.error = std::max(std::abs(p.cohesion_change), std::abs(p.tau_change));
    p.within = std::abs(p.cohesion_change) <= tolerances.cohesion && std::abs(p.friction_change) <= tolerances.friction;
  }
  for (const auto& p : out.points) {
    cost.push_back(p.cost_seconds);
    error.push_back(std::isnan(p.error) ? INFINITY : p.error);
  }
  const auto front = pareto_front(cost, error);
  for (std::size_t k = 0; k < out.points.size(); ++k) out.points[k].pareto = front[k];
  return out;
}

}  // namespace pendular
