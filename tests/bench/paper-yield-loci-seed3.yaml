# experiments/yield-loci.yaml's paper profile with a third preparation seed (3; seed 2 is
# paper-yield-loci-seed2.yaml): how far the yield loci's slope and intercepts move with the packing
# alone, at the paper's scale and the paper profile's settings (tests/bench/README.md, "The paper
# profile in 40 minutes"). The seven samples of one seed share one placement and deposition, so one
# seed is one packing. Run with
#   build/pendular run tests/bench/paper-yield-loci-seed3.yaml --profile paper --out DIR --jobs 2
#   build/pendular analyze DIR
# (about 20 minutes on two cores).
experiment: yield-loci
paper: "Fig. 10 (and Figs. 12, 13)"
description: 21 shear runs, 3 confining stresses x 7 water contents
material: ../../materials/cards/simulation-mix.yaml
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
  seed: 3                      # a third packing of the same preparation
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
  paper:                       # as experiments/yield-loci.yaml's paper profile
    preparation: {time_step: 2 us}
    shear: {time_step: 4 us, velocity: 40 mm/s}
