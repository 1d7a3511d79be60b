# tests/bench/fig9-onset.yaml with the viscous tangential law (its eta form) and the free lid, to set
# beside the binary before the lid change (viscous with gamma_t = gamma_n, driven lid). Run with
#   build/pendular run tests/bench/fig9-onset-viscous.yaml --profile paper --out DIR --jobs 2
experiment: fig9-onset-viscous
paper: "Fig. 9, first 0.3 mm (workbench)"
description: viscous law, dry and wet, 0.3 mm of shear recorded every 2 um
material: ../../materials/cards/simulation-mix.yaml
geometry: {diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, wall_friction: 0.4, tangential: viscous}
preparation: {seed: 1, consolidation_stress: 300 Pa, target_solid_fraction: 0.6, time_step: 2 us}
shear: {velocity: 20 mm/s, distance: 0.3 mm, time_step: 2 us, redistribution: 1}
record: {interval: 0.002 mm}
sweep:
  confining_stress: [300 Pa]
  water_content: [0, 0.01]
checks: []
profiles:
  paper: {}
