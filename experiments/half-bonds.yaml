# Fig. 17: the same wet sample (w as in Fig. 9) with all its bonds and with half of them removed at
# random (same water, kept on the grains as free liquid), and the dry sample, at 300 Pa. The paper ran
# this with redistribution method 2, which lets the free liquid form new bonds at contacts.
experiment: half-bonds
paper: "Fig. 17"
description: dry, wet, and wet with half the bonds removed, method 2, 300 Pa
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
  redistribution: 2            # the paper used method 2 for Fig. 17
record:
  interval: 0.02 mm
  snapshots: [1.65 mm, 5 mm]
sweep:
  confining_stress: [300 Pa]
  water_content: [0, 0.01]
  bond_removal_fraction: [0, 0.5]
checks: [fig17.initial_half, fig17.recovers]
profiles:
  paper:                       # the paper's cell with the savings experiments/speed-accuracy.yaml chose at its scale
    preparation: {time_step: 2 us}
    shear: {time_step: 4 us, velocity: 40 mm/s}
  quick:                       # chosen by experiments/speed-accuracy.yaml (why: tests/bench/README.md)
    geometry: {diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
    preparation: {time_step: 2 us}
    shear: {distance: 4 mm, time_step: 4 us}
    record: {snapshots: [1.65 mm, 4 mm]}
  test:
    geometry: {diameter: 14 mm, lower_height: 5 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
    preparation: {time_step: 2 us, max_consolidation_time: 50 ms}
    shear: {distance: 2 mm, time_step: 2 us}
    record: {interval: 0.05 mm, snapshots: [2 mm]}
