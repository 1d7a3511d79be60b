# Fig. 10: yield loci tau_m(sigma) from 3 confining stresses x 7 water contents = 21 shear runs; the
# Mohr-Coulomb fit per water content gives c(w) and its saturation c_m. The paper states neither its
# stresses nor its water contents: the stresses span the experiments' 200-800 Pa range, the water
# contents bracket the paper's saturation at w_m ~ 0.001, include the w = 0.02 of Fig. 14 and reach the pendular range's end.
# Figs. 12 (coordination) and 13 (force PDF) are analyses of these runs.
experiment: yield-loci
paper: "Fig. 10 (and Figs. 12, 13)"
description: 21 shear runs, 3 confining stresses x 7 water contents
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
  snapshots: [1.65 mm, 2.5 mm, 3.3 mm, 4.1 mm, 5 mm]   # every one is fitted: Fig. 13 "robust during shear"
sweep:
  confining_stress: [200 Pa, 400 Pa, 600 Pa]
  # the paper does not list Fig. 10's: from the smallest the attribution resolves to the end of the
  # pendular range (the loader keeps w < 0.05), with 0.005 between 1e-3 and 1e-2 so that where c
  # saturates is bracketed on both sides of the paper's w_m ~ 0.001
  water_content: [0.0002, 0.0005, 0.001, 0.005, 0.01, 0.02, 0.049]
checks: [fig10.c_m, fig10.mu, fig10.w_m]
profiles:
  paper:                       # the paper's cell with the savings experiments/speed-accuracy.yaml chose at its scale
    preparation: {time_step: 2 us}
    shear: {time_step: 4 us, velocity: 40 mm/s}
  quick:                       # chosen by experiments/speed-accuracy.yaml (why: tests/bench/README.md)
    geometry: {diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
    preparation: {time_step: 2 us}
    shear: {distance: 4 mm, time_step: 4 us}
    record: {interval: 0.1 mm, snapshots: [1.65 mm, 2.5 mm, 3.3 mm, 4 mm]}
  test:
    geometry: {diameter: 14 mm, lower_height: 5 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
    preparation: {time_step: 2 us, max_consolidation_time: 50 ms}
    shear: {distance: 2 mm, time_step: 2 us}
    record: {interval: 0.05 mm, snapshots: [1 mm, 2 mm]}
    sweep: {confining_stress: [200 Pa, 400 Pa], water_content: [0.001, 0.02]}
