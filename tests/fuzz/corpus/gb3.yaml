name: GB3
description: monodisperse glass beads of 1 mm
grains:
  density: 2500 kg/m^3
  friction: 0.4
  size_distribution:
    basis: number
    classes:
      - {diameter: 1 mm, fraction: 1}
liquid:
  surface_tension: 0.0728 N/m
  contact_angle: 0 deg
  density: 1000 kg/m^3
paper:
  source: "Table II (GB3), Fig. 5"
  mean_diameter: 1.00 mm
  s: 1.00
  z: 6                 # assumed by the paper ("6(?)")
  phi: 0.6
  mu: 0.46
  c_m: 150 Pa
  w_m: 0.01            # the paper: "below 0.01"
  c_th: 158 Pa
