# Issue 36 item 5: what the free choice of the grain-wall friction does to the yield loci. The paper
# gives no wall friction; the manifests use 0 (smooth walls). This file is
# tests/bench/bond-population/all-pairs.yaml (the same cell, sample and sweep: w = 0.001, 0.01, 0.049
# at 200/400/600 Pa) with contact.wall_friction 0.4, the grains' own; that file's runs are the
# smooth-wall side. Not a test. Run with
#   tests/bench/bond-population/run.sh build/pendular paper OUT "1" all-pairs   (smooth walls)
#   build/pendular run tests/bench/wall-friction/wall-0.4.yaml --profile paper --out OUT2 --jobs 2
#   build/pendular analyze OUT2
# tests/bench/README.md ("The walls' friction") has what they gave.
experiment: wall-friction-0.4
paper: "Fig. 10 (issue 36 item 5: the walls' friction)"
description: yield loci with grain-wall friction 0.4 (issue 36 item 5)
material: ../../../materials/cards/simulation-mix.yaml
geometry: {diameter: 46 mm, lower_height: 15 mm, upper_sample_height: 10 mm, upper_ring_height: 25 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, tangential: spring, wall_friction: 0.4}
preparation: {seed: 1, consolidation_stress: 300 Pa, target_solid_fraction: 0.6, time_step: 2 us}
shear: {velocity: 40 mm/s, distance: 5 mm, time_step: 4 us, redistribution: 1}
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
