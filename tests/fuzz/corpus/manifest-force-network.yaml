# Fig. 11: compressive and tensile force networks in a thin vertical layer (weak forces left out),
# rendered off-screen from the last snapshot of the force-distribution run.
experiment: force-network
kind: analysis
paper: "Fig. 11"
description: compressive and tensile networks of a yield-loci run in a thin vertical layer
material: ../materials/cards/simulation-mix.yaml
analysis:
  of: yield-loci
  case: {water_content: 0.01, confining_stress: 400 Pa}
  slab: 2            # layer thickness, mean diameters (the paper: "a thin vertical layer")
  weak_fraction: 1   # bonds below the mean force of their kind are left out ("weak forces are not shown")
profiles: {paper: {}, quick: {}, test: {}}
