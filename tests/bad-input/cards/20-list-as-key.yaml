name: bad card
description: a malformed card for the bad-input catalogue
grains:
  density: 2500 kg/m^3
  friction: 0.4
  size_distribution:
    basis: volume
    classes:
      - {diameter: 2 mm, fraction: 0.5}
      - {diameter: 1 mm, fraction: 0.5}
liquid:
  surface_tension: 0.0728 N/m
  contact_angle: 0 deg
  density: 1000 kg/m^3
paper:
  source: "none"
? [colour, red]
: a list used as a key
