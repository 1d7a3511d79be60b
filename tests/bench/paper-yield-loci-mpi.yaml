# The MPI check of the performance issue: experiments/yield-loci.yaml's base, its paper profile until
# the savings of 2026-12-21 (the 46 mm cell,
# 16,730 grains, dt = 1 us, 5 mm of shear) at two of its water contents, w = 0.01 and 0.049, over its
# three confining stresses: 2 samples and 6 shears, stored where the full run's go. Predict, run on two
# ranks, compare (tests/bench/README.md, "Past one machine"):
#   build/pendular plan tests/bench/paper-yield-loci-mpi.yaml --rates-from CALIBRATION_DIR --cores 1,2
#   OMP_NUM_THREADS=1 mpirun -np 2 build/pendular run tests/bench/paper-yield-loci-mpi.yaml --profile paper \
#     --out DIR --jobs 1 --mpi
#   build/pendular plan tests/bench/paper-yield-loci-mpi.yaml --out DIR --cores 1,2
# (about half an hour on two cores; as root OpenMPI needs OMPI_ALLOW_RUN_AS_ROOT=1
# OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1).
experiment: yield-loci
paper: "Fig. 10, two water contents at full scale (workbench)"
description: 6 shear runs at w = 0.01 and 0.049, the paper's cell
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
  water_content: [0.01, 0.049]
checks: []
profiles:
  paper: {}
