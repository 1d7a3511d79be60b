#!/usr/bin/env bash
# The tiny cell's rest balance over preparation seeds: plane + ring against lid + W_above/S, without
# and with the grains' momentum rate (test_tiny_cell.cpp, "a tiny dry cell at rest"). Prints one line
# a seed: the residual in % of sigma both ways. Not a test (about 5 s a seed).
# Usage: tests/bench/rest_balance_seeds.sh build/pendular [SEEDS]   (default seeds: 1 2 3 4 5)
set -euo pipefail
program=$(realpath "$1"); seeds=${2:-"1 2 3 4 5"}
here=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
attribute() { h5dump -a "$2" "$1" | awk '/\(0\)/ {print $2; exit}'; }
for seed in $seeds; do
  # A copy beside the original, so that its card's relative path holds.
  manifest="$here/tests/lab/.rest-seed-$seed.yaml"
  sed -e "s/water_content: \[0.01\]/water_content: [0]/" -e "s/seed: 3,/seed: $seed,/" \
    "$here/tests/lab/tiny-shear.yaml" > "$manifest"
  "$program" run "$manifest" --out "$out/seed-$seed" --jobs 1 > /dev/null 2>&1 || { rm -f "$manifest"; exit 1; }
  rm -f "$manifest"
  f="$out/seed-$seed/tiny-shear/sigma-300Pa_w-0.h5"
  sigma=$(attribute "$f" rest_sigma_Pa); plane=$(attribute "$f" rest_plane_stress_Pa)
  ring=$(attribute "$f" rest_ring_stress_Pa); lid=$(attribute "$f" rest_lid_stress_Pa)
  settling=$(attribute "$f" rest_momentum_rate_stress_Pa)
  awk -v s="$sigma" -v p="$plane" -v r="$ring" -v l="$lid" -v m="$settling" -v seed="$seed" 'BEGIN {
    printf "seed %s: (plane + ring - sigma) / sigma = %+.3f %%; with the momentum rate: %+.5f %%\n",
      seed, 100 * (p + r - s) / s, 100 * (p + r - (l + (s - 300) + m)) / s }'
done
