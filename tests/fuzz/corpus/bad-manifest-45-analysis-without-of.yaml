# A malformed manifest for the bad-input catalogue: an analysis that does not say whose runs it reads.
experiment: bad-analysis
kind: analysis
paper: "test"
material: ../../../materials/cards/simulation-mix.yaml
analysis:
  case: {water_content: 0.01, confining_stress: 400 Pa}
profiles: {paper: {}, quick: {}}
