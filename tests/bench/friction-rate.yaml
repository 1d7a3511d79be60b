# Is the velocity dependence of tau_m that experiments/speed-accuracy.yaml measures the regularized
# friction's? The same base scene with gamma_t = 4 gamma_n (PHYSICS.md's default is gamma_t = gamma_n),
# its shear velocity from 1 to 40 mm/s, and gamma_t / gamma_n from 8 to 1 at 20 mm/s. Not part of the
# reproduction: run it with
#   build/pendular run tests/bench/friction-rate.yaml --profile paper --out results-friction --jobs 2
#   build/pendular reproduce --report-only --out results-friction
# (about 25 minutes on two cores); tests/bench/README.md has what it showed.
experiment: friction-rate
kind: speed-accuracy
paper: "friction regularization against shear velocity (workbench)"
description: shear velocity and gamma_t / gamma_n, c and tau_m
material: ../../materials/cards/simulation-mix.yaml
geometry: {diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, wall_friction: 0.4, tangential_damping_ratio: 4}
preparation: {seed: 1, consolidation_stress: 300 Pa, target_solid_fraction: 0.6, time_step: 2 us, skin: 0.05}
shear: {velocity: 20 mm/s, distance: 4 mm, time_step: 2 us, redistribution: 1}
record: {interval: 0.02 mm}
sweep: {confining_stress: [300 Pa], water_content: [0, 0.01]}
study:
  knobs:
    - {name: shear velocity, key: shear.velocity, values: [1 mm/s, 3.3 mm/s, 10 mm/s, 20 mm/s, 40 mm/s]}
    - {name: tangential damping, key: contact.tangential_damping_ratio, values: [8, 4, 2, 1]}
profiles:
  paper: {}
