# Fig. 13: the normal force distribution over the bonds of one run's last snapshot, with the fits of
# Eq. force_pdf (alpha, beta, gamma). The paper names no case; we take w = 0.01 at the middle stress.
experiment: force-pdf
kind: analysis
paper: "Fig. 13"
description: normal force distribution of a yield-loci run, on three scales, with Eq. force_pdf fitted
material: ../materials/cards/simulation-mix.yaml
analysis:
  of: yield-loci
  case: {water_content: 0.01, confining_stress: 400 Pa}
checks: [fig13.alpha, fig13.beta, fig13.gamma, fig13.robust]
profiles: {paper: {}, quick: {}, test: {}}
