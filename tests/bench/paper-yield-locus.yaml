# One of Fig. 10's yield loci at the paper's scale: experiments/yield-loci.yaml's paper profile (the
# 46 mm cell, 16,730 grains, 5 mm of shear; prepared at dt = 2 us, sheared at 4 us and 40 mm/s) at one
# water content, w = 0.01, over its three confining stresses. Its sample is the full paper run's (same
# preparation, same file) and its cases are stored where the full run's cases of the same ids go (a
# full run reruns them: a stored case counts only for the manifest that made it). Not part of the
# reproduction: run it with
#   build/pendular run tests/bench/paper-yield-locus.yaml --profile paper --out DIR --jobs 2
#   build/pendular analyze DIR
# (a few minutes on two cores: one sample, three wet shears). The run tests/bench/README.md quotes was
# made when the paper profile was the base below (dt = 1 us, 20 mm/s; about an hour).
experiment: yield-loci
paper: "Fig. 10, one water content at full scale (workbench)"
description: 3 shear runs at w = 0.01, the paper's cell
material: ../../materials/cards/simulation-mix.yaml
geometry:
  diameter: 46 mm
  lower_height: 15 mm
  upper_sample_height: 10 mm
  upper_ring_height: 25 mm
contact:
  normal_stiffness: 1000 N/m
  restitution: 0.3
  tangential: spring
  wall_friction: 0             # not given by the paper; smooth walls give its mu = 0.48 (tests/bench/README.md)
preparation:
  seed: 1
  consolidation_stress: 300 Pa
  target_solid_fraction: 0.6
  time_step: 1 us
shear:
  velocity: 20 mm/s
  distance: 5 mm
  time_step: 1 us
  redistribution: 1
record:
  interval: 0.02 mm
  snapshots: [1.65 mm, 2.5 mm, 3.3 mm, 4.1 mm, 5 mm]
sweep:
  confining_stress: [200 Pa, 400 Pa, 600 Pa]
  water_content: [0.01]
checks: []
profiles:
  paper:                       # as experiments/yield-loci.yaml's paper profile
    preparation: {time_step: 2 us}
    shear: {time_step: 4 us, velocity: 40 mm/s}
