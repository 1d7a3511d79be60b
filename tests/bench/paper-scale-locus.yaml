# The paper's 46 mm cell (16,730 grains) with the default (spring) tangential law and the free lid:
# dry and w = 0.01 over three confining stresses, for the Mohr-Coulomb slope mu (paper: 0.48) and
# the intercept c at w = 0.01 (the paper's c(w) has saturated there: c_m = 120 Pa). Two savings
# against experiments/yield-loci.yaml's base (its paper profile then; 2026-12-18), to fit a session: dt = 2 us instead of 1 us and
# 3 mm of shear instead of 5 (the steady state starts at about <d> = 1.65 mm). Not part of the
# reproduction (about 45 minutes on two cores); run it with
#   build/pendular run tests/bench/paper-scale-locus.yaml --profile paper --out DIR --jobs 2
#   build/pendular analyze DIR
# tests/bench/README.md ("The paper's scale with the spring law") has what it gave.
experiment: paper-scale-locus
paper: "Fig. 10 at full scale, dry and w = 0.01 (workbench)"
description: 6 shear runs, the paper's cell, dt 2 us, 3 mm
material: ../../materials/cards/simulation-mix.yaml
geometry: {diameter: 46 mm, lower_height: 15 mm, upper_sample_height: 10 mm, upper_ring_height: 25 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, wall_friction: 0.4, tangential: spring}
preparation: {seed: 1, consolidation_stress: 300 Pa, target_solid_fraction: 0.6, time_step: 2 us}
shear: {velocity: 20 mm/s, distance: 3 mm, time_step: 2 us, redistribution: 1}
record: {interval: 0.02 mm}
sweep:
  confining_stress: [200 Pa, 400 Pa, 600 Pa]
  water_content: [0, 0.01]
checks: []
profiles:
  paper: {}
