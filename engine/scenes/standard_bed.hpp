#pragma once
// The standard benchmark scene (issue "engine core"): polydisperse spheres of the simulation mix
// settled under gravity in a square box with walls, then timed at the paper's time step.
#include <array>
#include <cstdint>

#include "engine/scenes/deposition.hpp"
#include "engine/scenes/size_distribution.hpp"
#include "engine/simulation.hpp"

namespace pendular {

struct StandardBedSpec {
  std::size_t particles = 10000;
  double box_side = 46e-3;   // m, the paper's cell diameter as a square
  double density = 2500;     // kg/m^3
  ContactLawParameters law;  // k_n 1e3 N/m, e_n 0.3, mu 0.4, the spring law
  // 1, 1.5 and 2 mm at 20/30/50 % by volume.
  SizeDistribution mix{{{1.0e-3, 0.2}, {1.5e-3, 0.3}, {2.0e-3, 0.5}}, FractionBasis::volume};
  std::uint64_t seed = 1;
  double placement_solid_fraction = 0.35;  // how loosely grains are dropped
  double time_step = 1e-6;                 // s, the timed phase (paper)
  double skin_fraction = 0.02;             // Verlet skin over the mean diameter (tuned: tests/bench/README.md)
  // Settling only: a time step at this fraction of the stability guide, and a drag capping the fall
  // speed at g / settle_drag (about 0.2 m/s) so that impacts stay well inside the overlap bound.
  double settle_time_step_fraction = 0.5;
  double settle_drag = 50.0;  // 1/s
  // The bed is only timed, so it counts as settled once grains creep at about 2 mm/s: over a timed
  // run of 5 ms they move 10 um, a sixth of the skin (see SettleSettings on creep).
  SettleSettings settle{1e-4, 2.0, 1e-3};
};

struct Scene {
  Particles particles;
  InteractionTable interactions;
  std::vector<Wall> walls;
  SimulationSettings settings;
};

// Grains placed at random without overlap above the floor, at rest; settings for the timed phase.
// Without `place_grains` only the walls, law and settings are made (for a bed loaded from a cache).
Scene make_standard_bed(const StandardBedSpec& spec, bool place_grains = true);

// Settles the scene (dt and drag for settling, restored afterwards) and returns the report.
SettleReport settle_standard_bed(Scene& scene, const StandardBedSpec& spec, const SettleProgress& progress = {});

}  // namespace pendular
