#pragma once
// The speed/accuracy study (experiments/speed-accuracy.yaml): each scene reduced to tau_m dry and wet
// at one stress, the Coulomb cohesion c and friction mu they imply, its cost, and its change from its
// knob's reference scene; the Pareto front of cost against that change.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pendular {

// The tolerances validation/ holds for c and mu (the checks fig10.c_m, relative, and fig10.mu,
// absolute): a scene is good enough when it moves c and mu by less than them.
struct StudyTolerances {
  double cohesion = 0;  // relative
  double friction = 0;  // absolute
};
StudyTolerances study_tolerances(const std::filesystem::path& references);

struct StudyPoint {
  std::string knob, key, value, scene;
  std::size_t knob_index = 0, value_index = 0;
  bool reference = false, chosen = false;
  double tau_dry = 0, tau_wet = 0, sigma = 0;  // Pa, steady means (tau_m) and the wet case's sigma
  double cohesion = 0, friction = 0;           // c = tau_wet - tau_dry (Pa), mu = tau_dry / sigma_dry
  double cost_seconds = 0;                     // wall time of the dry and the wet shear, summed
  double grains = 0, steps = 0, threads = 1;   // of the wet case
  // Against the knob's reference scene.
  double cohesion_change = 0, tau_change = 0;  // relative
  double friction_change = 0;                  // absolute
  double error = 0;                            // max(|cohesion_change|, |tau_change|)
  bool within = false;                         // |cohesion_change| and |friction_change| within the tolerances
  bool pareto = false;                         // no other point is both cheaper and closer to its reference
};

struct StudyAnalysis {
  std::vector<StudyPoint> points;  // in the order of the study's knobs and values
  StudyTolerances tolerances;
  std::vector<std::string> skipped;  // scenes that could not be reduced, with why
};

// The reference scene of the point's knob (its first value), or null when that scene did not run.
const StudyPoint* knob_reference(const std::vector<StudyPoint>& points, const StudyPoint& point);

// Null when the study has not run (no study.h5 under `study_directory`).
std::optional<StudyAnalysis> analyze_study(const std::filesystem::path& study_directory,
                                           const StudyTolerances& tolerances);

// For each point, whether no other is at most as costly and at most as wrong, and better in one.
std::vector<bool> pareto_front(const std::vector<double>& cost, const std::vector<double>& error);

}  // namespace pendular
