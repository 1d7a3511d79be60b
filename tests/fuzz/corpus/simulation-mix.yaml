# The paper's numerical samples (section Sample preparation, Table II "Simulations").
name: simulation mix
description: glass beads of 2, 1.5 and 1 mm in proportions 50/30/20 % by volume
grains:
  density: 2500 kg/m^3        # glass; the paper gives none (docs/physics.md assumption)
  friction: 0.4               # inter-particle, during shear (paper)
  size_distribution:
    basis: volume
    classes:
      - {diameter: 2 mm, fraction: 0.5}
      - {diameter: 1.5 mm, fraction: 0.3}
      - {diameter: 1 mm, fraction: 0.2}
    note: "<d> = 1.65 mm is the volume-weighted mean; the number mean is 1.30 mm; s = 0.796 from the number distribution"
liquid:
  surface_tension: 0.0728 N/m # water at 20 C
  contact_angle: 0 deg        # the paper's simulations
  density: 1000 kg/m^3
paper:
  source: "Table II (Simulations), Fig. 10, Sample preparation"
  mean_diameter: 1.65 mm
  s: 0.79
  z: 9
  phi: 0.6
  mu: 0.48
  c_m: 120 Pa
  w_m: 0.001
  c_th: 118 Pa
