# Speed against accuracy: how the shear strength tau_m and the Coulomb cohesion c of the simulation mix
# at 300 Pa move, and what a scene costs, as each cost knob changes alone from a base scene. c =
# tau_m(w = 0.01) - tau_m(dry) at the same stress: the paper finds mu independent of w (Table II), so
# the wet and dry yield lines are parallel and their gap at one stress is c. mu is the dry tau_m /
# sigma (a cohesionless line through the origin). Each knob's first value is its reference, the most
# expensive and most accurate setting; the others are compared with it. `chosen` is the value every
# shear manifest uses at this profile (tests/experiments/test_study.cpp checks they agree), and the
# check speed.chosen_within judges it; a knob without one is measured, not chosen: the manifests keep
# the study's base value. Not a figure of the paper: the workbench's own "model no more than a scene
# needs". Why each value was chosen, with the runs: tests/bench/README.md.
#
# The paper profile is the study at the paper's scale (the 46 mm cell, 16,730 grains) for the knobs
# whose savings the paper profile takes, against the paper's dt = 1 us. The quick profile studies the
# quick cell (20 mm) for the five knobs whose values its manifests take, with two or three values a
# knob, about the manifests' own time step (below). The knobs it only measures (shear velocity,
# normal stiffness: 190 of its 570 job-seconds in the quick reproduction of 2026-12-21) and every
# value of every knob, the slowest included, are the benchmark tests/bench/speed-accuracy-quick-cell.yaml.
experiment: speed-accuracy
kind: speed-accuracy
paper: "speed/accuracy study (workbench)"
description: cost knobs one at a time, c and tau_m against wall time
material: ../materials/cards/simulation-mix.yaml
geometry: {diameter: 46 mm, lower_height: 15 mm, upper_sample_height: 10 mm, upper_ring_height: 25 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, tangential: spring, wall_friction: 0}
preparation: {seed: 1, consolidation_stress: 300 Pa, target_solid_fraction: 0.6, time_step: 1 us, skin: 0.05}
shear: {velocity: 20 mm/s, distance: 5 mm, time_step: 1 us, redistribution: 1}
record: {interval: 0.02 mm}
sweep: {confining_stress: [300 Pa], water_content: [0, 0.01]}
checks: [speed.chosen_within]
study:
  knobs:
    # The reference is the paper's dt for preparing and shearing; the saving prepares at 2 us (the
    # samples every paper-profile manifest shares) and shears at 4 us, half the stability guide (8 us).
    - name: time step
      key: shear.time_step
      values: [1 us, 4 us]
      with:
        preparation.time_step: [1 us, 2 us]
      chosen: 4 us
    # I = 6e-3 and 1.2e-2 at 300 Pa; the spring law has no rate effect resolved from 5 to 40 mm/s in
    # the quick cell over five samples (tests/bench/README.md, "The rate criterion over five samples")
    - {name: shear velocity, key: shear.velocity, values: [20 mm/s, 40 mm/s], chosen: 40 mm/s}
profiles:
  paper: {}
  # The quick cell, about the point its manifests run at: the base shears at their 4 us, so each knob
  # is measured where the manifests use it (the time step against 1 us as before), at half the cost of
  # a base at 2 us. The knobs its manifests choose; the rest, and a base at 2 us, are the benchmark.
  quick:
    geometry: {diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
    preparation: {time_step: 2 us}
    shear: {distance: 4 mm, time_step: 4 us}
    study:
      knobs:
        - {name: time step, key: shear.time_step, values: [1 us, 4 us, 8 us], chosen: 4 us}
        - {name: cell diameter, key: geometry.diameter, values: [46 mm, 20 mm], chosen: 20 mm}
        - {name: shear distance, key: shear.distance, values: [6 mm, 4 mm, 2 mm], chosen: 4 mm}
        - {name: neighbor skin, key: preparation.skin, values: [0.1, 0.05, 0.02], chosen: 0.05}
        - {name: output interval, key: record.interval, values: [0.005 mm, 0.02 mm, 0.1 mm], chosen: 0.1 mm}
  # A tiny cell and one knob, for the end-to-end tests. The knob is one without physics (the same
  # trajectory, recorded more or less often), so that the check speed.chosen_within has a verdict
  # the test can assert: a knob that changes the trajectory makes c of this 558-grain cell a draw.
  test:
    geometry: {diameter: 14 mm, lower_height: 5 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
    preparation: {time_step: 2 us, max_consolidation_time: 50 ms}
    shear: {distance: 2 mm, time_step: 2 us}
    record: {interval: 0.05 mm}
    study:
      knobs:
        - {name: output interval, key: record.interval, values: [0.05 mm, 0.1 mm], chosen: 0.1 mm}
