# Does a dry, cohesionless packing give a cohesionless yield locus? The quick profile's cell (20 mm),
# dry, at 200, 400 and 600 Pa, sheared 8 mm at 20 mm/s (twice the quick profile's 4 mm, so that the
# steady-state means carry a small standard error): the Mohr-Coulomb intercept must lie within 15 Pa
# plus its standard error of zero, with a standard error under 25 Pa (the contact-law issue's
# criterion). Not a test (about 4 minutes on two cores). Run with
#   build/pendular run tests/bench/dry-locus.yaml --profile paper --out DIR --jobs 2
#   build/pendular analyze DIR
# tests/bench/README.md ("A dry yield locus") has what it gave.
experiment: dry-locus
paper: "Fig. 10's dry line (workbench)"
description: 3 dry shear runs in the quick cell, 8 mm
material: ../../materials/cards/simulation-mix.yaml
geometry: {diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, wall_friction: 0.4}
preparation: {seed: 3, consolidation_stress: 300 Pa, target_solid_fraction: 0.6, time_step: 2 us}
shear: {velocity: 20 mm/s, distance: 8 mm, time_step: 2 us, redistribution: 1}
record: {interval: 0.02 mm}
sweep:
  confining_stress: [200 Pa, 400 Pa, 600 Pa]
  water_content: [0]
checks: []
profiles:
  paper: {}
