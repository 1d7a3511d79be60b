# A malformed manifest for the bad-input catalogue (a copy of tests/lab/tiny-shear.yaml with one fault):
# 1 mm beads of one size cannot be placed at random at 0.35 (the random fill of equal spheres jams near 0.3).
experiment: bad-manifest
paper: "test"
material: ../../../materials/cards/gb3.yaml
geometry: {diameter: 14 mm, lower_height: 5 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, wall_friction: 0.4}
preparation: {seed: 3, consolidation_stress: 300 Pa, time_step: 2 us, max_consolidation_time: 50 ms, placement: random}
shear: {velocity: 20 mm/s, distance: 1.5 mm, time_step: 2 us, redistribution: 1}
record: {interval: 0.05 mm, snapshots: [1 mm]}
sweep: {confining_stress: [300 Pa], water_content: [0.01]}
profiles:
  quick: {}
  paper: {}
