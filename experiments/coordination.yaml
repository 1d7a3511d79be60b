# Fig. 12: the partial coordination numbers z^{c+}, z^{c-}, z^- and the fraction of gap bonds during
# shear. An analysis of the yield-loci runs: the checks take the largest gap fraction and the mean z^-
# over the stresses at this case's water content (w = 0.01: the text names none for Fig. 12, and 0.01
# for its sheared wet sample, Fig. 9); the figure draws this case's series.
experiment: coordination
kind: analysis
paper: "Fig. 12"
description: partial coordination numbers and gap bonds of the yield-loci runs
material: ../materials/cards/simulation-mix.yaml
analysis:
  of: yield-loci
  case: {water_content: 0.01, confining_stress: 400 Pa}   # the run whose series the figure draws
checks: [fig12.gap_fraction, fig12.z_gap]
profiles: {paper: {}, quick: {}, test: {}}
