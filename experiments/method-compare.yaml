# The text's check: redistribution method 1 and method 2 give nearly identical results, on one case.
experiment: method-compare
paper: "Simulations, liquid redistribution (text)"
description: method 1 versus method 2 at w = 0.01, 300 Pa
material: ../materials/cards/simulation-mix.yaml
geometry:                      # the paper's cell
  diameter: 46 mm
  lower_height: 15 mm
  upper_sample_height: 10 mm
  upper_ring_height: 25 mm
contact:
  normal_stiffness: 1000 N/m   # paper
  restitution: 0.3             # docs/physics.md default (the paper: "adjusted")
  tangential: spring           # static friction (docs/physics.md, "Tangential force"); viscous: the paper read literally
  wall_friction: 0             # not given by the paper; smooth walls give its mu = 0.48 (tests/bench/README.md)
preparation:
  seed: 1
  consolidation_stress: 300 Pa
  target_solid_fraction: 0.6
  time_step: 1 us              # paper
shear:
  velocity: 20 mm/s            # not given by the paper: I = 6e-3 at 300 Pa (quasi-static range)
  distance: 5 mm               # three mean diameters: steady state from about one
  time_step: 1 us
  redistribution: 1            # the paper's default
record:
  interval: 0.02 mm
  snapshots: [1.65 mm, 5 mm]
sweep:
  confining_stress: [300 Pa]
  water_content: [0.01]
  redistribution: [1, 2]
checks: [text.methods_nearly_identical]
profiles:
  paper:                       # the paper's cell with the savings experiments/speed-accuracy.yaml chose at its scale
    preparation: {time_step: 2 us}
    shear: {time_step: 4 us, velocity: 40 mm/s}
  quick:                       # chosen by experiments/speed-accuracy.yaml (why: tests/bench/README.md)
    geometry: {diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
    preparation: {time_step: 2 us}
    shear: {distance: 4 mm, time_step: 4 us}
    record: {interval: 0.1 mm, snapshots: [1.65 mm, 4 mm]}
  test:
    geometry: {diameter: 14 mm, lower_height: 5 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
    preparation: {time_step: 2 us, max_consolidation_time: 50 ms}
    shear: {distance: 2 mm, time_step: 2 us}
    record: {interval: 0.05 mm, snapshots: [2 mm]}
