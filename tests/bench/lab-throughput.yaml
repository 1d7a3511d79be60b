# The lab's throughput at the paper's scale: one wet (w = 0.01) sample of the paper's 46 mm cell
# (16,730 grains, dt = 1 us) and a short shear of it at 300 Pa, to time preparation and shear steps
# of one binary against another (the cost of the grains' order in memory, for instance). Not part of
# the reproduction; run two binaries side by side, one thread each:
#   OMP_NUM_THREADS=1 OLD/pendular run tests/bench/lab-throughput.yaml --profile paper --out /tmp/a &
#   OMP_NUM_THREADS=1 build/pendular run tests/bench/lab-throughput.yaml --profile paper --out /tmp/b
# then compare each case file's `wall_time_s` and `steps` and each sample file's phase wall times
# (h5dump -a wall_time_s ...). tests/bench/README.md has what it gave.
experiment: lab-throughput
paper: "workbench"
description: one wet sample of the paper's cell and 0.3 mm of shear, for timing
material: ../../materials/cards/simulation-mix.yaml
geometry:
  diameter: 46 mm
  lower_height: 15 mm
  upper_sample_height: 10 mm
  upper_ring_height: 25 mm
contact:
  normal_stiffness: 1000 N/m
  restitution: 0.3
  wall_friction: 0.4
preparation:
  seed: 1
  consolidation_stress: 300 Pa
  target_solid_fraction: 0.6
  time_step: 1 us
shear:
  velocity: 20 mm/s
  distance: 0.3 mm
  time_step: 1 us
  redistribution: 1
record:
  interval: 0.02 mm
sweep:
  confining_stress: [300 Pa]
  water_content: [0.01]
checks: []
profiles:
  paper: {}
