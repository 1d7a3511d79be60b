name: bad card
description: a malformed card for the bad-input catalogue
grains: [1, 2]
liquid:
  surface_tension: 0.0728 N/m
  contact_angle: 0 deg
  density: 1000 kg/m^3
paper:
  source: "none"
