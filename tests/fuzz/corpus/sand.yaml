name: sand
description: angular sand grains, 0.1 to 0.4 mm
grains:
  density: 2650 kg/m^3        # quartz; the paper gives none
  friction: 0.4
  size_distribution:
    basis: number
    classes:
      - {diameter: 0.10 mm, fraction: 0.297383552}
      - {diameter: 0.15 mm, fraction: 0.603139738}
      - {diameter: 0.40 mm, fraction: 0.099476710}
    reconstructed: true
    note: >-
      Reconstructed: the paper gives only the range 0.1-0.4 mm, <d> = 0.16 mm and s = 0.50. No smooth
      distribution on the range reaches s = 0.50 (truncated power laws and lognormals bottom out near
      0.66); this gradation, a few coarse grains in fine ones, gives the number mean 0.160 mm and s = 0.500.
liquid:
  surface_tension: 0.0728 N/m
  contact_angle: 0 deg
  density: 1000 kg/m^3
paper:
  source: "Table II (Sand), Fig. 2"
  mean_diameter: 0.16 mm
  s: 0.50
  z: 6
  phi: 0.6
  mu: 0.66
  friction_angle: 33 deg
  c_m: 600 Pa
  w_m: 0.03
  c_th: 709 Pa
