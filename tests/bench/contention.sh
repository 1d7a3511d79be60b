#!/bin/bash
# One case on two threads when another program holds one of the two cores: libgomp's threads spin
# while they wait at each of a step's barriers (300,000 spins when no variable says otherwise), and a
# thread that shares its core with another program makes its partner spin for its whole time slice.
# ROUNDS interleaved runs of `bench` for each wait setting in POLICIES ("unset": no variable, so
# build/pendular's own choice, GOMP_SPINCOUNT=1000 since 2026-12-21; GOMP_SPINCOUNT=300000 is
# libgomp's default), alone and beside a busy loop pinned to core 1, then each setting's best and
# the ratios.
#   tests/bench/contention.sh build/pendular      (ROUNDS=3 STEPS=1000 PARTICLES=10000 WET=1)
set -euo pipefail
ROUNDS=${ROUNDS:-3}
STEPS=${STEPS:-1000}
PARTICLES=${PARTICLES:-10000}
binary=${1:?usage: $0 BINARY}
(($(nproc) >= 2)) || { echo "$0: needs two cores, this machine has $(nproc)" >&2; exit 2; }
here=$(cd "$(dirname "$0")/../.." && pwd)
cache=${CACHE_DIR:-$here/build/bench-cache}
extra=(--particles "$PARTICLES" --json --cache-dir "$cache")
[[ -n "${WET:-}" ]] && extra+=(--wet)
IFS=';' read -r -a policies <<< "${POLICIES:-unset;GOMP_SPINCOUNT=300000;OMP_WAIT_POLICY=passive}"
rate_of() { sed -n 's/.*"particle_steps_per_s": \([0-9.e+]*\).*/\1/p'; }
"$binary" bench "${extra[@]}" --steps 10 --threads 1 > /dev/null  # settle the bed once
declare -A best
busy_pid=
stop_busy() {
  if [[ -n "$busy_pid" ]]; then kill "$busy_pid" 2> /dev/null || true; wait "$busy_pid" 2> /dev/null || true; fi
  busy_pid=
}
trap stop_busy EXIT
for round in $(seq "$ROUNDS"); do
  for beside in alone busy; do
    if [[ $beside == busy ]]; then
      taskset -c 1 bash -c 'while :; do :; done' &
      busy_pid=$!
      sleep 0.5
    fi
    for policy in "${policies[@]}"; do
      for threads in 1 2; do
        environment=(-u GOMP_SPINCOUNT -u OMP_WAIT_POLICY)
        [[ $policy != unset ]] && environment+=("$policy")
        rate=$(env "${environment[@]}" "$binary" bench "${extra[@]}" --steps "$STEPS" --threads "$threads" | rate_of)
        key="$policy|$beside|$threads"
        if [[ -z "${best[$key]:-}" ]] || awk -v a="$rate" -v b="${best[$key]}" 'BEGIN {exit !(a > b)}'; then
          best[$key]=$rate
        fi
      done
    done
    stop_busy
  done
  echo "round $round of $ROUNDS done" >&2
done
for policy in "${policies[@]}"; do
  awk -v p="$policy" -v a1="${best[$policy|alone|1]}" -v a2="${best[$policy|alone|2]}" \
      -v b1="${best[$policy|busy|1]}" -v b2="${best[$policy|busy|2]}" 'BEGIN {
    printf "%s: alone %.3g (1 thread) %.3g (2 threads, %.2fx); beside a busy core %.3g (1 thread) %.3g (2 threads, %.2fx of alone)\n",
      p, a1, a2, a2 / a1, b1, b2, b2 / a2 }'
done
echo "measured $(date -u '+%Y-%m-%d %H:%M') UTC, $STEPS steps, $PARTICLES grains${WET:+, wet}, $(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
