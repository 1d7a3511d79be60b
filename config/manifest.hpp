#pragma once
// Experiment manifests (experiments/*.yaml): what one paper test runs, under a profile.
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "config/card.hpp"
#include "engine/scenes/shear_cell.hpp"

namespace pendular {

// What a manifest runs: shear tests in the cell, the capillary law alone (Fig. 8), or the bond
// attribution on a prepared dry sample over a range of water contents (Fig. 16).
enum class ManifestKind { shear, capillary_law, bond_attribution, analysis, stability, speed_accuracy };

// The stability map: the same short wet shear at shear time steps of factor x the stability guide,
// for each redistribution method, each run classed stable, inaccurate or failed.
struct StabilitySpec {
  std::vector<double> time_step_factors;  // of the guide, ascending; the smallest is the reference
  double tau_bound = 0.2;                 // relative change of mean tau beyond which a run is inaccurate
  double energy_bound = 10;               // mean kinetic energy over the reference's beyond which too
};

// An analysis row of docs/experiments.md (coordination, force-pdf, force-network, fabric, cohesion-model):
// it runs nothing of its own but says which stored runs of another experiment the report and the
// checks read, and how.
struct AnalysisSpec {
  std::string of;                 // the experiment whose runs are analysed, e.g. "yield-loci"
  double water_content = NAN;     // the run used: nearest water content (on a log scale) ...
  double confining_stress = NAN;  // ... then nearest confining stress, Pa; NaN: every run
  double slab_diameters = 2;      // force-network: thickness of the vertical layer, in mean diameters
  double weak_fraction = 1;       // force-network: bonds below this fraction of the mean force left out
  // capillary-reference: the grid of the closed form's error map against the Young-Laplace bridge
  // (docs/capillary-reference.md); empty unless the manifest has a `young_laplace` section.
  std::vector<double> radius_ratios, volumes, contact_angles, gap_fractions;  // R2/R1, V/R2^3, rad, of rupture
};

// The speed/accuracy study: the manifest's own shear scene (the base) with one knob at a time set to
// each of its values. A knob is any manifest key ("shear.time_step"); its first value is the
// reference (the most expensive, taken as the most accurate) that the others are compared with.
struct StudyKnob {
  std::string name;                 // e.g. "time step"
  std::string key;                  // dotted manifest key, e.g. "shear.time_step"
  std::vector<std::string> values;  // as written, with their units
  // Keys set together with the knob, one value per knob value (e.g. the time steps that keep their
  // fraction of the guide as the stiffness changes).
  std::vector<std::pair<std::string, std::vector<std::string>>> with;
  std::string chosen;  // the value the quick profile uses; empty when the knob is not chosen
};

struct StudySpec {
  std::vector<StudyKnob> knobs;
};

// One scene of the study: a shear manifest of its own, stored under speed-accuracy/<slug>/.
struct StudySetting {
  std::string slug;                 // directory name, "base" for the unchanged scene
  std::vector<std::size_t> knobs;   // (knob, value) pairs this scene stands for: knob index ...
  std::vector<std::size_t> values;  // ... and value index
  // Every knob at its chosen value together (what the quick profile runs), compared with the base;
  // present when some chosen value differs from the base's. Its own knobs/values list is empty.
  bool combined = false;
};

struct CapillaryCurves {
  double radius_1 = 0, radius_2 = 0;  // m
  std::vector<double> volumes;        // m^3
  double gap_from = 0, gap_to = 0;    // m
  std::size_t gap_count = 0;
};

struct Manifest {
  std::string file;
  ManifestKind kind = ManifestKind::shear;
  CapillaryCurves capillary;  // capillary_law only
  std::string experiment;     // id, e.g. "stress-strain"
  std::string paper;          // figure or table reproduced
  std::string description;
  std::string profile;  // "quick" or "paper"
  // false: the manifest names no profiles, and its own values run under whichever was asked for.
  bool defines_profiles = true;
  MaterialCard material;
  PreparationSpec preparation;             // water_content and consolidation set per case
  ShearSpec shear;                         // confining_stress set per case
  std::vector<double> confining_stresses;  // Pa
  std::vector<double> water_contents;
  std::vector<Redistribution> methods;         // default: the shear section's
  std::vector<double> bond_removal_fractions;  // default: the shear section's
  std::vector<std::string> checks;             // references into validation/
  std::string resolved_yaml;                   // the manifest after the profile's overrides
  std::string case_inputs_yaml;                // what shapes its cases (see case_inputs)
  AnalysisSpec analysis;                       // analysis only
  StabilitySpec stability;                     // stability only
  StudySpec study;                             // speed_accuracy only
  std::string study_base_yaml;                 // speed_accuracy only: the resolved base scene, without `study`
  double time_step_guide = 0;                  // s, docs/physics.md's guide for the card's smallest pair
};

struct ShearCase {
  std::string id;  // e.g. "sigma-300Pa_w-0.01", with "_method-2" or "_removed-0.5" when swept
  double confining_stress = 0;
  double water_content = 0;
  Redistribution method = Redistribution::global;
  double bond_removal_fraction = 0;
};

// A resolved manifest less what does not shape any one of its cases: its wording (paper,
// description), its checks, its material card's path (the card's text is compared instead) and the
// swept stresses and water contents (each case is compared on its own). Two manifests that agree on
// this run the same case for the same stress and water content, so a stored case serves both.
std::string case_inputs(const std::string& resolved_yaml);

// Loads, merges the profile's overrides into the base, and checks every value; throws
// config::ConfigError naming file, line, key and what was expected.
Manifest load_manifest(const std::filesystem::path& file, const std::string& profile);

// The analysis manifests (kind: analysis) of a directory, by experiment id.
// With the profile's overrides (the capillary reference's grid differs per profile).
std::map<std::string, AnalysisSpec> load_analysis_manifests(const std::filesystem::path& directory,
                                                            const std::string& profile = "paper");

std::vector<ShearCase> expand_cases(const Manifest& manifest);

// The study's distinct scenes (a knob value equal to the base's is the base scene, run once; the
// chosen combination last, slug "chosen", when it is not one of the others), and the shear manifest
// of one of them, its experiment id "<study>/<slug>".
std::vector<StudySetting> expand_study(const Manifest& study);
Manifest study_setting_manifest(const Manifest& study, const StudySetting& setting);

// Grains of the sample a manifest prepares (its `grains`, or the count that fills the cell at the
// target solid fraction).
double estimated_grains(const Manifest& manifest);
// The work a manifest asks for, in grain-steps, for progress estimates: each case's shear steps
// (distance / velocity + max_relax_time, over dt) and each sample's preparation (counted as 0.2 s
// of simulated time: deposition and consolidation usually end well before their limits), times
// the grains. Reused results count too; the rate that turns it into seconds is measured.
double estimated_work(const Manifest& manifest);
// Its parts: a case's shear steps, a sample's preparation steps (0.2 s of simulated time) and a
// stability map's steps (every time step factor and method). A shear's relaxation counts at its
// longest (max_relax_time: a bound), or at relax_time, the load's ramp (what it usually takes, for
// predictions of wall time: experiments/plan.hpp).
double estimated_shear_steps(const ShearSpec& spec, bool longest_relaxation = true);
double estimated_preparation_steps(const Manifest& manifest);
double estimated_stability_steps(const Manifest& manifest, bool longest_relaxation = true);

}  // namespace pendular
