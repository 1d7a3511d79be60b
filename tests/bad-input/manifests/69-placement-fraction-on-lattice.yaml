# A malformed manifest for the bad-input catalogue (a copy of tests/lab/tiny-shear.yaml with one fault):
# the lattice's spacing is fixed, so a random placement's density given with it would be ignored.
experiment: bad-manifest
paper: "test"
material: ../../../materials/cards/gb3.yaml
geometry: {diameter: 14 mm, lower_height: 5 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, wall_friction: 0.4}
preparation:
  seed: 3
  consolidation_stress: 300 Pa
  time_step: 2 us
  max_consolidation_time: 50 ms
  placement: lattice
  placement_solid_fraction: 0.3
shear: {velocity: 20 mm/s, distance: 1.5 mm, time_step: 2 us, redistribution: 1}
record: {interval: 0.05 mm, snapshots: [1 mm]}
sweep: {confining_stress: [300 Pa], water_content: [0.01]}
profiles:
  quick: {}
  paper: {}
