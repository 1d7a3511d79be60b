# Fig. 13: the normal force distribution over the bonds of one run's last snapshot, with the fits of
# Eq. force_pdf (alpha, beta, gamma). The paper names no case for it; the only stress its text names
# for a simulation is 300 Pa (Figs. 9 and 17), with w = 0.01 for Fig. 9's wet sample: the stress-strain
# run's wet case (validation/references.yaml, fig13.alpha). The report sets the yield-loci runs at
# every stress of that water content beside it.
experiment: force-pdf
kind: analysis
paper: "Fig. 13"
description: normal force distribution of the stress-strain wet run, on three scales, with Eq. force_pdf fitted
material: ../materials/cards/simulation-mix.yaml
analysis:
  of: stress-strain
  case: {water_content: 0.01, confining_stress: 300 Pa}
checks: [fig13.alpha, fig13.beta, fig13.gamma, fig13.robust]
profiles: {paper: {}, quick: {}, test: {}}
