# Where the methods fail: the same short wet shear (w = 0.01, 300 Pa, 1 mm at 20 mm/s) of a small cell
# at shear time steps from 0.1 to 3 times the stability guide of docs/physics.md, for both redistribution
# methods. Each run is stable, inaccurate (mean tau over its second half more than 20 % off the
# smallest step's, or mean kinetic energy above 10 times it) or failed (the engine's overlap,
# non-finite or lid-load stop). Not a figure of the paper: the workbench's own map of its methods.
experiment: stability
kind: stability
paper: "stability map (workbench)"
description: shear time step against the stability guide, both redistribution methods
material: ../materials/cards/simulation-mix.yaml
geometry: {diameter: 14 mm, lower_height: 5 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, wall_friction: 0}
preparation: {seed: 3, consolidation_stress: 300 Pa, time_step: 2 us, max_consolidation_time: 50 ms}
shear: {velocity: 20 mm/s, distance: 1 mm, time_step: 2 us, redistribution: 1}
record: {interval: 0.02 mm}
sweep: {confining_stress: [300 Pa], water_content: [0.01], redistribution: [1, 2]}
stability: {time_step_factors: [0.1, 0.25, 0.5, 0.75, 1, 1.25, 1.5, 2, 2.5, 3], tau_bound: 0.2, energy_bound: 10}
profiles:
  paper: {}
  quick: {}
  test:                          # three steps and a shorter shear, for the end-to-end test
    shear: {distance: 0.5 mm}
    stability: {time_step_factors: [0.25, 1, 3]}
