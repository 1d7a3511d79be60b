#!/bin/bash
# Throughput of two or more pendular binaries side by side: ROUNDS interleaved runs of
# `bench --threads 1` each on the same cached bed, then each binary's best (on a shared machine noise
# only slows a run down, so the best is the steadiest figure; compare ratios, never absolute rates).
#   tests/bench/compare_builds.sh OLD/build/pendular build/pendular      (ROUNDS=8 STEPS=2000 WET=1)
# TANGENTIAL=viscous times the viscous law; PIN=N runs every binary on core N (taskset: this VM's cores
# run at unequal, changing speeds).
# To get the old binary: git worktree add /tmp/old COMMIT && cmake -S /tmp/old -B /tmp/old/build &&
# cmake --build /tmp/old/build --target pendular.
set -euo pipefail
ROUNDS=${ROUNDS:-8}
STEPS=${STEPS:-2000}
[[ $# -ge 2 ]] || { echo "usage: $0 BINARY BINARY [BINARY...]" >&2; exit 2; }
here=$(cd "$(dirname "$0")/../.." && pwd)
cache=${CACHE_DIR:-$here/build/bench-cache}
extra=()
[[ -n "${WET:-}" ]] && extra+=(--wet)
[[ -n "${TANGENTIAL:-}" ]] && extra+=(--tangential "$TANGENTIAL")
pin=()
[[ -n "${PIN:-}" ]] && pin=(taskset -c "$PIN")
declare -A best all
for round in $(seq "$ROUNDS"); do
  for binary in "$@"; do
    rate=$("${pin[@]}" "$binary" bench --threads 1 --steps "$STEPS" --json --cache-dir "$cache" "${extra[@]}" |
           sed -n 's/.*"particle_steps_per_s": \([0-9.e+]*\).*/\1/p')
    all[$binary]="${all[$binary]:-} $rate"
    if [[ -z "${best[$binary]:-}" ]] || awk -v a="$rate" -v b="${best[$binary]}" 'BEGIN {exit !(a > b)}'; then
      best[$binary]=$rate
    fi
  done
  echo "round $round of $ROUNDS done" >&2
done
first=$1
for binary in "$@"; do
  printf '%s: best %.3g particle-steps/s (runs:%s), ratio to the first %.3f\n' "$binary" "${best[$binary]}" \
    "${all[$binary]}" "$(awk -v a="${best[$binary]}" -v b="${best[$first]}" 'BEGIN {print a / b}')"
done
echo "measured $(date -u '+%Y-%m-%d %H:%M') UTC, $STEPS steps, ${WET:+wet, }$(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
