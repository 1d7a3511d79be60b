# Is tau_m rate-independent with the viscous tangential law (docs/physics.md, "Tangential force")? The quick
# profile's cell (20 mm, 300 Pa), dry and wet (w = 0.01: c = tau_m(wet) - tau_m(dry)), sheared at
# 2.5, 5, 10, 20 and 40 mm/s (I = 7.6e-4 to 1.2e-2 at 300 Pa). The issue's goal for the default law:
# tau_m and c move by less than 10 % when v is divided by four. Not a test (about 15 minutes on two
# cores); the first value is the reference the others are compared with. Run with
#   build/pendular run tests/bench/tangential-rate-viscous.yaml --profile paper --out results-rate-viscous --jobs 2
#   build/pendular reproduce --report-only --out results-rate-viscous
# and tests/bench/README.md ("Tangential law against shear velocity") has what it gave.
experiment: tangential-rate-viscous
kind: speed-accuracy
paper: "tangential law against shear velocity (workbench)"
description: shear velocity with the viscous law, c and tau_m
material: ../../materials/cards/simulation-mix.yaml
geometry: {diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, wall_friction: 0.4, tangential: viscous}
preparation: {seed: 1, consolidation_stress: 300 Pa, target_solid_fraction: 0.6, time_step: 2 us, skin: 0.05}
shear: {velocity: 20 mm/s, distance: 4 mm, time_step: 2 us, redistribution: 1}
record: {interval: 0.02 mm}
sweep: {confining_stress: [300 Pa], water_content: [0, 0.01]}
study:
  knobs:
    - {name: shear velocity, key: shear.velocity, values: [2.5 mm/s, 5 mm/s, 10 mm/s, 20 mm/s, 40 mm/s]}
profiles:
  paper: {}
