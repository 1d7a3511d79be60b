# tests/bench/paper-scale-locus.yaml with frictionless walls (rings, floor and lid:
# contact.wall_friction 0; the paper gives no wall friction, the manifests use 0.4): how much of the
# slope is the walls'. Not part of the reproduction (about 20 minutes on two cores); run it with
#   build/pendular run tests/bench/paper-scale-smooth-walls.yaml --profile paper --out DIR --jobs 2
#   build/pendular analyze DIR
# tests/bench/README.md ("The paper's scale with the spring law") has what it gave.
experiment: paper-scale-smooth-walls
paper: "Fig. 10 at full scale, dry and w = 0.01, frictionless walls (workbench)"
description: 6 shear runs, the paper's cell with frictionless walls, dt 2 us, 3 mm
material: ../../materials/cards/simulation-mix.yaml
geometry: {diameter: 46 mm, lower_height: 15 mm, upper_sample_height: 10 mm, upper_ring_height: 25 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, wall_friction: 0, tangential: spring}
preparation: {seed: 1, consolidation_stress: 300 Pa, target_solid_fraction: 0.6, time_step: 2 us}
shear: {velocity: 20 mm/s, distance: 3 mm, time_step: 2 us, redistribution: 1}
record: {interval: 0.02 mm}
sweep:
  confining_stress: [200 Pa, 400 Pa, 600 Pa]
  water_content: [0, 0.01]
checks: []
profiles:
  paper: {}
