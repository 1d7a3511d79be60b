# The start of Fig. 9: tau over the first 0.3 mm of shear, recorded every 2 um, dry and at w = 0.01,
# 300 Pa, in the quick profile's cell at 20 mm/s. The paper: "the initial elastic increase of tau (up
# to about 75 Pa) is common between the two samples". Run with the binary before the lid change
# (lid driven with the ring, viscous law) and after it (free lid, spring law), and with
# tests/bench/fig9-onset-viscous.yaml (free lid, viscous law) to tell the lid's part from the law's:
#   build/pendular run tests/bench/fig9-onset.yaml --profile paper --out DIR --jobs 2
# tests/bench/README.md ("The start of Fig. 9") has what it gave. Not a test (about a minute).
experiment: fig9-onset
paper: "Fig. 9, first 0.3 mm (workbench)"
description: dry and wet, 0.3 mm of shear recorded every 2 um
material: ../../materials/cards/simulation-mix.yaml
geometry: {diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, wall_friction: 0.4}
preparation: {seed: 1, consolidation_stress: 300 Pa, target_solid_fraction: 0.6, time_step: 2 us}
shear: {velocity: 20 mm/s, distance: 0.3 mm, time_step: 2 us, redistribution: 1}
record: {interval: 0.002 mm}
sweep:
  confining_stress: [300 Pa]
  water_content: [0, 0.01]
checks: []
profiles:
  paper: {}
