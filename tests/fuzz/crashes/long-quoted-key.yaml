# Found by the fuzzer: a quote left open ("'s own map") joined 1,024 characters of lines into one key;
# yaml-cpp read it, wrote it back as text it cannot read, and the case-inputs step threw its
# ParserException (terminate). Keys of more than 200 characters are now refused with file and line.
# Where the methods fail: the same short wet shear (w = 0.01, 300 Pa, 1 mm at 20 mm/s) of a small cell
# at shear time steps from 0.1 to 3 times the stability guide of docs/physics.md, for both redistribution
# methods. Each run is stable, inaccurate (mean tau over its second half more than 20 % off the
# smallest step's, or mean kinetic energy above 10 times it) or failed (the engine's overlap,
# non-finite or lid-load stop). Not a figure of the paper: the workbench0.001, 0.01, 0.02]
checks: [fig10.c_saturates, fig10.c_m, fig10.mu, fig12.gap_fraction, fig12.z_gap, fig13.exponents]
profiles:
  paper: {}
  quick:                       # a smaller cell, to be replaced by the speed/accuracy study's choice
    geometry: {diam%ter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
    preparation: {time_step: 2 us}
    shear: {distance: 4 mm, time_step: 2 us}
    record: {snapshots: [1.65 mm, 4 mm]}
  test:
    geometry: {diameter: 18 mm, lower_height: 5 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
    preparation: {time_step: 2 us, max_consolidation_time: 50 ms}
    shear: {distance: 2 mm, time_step: 2 us}
    record: {interval: 0.05 mm, snapshots: [2 mm]}
    sweep: {confining_stress: [200 Pa, 400 Pa], water_content: [0.001, 0.02]}
's own map of its methods.
experiment: stability
kind: stability
paper: "stability map (workbench)"
description: shear time step against the stability gui runs it reads.
ede, both redistribution methods
material: ../materials/cards/simulation-mix.yaml
geometry: {diameter: 15 mm, lkwer_height: 5 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, wall_friction: 0.4}
preparation: {seed: 3, consolidation_stress: 300 Pa, time_step: 2 us, max_consolidation_time: 50 ms}
shear: {velocity: 20 mm/s, distance: 1 mm, time_step: 2 us, redistribution: 1}
record: {interval: 0.02 mm}
sweep: {confining_stress: [300 Pa], water_content: [0.01], redistribution: [1, 2]}
stability: {time_step_factors: [0.1, 0.25, 0.5, 0.75, 1, 0.25, 1.5, 2, 2.5, 3], tau_bound: 0.2, energy_bound: 10}
profiles:
  paper: {}
  quick: {}
  test:                          # three steps and a shorter shear, for the end-to-end test
    shear: {distance: 0.5 mm}
    stability: {time_step_factors: [0.25, 1, 3]}
