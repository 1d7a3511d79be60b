# Issue 36 item 4: what the spring law's tangential damping does to tau_m and mu. This file:
# contact.tangential_damping_ratio = 0.79 (zeta_t = 1, critical; docs/physics.md, "Tangential force"); its siblings
# in this folder take the other ratios. The quick profile's yield-loci cell and settings, dry and at
# w = 0.01, 200/400/600 Pa. Not a test. Run them all with
#   for f in tests/bench/tangential-damping/*.yaml; do build/pendular run $f --profile quick --out DIR --jobs 2; done
#   build/pendular analyze DIR
# tests/bench/README.md ("The tangential damping ratio") has what they gave.
experiment: tangential-damping-0.79
paper: "Fig. 10 (issue 36 item 4)"
description: yield loci, tangential damping ratio 0.79
material: ../../../materials/cards/simulation-mix.yaml
geometry: {diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, tangential: spring, tangential_damping_ratio: 0.79, wall_friction: 0}
preparation: {seed: 1, consolidation_stress: 300 Pa, target_solid_fraction: 0.6, time_step: 2 us}
shear: {velocity: 20 mm/s, distance: 4 mm, time_step: 4 us, redistribution: 1}
record: {interval: 0.1 mm}
sweep:
  confining_stress: [200 Pa, 400 Pa, 600 Pa]
  water_content: [0, 0.01]
checks: []
profiles:
  quick: {}
