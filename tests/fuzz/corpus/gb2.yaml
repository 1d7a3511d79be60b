name: GB2
description: well graded polydisperse glass beads, 0.4 to 0.8 mm
grains:
  density: 2500 kg/m^3
  friction: 0.4
  size_distribution:
    basis: number
    uniform: {min: 0.4 mm, max: 0.8 mm, classes: 64}
    note: "a uniform number distribution over the range gives s = 0.908, the paper's 0.91"
liquid:
  surface_tension: 0.0728 N/m
  contact_angle: 0 deg
  density: 1000 kg/m^3
paper:
  source: "Table II (GB2), Fig. 4"
  mean_diameter: 0.60 mm
  s: 0.91
  z: 6
  phi: 0.6
  mu: 0.58
  c_m: 300 Pa
  w_m: 0.01
  c_th: 302 Pa
