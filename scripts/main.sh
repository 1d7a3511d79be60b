#!/usr/bin/env bash
# The main job: install what is missing, build, and run the default reproduction (quick profile).
# The report (the `reproduce` command) is not written yet: for now the main job runs every experiment
# manifest with the quick profile, leaves the HDF5 results in results/, and prints the shear strengths,
# Mohr-Coulomb fits and Table II computed from the cards.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
out=${PENDULAR_OUT:-results}
jobs=$(nproc 2>/dev/null || echo 2)
echo "main job: every manifest of experiments/ with the quick profile, results in $out/ (no report yet)"
start=$SECONDS
for manifest in experiments/*.yaml; do
  build/pendular run "$manifest" --profile quick --out "$out" --jobs "$jobs" "$@"
done
build/pendular analyze "$out"
build/pendular theory
# Verdicts against the paper; a failing check is a finding to read, not a failure of the job.
build/pendular validate "$out" || echo "main job: some checks fail against the paper (verdicts above)"
echo "main job: done in $((SECONDS - start)) s; results in $out/ (layout: experiments/README.md), analysis in $out/analysis/"
