#!/usr/bin/env bash
# How busy `reproduce` keeps the cores: each given program reproduces the profile from scratch into
# its own directory, one after the other on the same machine, and the script prints its wall time,
# its CPU time (user + system) and their ratio, the cores busy on average. Not a test: a benchmark
# (the quick profile takes minutes per program). Usage:
#   reproduce_busy.sh PROFILE JOBS PROGRAM [PROGRAM ...]
# e.g. a build of the commit before and after a scheduling change, side by side.
set -euo pipefail
profile=$1
jobs=$2
shift 2
[ -x /usr/bin/time ] || { echo "reproduce_busy.sh: needs /usr/bin/time (apt-get install time)"; exit 1; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
echo "| program | profile | jobs | wall (s) | CPU (s) | cores busy (CPU / wall) |"
echo "| --- | --- | --- | --- | --- | --- |"
n=0
for program in "$@"; do
  n=$((n + 1))
  out="$scratch/run$n"
  start=$(date +%s.%N)
  /usr/bin/time -f "%U %S" -o "$scratch/time$n" "$program" reproduce --profile "$profile" --out "$out" --jobs "$jobs" \
    > "$scratch/log$n" 2>&1 || { echo "$program failed: $(tail -3 "$scratch/log$n")"; exit 1; }
  end=$(date +%s.%N)
  read -r user system < "$scratch/time$n"
  awk -v p="$program" -v f="$profile" -v j="$jobs" -v w="$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')" -v u="$user" -v s="$system" \
    'BEGIN { printf "| %s | %s | %s | %.0f | %.0f | %.2f |\n", p, f, j, w, u + s, (u + s) / w }'
done
