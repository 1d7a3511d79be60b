#!/usr/bin/env bash
# Engine throughput on the standard settled bed, 1 and 2 threads, side by side in one run.
set -euo pipefail
cd "$(dirname "$0")/../.."
[ -x build/pendular ] || scripts/build.sh
steps=${STEPS:-5000}
for wet in "" --wet; do
  for threads in 1 2; do
    build/pendular bench --threads "$threads" --steps "$steps" --json $wet
  done
done
