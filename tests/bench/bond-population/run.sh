#!/usr/bin/env bash
# Runs the bond-population readings (the manifests beside this script) over preparation seeds, then
# analyzes each seed's results and prints issue 36's table over the seeds (summarize.py).
# Usage: tests/bench/bond-population/run.sh PROGRAM quick|paper OUT "SEEDS" "READINGS"
#   e.g. tests/bench/bond-population/run.sh build/pendular paper /tmp/bonds "1 2" "all-pairs contacts method-2"
set -euo pipefail
program=$(realpath "$1"); profile=$2; out=$3; seeds=${4:-1}; readings=${5:-"all-pairs contacts method-2"}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out/manifests"
for seed in $seeds; do
  for reading in $readings; do
    manifest="$out/manifests/seed-$seed-$reading.yaml"
    # The same manifest with its seed, the card named by an absolute path (the copy lives elsewhere).
    sed -e "s|seed: 1,|seed: $seed,|" -e "s|material: ../../../materials/|material: $here/../../../materials/|" \
      "$here/$reading.yaml" > "$manifest"
    start=$(date +%s)
    "$program" run "$manifest" --profile "$profile" --out "$out/seed-$seed" --jobs 2 > "$out/seed-$seed-$reading.log" 2>&1
    echo "seed $seed, $reading: $(( $(date +%s) - start )) s"
  done
  "$program" analyze "$out/seed-$seed" > "$out/seed-$seed-analyze.txt"
done
dirs=()
for seed in $seeds; do dirs+=("$out/seed-$seed"); done
/usr/bin/python3 "$here/summarize.py" "${dirs[@]}"
