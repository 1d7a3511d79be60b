#!/usr/bin/env bash
# Side-by-side throughput on the standard settled bed: pendular (1 thread) and LAMMPS gran/hooke
# (1 rank), same grains, same steps, in one run. Installs Debian's lammps when missing (as root).
# Yade is not run yet (see tests/bench/README.md).
set -euo pipefail
cd "$(dirname "$0")/../../.."
steps=${STEPS:-5000}
[ -x build/pendular ] || scripts/build.sh
command -v lmp > /dev/null || { apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q lammps; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ours=$(build/pendular bench --threads 1 --steps "$steps" --json --export-bed "$work/bed.data")
ours_rate=$(echo "$ours" | sed 's/.*"particle_steps_per_s": \([0-9.e+]*\).*/\1/')
(cd "$work" && OMP_NUM_THREADS=1 lmp -in "$OLDPWD/tests/bench/peers/lammps_bed.in" -var bed bed.data -var steps "$steps" -log none > lammps.out)
loop=$(grep "^Loop time" "$work/lammps.out" | tail -1)  # "Loop time of T on 1 procs for N steps with M atoms"
lammps_seconds=$(echo "$loop" | awk '{print $4}')
atoms=$(echo "$loop" | awk '{print $12}')
lammps_rate=$(awk -v n="$atoms" -v s="$steps" -v t="$lammps_seconds" 'BEGIN {printf "%.4g", n * s / t}')
echo "pendular (1 thread):         $ours_rate particle-steps/s"
echo "LAMMPS gran/hooke (1 rank):  $lammps_rate particle-steps/s  ($loop)"
awk -v a="$ours_rate" -v b="$lammps_rate" 'BEGIN {printf "ratio pendular / LAMMPS:     %.2f\n", a / b}'
lmp -h | sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - \(.*\)/LAMMPS version: \1/p' | head -1
