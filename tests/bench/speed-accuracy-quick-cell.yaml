# The speed/accuracy study in the quick profile's cell, every value of every knob (a benchmark: about
# 45 minutes on two cores, its 0.33 mm/s scene alone 25). Command:
#   build/pendular run tests/bench/speed-accuracy-quick-cell.yaml --out DIR --jobs 2
# then `build/pendular reproduce --report-only --out DIR` for its chart and table (tests/bench/README.md,
# "Speed against accuracy"). Until 2026-12-21 this was experiments/speed-accuracy.yaml's paper profile;
# that profile is now the study at the paper's scale, and the quick profile runs fewer values of these
# knobs. How each knob is read: c = tau_m(w = 0.01) - tau_m(dry) at the same stress (the paper finds mu
# independent of w, Table II, so the wet and dry yield lines are parallel and their gap at one stress
# is c); mu is the dry tau_m / sigma. Each knob's first value is its reference, the most expensive
# setting; `chosen` marks the value the quick profile uses.
experiment: speed-accuracy-quick-cell
kind: speed-accuracy
paper: "speed/accuracy study (workbench)"
description: cost knobs one at a time, c and tau_m against wall time
material: ../../materials/cards/simulation-mix.yaml
geometry: {diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, wall_friction: 0}
preparation: {seed: 1, consolidation_stress: 300 Pa, target_solid_fraction: 0.6, time_step: 2 us, skin: 0.05}
shear: {velocity: 20 mm/s, distance: 4 mm, time_step: 2 us, redistribution: 1}
record: {interval: 0.02 mm}
sweep: {confining_stress: [300 Pa], water_content: [0, 0.01]}
study:
  knobs:
    - {name: time step, key: shear.time_step, values: [0.5 us, 1 us, 2 us, 4 us, 8 us], chosen: 4 us}
    # I = 1e-4 to 1e-1 at 300 Pa (I = 6e-3 at 20 mm/s)
    - name: shear velocity
      key: shear.velocity
      values: [0.33 mm/s, 1 mm/s, 3.3 mm/s, 10 mm/s, 20 mm/s, 33 mm/s, 100 mm/s, 333 mm/s]
    - name: normal stiffness
      key: contact.normal_stiffness
      values: [4000 N/m, 2000 N/m, 1000 N/m, 500 N/m, 250 N/m]
      with:                    # both time steps keep their fraction of the guide, which goes as 1/sqrt(k_n)
        shear.time_step: [1 us, 1.414 us, 2 us, 2.828 us, 4 us]
        preparation.time_step: [1 us, 1.414 us, 2 us, 2.828 us, 4 us]
    - {name: cell diameter, key: geometry.diameter, values: [46 mm, 30 mm, 20 mm, 14 mm], chosen: 20 mm}
    - {name: shear distance, key: shear.distance, values: [8 mm, 6 mm, 4 mm, 3 mm, 2 mm], chosen: 4 mm}
    - {name: neighbor skin, key: preparation.skin, values: [0.1, 0.05, 0.02, 0.01], chosen: 0.05}
    - {name: output interval, key: record.interval, values: [0.005 mm, 0.02 mm, 0.1 mm, 0.4 mm], chosen: 0.1 mm}
