# The viscous tangential law (docs/physics.md, "Tangential force", law 2) against shear velocity, and
# its one parameter eta (gamma_t = eta (2/7) m_eff / dt) at 20 mm/s: how much of the rate dependence
# of tau_m is the law's. Not part of the reproduction: run it with
#   build/pendular run tests/bench/friction-rate.yaml --profile paper --out results-friction --jobs 2
#   build/pendular reproduce --report-only --out results-friction
# tests/bench/README.md has what it showed; tests/bench/tangential-rate-*.yaml compare the two laws.
experiment: friction-rate
kind: speed-accuracy
paper: "viscous friction against shear velocity (workbench)"
description: shear velocity and eta of the viscous law, c and tau_m
material: ../../materials/cards/simulation-mix.yaml
geometry: {diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, wall_friction: 0.4, tangential: viscous, viscous_fraction: 0.5}
preparation: {seed: 1, consolidation_stress: 300 Pa, target_solid_fraction: 0.6, time_step: 2 us, skin: 0.05}
shear: {velocity: 20 mm/s, distance: 4 mm, time_step: 2 us, redistribution: 1}
record: {interval: 0.02 mm}
sweep: {confining_stress: [300 Pa], water_content: [0, 0.01]}
study:
  knobs:
    - {name: shear velocity, key: shear.velocity, values: [1 mm/s, 3.3 mm/s, 10 mm/s, 20 mm/s, 40 mm/s]}
    - {name: viscous fraction, key: contact.viscous_fraction, values: [1, 0.5, 0.25, 0.1]}
profiles:
  paper: {}
