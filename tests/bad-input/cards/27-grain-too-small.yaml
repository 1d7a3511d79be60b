# A bad card for the catalogue: grains of 1e-120 m (the size fractions overflowed).
name: GB1
description: tightly graded polydisperse glass beads, 0.4 to 0.5 mm
grains:
  density: 2500 kg/m^3
  friction: 0.4
  size_distribution:
    basis: number
    uniform: {min: 1e-120 m, max: 0.5 mm, classes: 64}
    note: "a uniform number distribution over the range gives s = 0.989, the paper's 0.99"
liquid:
  surface_tension: 0.0728 N/m
  contact_angle: 0 deg
  density: 1000 kg/m^3
paper:
  source: "Table II (GB1), Fig. 3"
  mean_diameter: 0.45 mm
  s: 0.99
  z: 6
  phi: 0.6
  mu: 0.58
  friction_angle: 30 deg
  c_m: 350 Pa
  w_m: 0.025
  c_th: 438 Pa
