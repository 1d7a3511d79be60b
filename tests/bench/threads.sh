#!/bin/bash
# One case on one and on two threads, side by side: ROUNDS interleaved runs of `bench` per binary,
# one thread pinned to each core in turn (the cores of a shared virtual machine need not run at one
# speed) and two threads on both, then each setting's best (noise only slows a run down) and the
# ratios of two threads to one thread on the faster and on the slower core.
#   tests/bench/threads.sh build/pendular [OLD/build/pendular ...]   (ROUNDS=5 STEPS=3000 PARTICLES=10000 WET=1)
# PARTICLES=16730 is the paper cell's grain count (the bed is settled once and cached).
set -euo pipefail
ROUNDS=${ROUNDS:-5}
STEPS=${STEPS:-3000}
PARTICLES=${PARTICLES:-10000}
[[ $# -ge 1 ]] || { echo "usage: $0 BINARY [BINARY...]" >&2; exit 2; }
(($(nproc) >= 2)) || { echo "$0: needs two cores, this machine has $(nproc)" >&2; exit 2; }
here=$(cd "$(dirname "$0")/../.." && pwd)
cache=${CACHE_DIR:-$here/build/bench-cache}
extra=(--particles "$PARTICLES" --json --cache-dir "$cache")
[[ -n "${WET:-}" ]] && extra+=(--wet)
settings=("0 1" "1 1" "0,1 2")  # cores, threads
declare -A best
rate_of() { sed -n 's/.*"particle_steps_per_s": \([0-9.e+]*\).*/\1/p'; }
for binary in "$@"; do "$binary" bench "${extra[@]}" --steps 10 --threads 1 > /dev/null; done  # settle the bed once
for round in $(seq "$ROUNDS"); do
  for binary in "$@"; do
    for setting in "${settings[@]}"; do
      read -r cores threads <<< "$setting"
      rate=$(taskset -c "$cores" "$binary" bench "${extra[@]}" --steps "$STEPS" --threads "$threads" | rate_of)
      key="$binary|$cores"
      if [[ -z "${best[$key]:-}" ]] || awk -v a="$rate" -v b="${best[$key]}" 'BEGIN {exit !(a > b)}'; then
        best[$key]=$rate
      fi
    done
  done
  echo "round $round of $ROUNDS done" >&2
done
for binary in "$@"; do
  one_a=${best[$binary|0]} one_b=${best[$binary|1]} two=${best[$binary|0,1]}
  awk -v bin="$binary" -v a="$one_a" -v b="$one_b" -v t="$two" 'BEGIN {
    fast = a > b ? a : b; slow = a > b ? b : a
    printf "%s: one thread %.3g (core 0) and %.3g (core 1), two threads %.3g particle-steps/s; ", bin, a, b, t
    printf "two threads / one thread: %.2fx the faster core, %.2fx the slower\n", t / fast, t / slow }'
done
echo "measured $(date -u '+%Y-%m-%d %H:%M') UTC, $PARTICLES grains, $STEPS steps, best of $ROUNDS, ${WET:+wet, }$(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
