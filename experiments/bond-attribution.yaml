# Fig. 16: the initial wet coordination number z from the bond attribution alone, on the prepared
# (consolidated, dry) sample, for w from 1e-4 to 0.05: z rises and saturates; the text gives z = 8 at
# w = 0.01 and Table II z = 9.
experiment: bond-attribution
kind: bond-attribution
paper: "Fig. 16"
description: z(w) from the attribution on one prepared sample
material: ../materials/cards/simulation-mix.yaml
geometry:
  diameter: 46 mm
  lower_height: 15 mm
  upper_sample_height: 10 mm
  upper_ring_height: 25 mm
contact:
  normal_stiffness: 1000 N/m
  restitution: 0.3
  tangential: spring           # static friction (docs/physics.md, "Tangential force"); viscous: the paper read literally
  wall_friction: 0             # not given by the paper; smooth walls give its mu = 0.48 (tests/bench/README.md)
preparation:
  seed: 1
  consolidation_stress: 300 Pa
  target_solid_fraction: 0.6
  time_step: 1 us
sweep:
  water_content: [0.0001, 0.0002, 0.0005, 0.001, 0.002, 0.005, 0.01, 0.02, 0.03, 0.049]
checks: [fig16.z_rises_then_saturates, fig16.z_at_0.01]
profiles:
  paper:                       # the paper's cell; prepared at 2 us, chosen by experiments/speed-accuracy.yaml
    preparation: {time_step: 2 us}
  quick:
    geometry: {diameter: 20 mm, lower_height: 6 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
    preparation: {time_step: 2 us}
  test:
    geometry: {diameter: 14 mm, lower_height: 5 mm, upper_sample_height: 4 mm, upper_ring_height: 12 mm}
    preparation: {time_step: 2 us, max_consolidation_time: 50 ms}
    sweep: {water_content: [0.0001, 0.001, 0.01, 0.049]}
