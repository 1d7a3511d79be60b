# Issue 36: where the liquid bonds sit during shear under one reading of the paper's redistribution
# (this file: method-2; its siblings in this folder are the other readings). The yield-loci manifest's
# cell, contact law and preparation; w = 0.001, 0.01, 0.049 (below, at and beyond the paper's
# w_m ~ 0.001; Fig. 12's w) at 200, 400, 600 Pa. Not a test. Run every reading with
#   tests/bench/bond-population/run.sh build/pendular quick|paper OUT [SEEDS]
# tests/bench/README.md ("Where the liquid bonds sit") has what they gave.
experiment: bond-population-method-2
paper: "Fig. 12 and Fig. 10(b) (issue 36)"
description: bonds during shear, reading method-2
material: ../../../materials/cards/simulation-mix.yaml
geometry: {diameter: 46 mm, lower_height: 15 mm, upper_sample_height: 10 mm, upper_ring_height: 25 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, tangential: spring, wall_friction: 0}
preparation: {seed: 1, consolidation_stress: 300 Pa, target_solid_fraction: 0.6, time_step: 2 us}
shear: {velocity: 40 mm/s, distance: 5 mm, time_step: 4 us, redistribution: 2}
record: {interval: 0.1 mm}
sweep:
  confining_stress: [200 Pa, 400 Pa, 600 Pa]
  water_content: [0.001, 0.01, 0.049]
checks: []
profiles:
  paper: {}
  quick:
    geometry: {diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
    shear: {distance: 4 mm, velocity: 20 mm/s}
