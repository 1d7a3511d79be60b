# Fig. 13: the normal force distribution over the bonds of one run's last snapshot, with the fits of
# Eq. force_pdf (alpha, beta, gamma). The paper names no case; the figure draws w = 0.01 at the middle
# stress. The checks judge the stress-strain run's wet sample (w = 0.01 at 300 Pa, the only stress the
# text names for a simulation; validation/references.yaml, fig13.alpha).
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
