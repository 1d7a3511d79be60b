# The contact-law issue's rate criterion, measured over five samples rather than one trajectory:
# with the default spring law, do tau_m (dry, wet) and c = tau_m(wet) - tau_m(dry) move by less
# than 10 % when the shear velocity is divided by four? The quick profile's cell and settings
# exactly (20 mm cell, smooth walls, prepared at dt = 2 us, 4 mm of shear at dt = 4 us), 300 Pa,
# dry and w = 0.01, at 5, 10, 20 and 40 mm/s. This is seed 1; the script below runs it with seeds
# 1 to 5 (five prepared samples). Not a test (about 10 minutes on two cores for the five). Run with
#   tests/bench/rate_seeds.sh build/pendular DIR
# which runs the five into DIR/seedN and prints the table tests/bench/README.md quotes
# ("The rate criterion over five samples").
experiment: tangential-rate-seeds
kind: speed-accuracy
paper: "tangential law against shear velocity (workbench)"
description: shear velocity with the spring law over five samples, c and tau_m
material: ../../materials/cards/simulation-mix.yaml
geometry: {diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, wall_friction: 0, tangential: spring}
preparation: {seed: 1, consolidation_stress: 300 Pa, target_solid_fraction: 0.6, time_step: 2 us}
shear: {velocity: 20 mm/s, distance: 4 mm, time_step: 4 us, redistribution: 1}
record: {interval: 0.1 mm}
sweep: {confining_stress: [300 Pa], water_content: [0, 0.01]}
study:
  knobs:
    - {name: shear velocity, key: shear.velocity, values: [5 mm/s, 10 mm/s, 20 mm/s, 40 mm/s]}
profiles:
  paper: {}
