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
# LAMMPS at pendular's skin (0.02 <d>_number = 2.6e-5 m) and at the wider one it does best with here.
best=0
for skin in 2.6e-5 6.5e-5; do
  (cd "$work" && OMP_NUM_THREADS=1 lmp -in "$OLDPWD/tests/bench/peers/lammps_bed.in" -var bed bed.data -var steps "$steps" \
     -var skin "$skin" -log none > lammps.out)
  loop=$(grep "^Loop time" "$work/lammps.out" | tail -1)  # "Loop time of T on 1 procs for N steps with M atoms"
  rate=$(echo "$loop" | awk -v s="$steps" '{printf "%.4g", $12 * s / $4}')
  echo "LAMMPS gran/hooke (1 rank, skin $skin m): $rate particle-steps/s  ($loop)"
  best=$(awk -v a="$best" -v b="$rate" 'BEGIN {print (b > a) ? b : a}')
done
echo "pendular (1 thread, skin 2.6e-5 m):       $ours_rate particle-steps/s"
awk -v a="$ours_rate" -v b="$best" 'BEGIN {printf "ratio pendular / best LAMMPS: %.2f\n", a / b}'
lmp -h | sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - \(.*\)/LAMMPS version: \1/p' | head -1
