# A second realization of tests/bench/tangential-rate-spring.yaml (another sample: seed 2), from
# 5 to 40 mm/s, to tell the spring law's rate dependence from the scatter of one trajectory. Not a test
# (about 5 minutes on two cores). Run with
#   build/pendular run tests/bench/tangential-rate-spring-seed2.yaml --profile paper --out results-rate-spring-seed2 --jobs 2
#   build/pendular reproduce --report-only --out results-rate-spring-seed2
# and tests/bench/README.md ("Tangential law against shear velocity") has what it gave.
experiment: tangential-rate-spring-seed2
kind: speed-accuracy
paper: "tangential law against shear velocity (workbench)"
description: shear velocity with the spring law, c and tau_m
material: ../../materials/cards/simulation-mix.yaml
geometry: {diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, wall_friction: 0.4, tangential: spring}
preparation: {seed: 2, consolidation_stress: 300 Pa, target_solid_fraction: 0.6, time_step: 2 us, skin: 0.05}
shear: {velocity: 20 mm/s, distance: 4 mm, time_step: 2 us, redistribution: 1}
record: {interval: 0.02 mm}
sweep: {confining_stress: [300 Pa], water_content: [0, 0.01]}
study:
  knobs:
    - {name: shear velocity, key: shear.velocity, values: [5 mm/s, 10 mm/s, 20 mm/s, 40 mm/s]}
profiles:
  paper: {}
