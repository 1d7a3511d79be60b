# Fig. 8: the capillary force of Eq. cohesion-law against the gap for increasing bridge volumes,
# between two grains of R = 1 mm, water on glass (theta = 0). Checked: the rupture distance
# (1 + theta/2) V_b^(1/3), f_0 = kappa sqrt(R1 R2) with kappa ~ 0.4 N/m, the curve's shape.
experiment: capillary-law
kind: capillary-law
paper: "Fig. 8, Eq. cohesion-law, Eq. kappa"
material: ../materials/cards/simulation-mix.yaml   # for the liquid: surface tension and contact angle
capillary:
  radii: [1 mm, 1 mm]
  volumes: [0.001 mm^3, 0.005 mm^3, 0.01 mm^3, 0.05 mm^3, 0.1 mm^3]
  gaps: {from: 0 mm, to: 0.5 mm, count: 201}
checks: [fig8.rupture_distance, fig8.kappa]
profiles:
  quick: {}
  paper: {}
  test: {}
