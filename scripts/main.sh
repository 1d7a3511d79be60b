#!/usr/bin/env bash
# The main job: install what is missing, build, and run the default reproduction (quick profile):
# every manifest, the analysis, the verdicts against the paper and the report in results/report/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
out=${PENDULAR_OUT:-results}
echo "main job: build/pendular reproduce --profile quick --out $out (report in $out/report/)"
build/pendular reproduce --profile quick --out "$out" "$@"
