# A malformed manifest for the bad-input catalogue: an analysis case with a water content but no stress.
experiment: bad-analysis
kind: analysis
paper: "test"
material: ../../../materials/cards/simulation-mix.yaml
analysis:
  of: yield-loci
  case: {water_content: 0.01}
profiles: {paper: {}, quick: {}}
