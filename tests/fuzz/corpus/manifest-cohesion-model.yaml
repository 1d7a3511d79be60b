# Table II: Eq. cth for every material card (s from each card's distribution, z, phi, mu as the paper
# lists them), and for the simulations again with the yield-loci runs' measured z, mu and phi against
# their measured c_m. `pendular theory [--results DIR]` prints the same table.
experiment: cohesion-model
kind: analysis
paper: "Table II"
description: the cohesion model for the five cards, and with the runs' own z, mu, phi
material: ../materials/cards/simulation-mix.yaml
analysis:
  of: yield-loci
checks: [table2.c_th, table2.c_th_measured]
profiles: {paper: {}, quick: {}, test: {}}
