# The load test: 100 tiny cases (25 confining stresses x 4 water contents) of a 10 mm cell of about
# 150 grains, each sheared 0.3 mm. tests/cli/load_cli.sh runs it with --jobs 2 and counts the files.
experiment: load-100
paper: "test"
material: ../../materials/cards/simulation-mix.yaml
geometry: {diameter: 10 mm, lower_height: 3 mm, upper_sample_height: 3 mm, upper_ring_height: 8 mm}
contact: {normal_stiffness: 1000 N/m, restitution: 0.3, wall_friction: 0.4}
preparation: {seed: 5, consolidation_stress: 300 Pa, time_step: 2 us, max_consolidation_time: 20 ms}
shear: {velocity: 20 mm/s, distance: 0.3 mm, time_step: 2 us, redistribution: 1, relax_time: 2 ms}
record: {interval: 0.05 mm}
sweep:
  confining_stress: [200 Pa, 220 Pa, 240 Pa, 260 Pa, 280 Pa, 300 Pa, 320 Pa, 340 Pa, 360 Pa, 380 Pa, 400 Pa, 420 Pa, 440 Pa,
                     460 Pa, 480 Pa, 500 Pa, 520 Pa, 540 Pa, 560 Pa, 580 Pa, 600 Pa, 620 Pa, 640 Pa, 660 Pa, 680 Pa]
  water_content: [0, 0.001, 0.01, 0.02]
profiles:
  quick: {}
  paper: {}
