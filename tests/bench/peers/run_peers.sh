#!/usr/bin/env bash
# Side-by-side throughput on the standard settled bed: pendular (1 thread, both tangential laws),
# LAMMPS (1 rank: gran/hooke/history against pendular's spring law, gran/hooke against its viscous law)
# and Yade (1 thread, dry ViscElMat and wet ViscElCapMat with the Soulie law), same grains, same dt,
# same steps, in one run. Installs Debian's lammps and yade when missing (as root).
# PEERS=lammps or PEERS=yade runs one peer only; STEPS sets the timed steps (default 5000).
# ROUNDS (default 3) repeats every measurement, interleaved, and keeps each code's best: on a
# shared machine the noise only ever slows a run down, so the best of interleaved rounds is each
# code's speed under the same conditions. PIN=N runs every code on core N alone (taskset): this VM's
# cores run at unequal, changing speeds, so unpinned rounds may set one code on the slower core.
# PENDULAR=PATH times another pendular binary (default build/pendular), e.g. a build configured with
# -DPENDULAR_VECTOR_WIDTH=256.
set -euo pipefail
cd "$(dirname "$0")/../../.."
steps=${STEPS:-5000}
rounds=${ROUNDS:-3}
pin=()
[ -z "${PIN:-}" ] || pin=(taskset -c "$PIN")
pendular=${PENDULAR:-build/pendular}
[ -n "${PENDULAR:-}" ] || [ -x build/pendular ] || scripts/build.sh
peers=${PEERS:-lammps yade}
need=""
[[ $peers == *lammps* ]] && ! command -v lmp > /dev/null && need="$need lammps"
[[ $peers == *yade* ]] && ! command -v yade > /dev/null && need="$need yade"
[ -z "$need" ] || { apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q $need; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
field() { echo "$1" | sed "s/.*\"$2\": \([0-9.e+-]*\).*/\1/"; }
better() { awk -v a="$1" -v b="$2" 'BEGIN {print (b > a) ? b : a}'; }
ours_bench=("$pendular" bench --threads 1 --json --cache-dir build/bench-cache)
"${ours_bench[@]}" --steps 10 --export-bed "$work/bed.data" > /dev/null
ours_rate=0 ours_viscous_rate=0 ours_wet_rate=0 lammps_best=0 lammps_history_best=0 yade_dry_best=0 yade_wet_best=0 bonds=""
for round in $(seq "$rounds"); do
  echo "round $round of $rounds"
  ours=$("${pin[@]}" "${ours_bench[@]}" --steps "$steps" --tangential spring)
  ours_viscous=$("${pin[@]}" "${ours_bench[@]}" --steps "$steps" --tangential viscous)
  ours_wet=$("${pin[@]}" "${ours_bench[@]}" --steps "$steps" --wet)
  bonds=$(field "$ours_wet" bonds_per_particle)
  echo "  pendular (1 thread, skin 2.6e-5 m): dry spring $(field "$ours" particle_steps_per_s), dry viscous $(field "$ours_viscous" particle_steps_per_s), wet spring $(field "$ours_wet" particle_steps_per_s) particle-steps/s (w = 0.01, $bonds bonds per grain)"
  ours_rate=$(better "$ours_rate" "$(field "$ours" particle_steps_per_s)")
  ours_viscous_rate=$(better "$ours_viscous_rate" "$(field "$ours_viscous" particle_steps_per_s)")
  ours_wet_rate=$(better "$ours_wet_rate" "$(field "$ours_wet" particle_steps_per_s)")
  if [[ $peers == *lammps* ]]; then
    # LAMMPS at pendular's skin (0.02 <d>_number = 2.6e-5 m) and at the wider one it does best with here.
    for style in gran/hooke gran/hooke/history; do
      for skin in 2.6e-5 6.5e-5; do
        (cd "$work" && OMP_NUM_THREADS=1 "${pin[@]}" lmp -in "$OLDPWD/tests/bench/peers/lammps_bed.in" -var bed bed.data -var steps "$steps" \
           -var skin "$skin" -var style "$style" -var wall "${style#gran/}" -log none > lammps.out)
        loop=$(grep "^Loop time" "$work/lammps.out" | tail -1)  # "Loop time of T on 1 procs for N steps with M atoms"
        rate=$(echo "$loop" | awk -v s="$steps" '{printf "%.4g", $12 * s / $4}')
        echo "  LAMMPS $style (1 rank, skin $skin m): $rate particle-steps/s  ($loop)"
        if [ "$style" = gran/hooke ]; then lammps_best=$(better "$lammps_best" "$rate"); else lammps_history_best=$(better "$lammps_history_best" "$rate"); fi
      done
    done
  fi
  if [[ $peers == *yade* ]]; then
    # One bridge volume for Yade: pendular's water at w = 0.01 over its bonds (z/2 bonds per grain).
    bridge=$(awk -v z="$bonds" '/^[0-9]+ [0-9]+ [0-9.e-]+ [0-9.e+-]+ / && NF == 7 {
               m += $4 * 3.141592653589793 / 6 * $3 ^ 3; n++ } END { printf "%.6g", 0.01 * m / 1000 / (z * n / 2) }' "$work/bed.data")
    for mode in 0 1; do
      for skin in 2.6e-5 6.5e-5; do
        line=$(cd "$work" && "${pin[@]}" yade -n -j1 -x "$OLDPWD/tests/bench/peers/yade_bed.py" bed.data "$steps" "$skin" "$mode" "$bridge" 2>&1 | grep "^yade ")
        echo "  Yade (1 thread, skin $skin m, bridge volume $bridge m^3): $line"
        rate=$(echo "$line" | sed 's/.*particle_steps_per_s=\([0-9.e+-]*\).*/\1/')
        if [ "$mode" = 0 ]; then yade_dry_best=$(better "$yade_dry_best" "$rate"); else yade_wet_best=$(better "$yade_wet_best" "$rate"); fi
      done
    done
  fi
done
echo "best of $rounds rounds, $steps steps each:"
echo "pendular (1 thread): dry spring $ours_rate, dry viscous $ours_viscous_rate, wet spring $ours_wet_rate particle-steps/s"
if [[ $peers == *lammps* ]]; then
  echo "LAMMPS gran/hooke (1 rank, best skin): $lammps_best particle-steps/s"
  echo "LAMMPS gran/hooke/history (1 rank, best skin): $lammps_history_best particle-steps/s"
  awk -v a="$ours_rate" -v b="$lammps_history_best" 'BEGIN {printf "ratio pendular spring / best LAMMPS gran/hooke/history (dry): %.2f (goal: 2)\n", a / b}'
  awk -v a="$ours_viscous_rate" -v b="$lammps_best" 'BEGIN {printf "ratio pendular viscous / best LAMMPS gran/hooke (dry): %.2f (goal: 2)\n", a / b}'
  lmp -h | sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - \(.*\)/LAMMPS version: \1/p' | head -1
fi
if [[ $peers == *yade* ]]; then
  echo "Yade (1 thread, best skin): dry $yade_dry_best, wet $yade_wet_best particle-steps/s"
  awk -v a="$ours_rate" -v b="$yade_dry_best" 'BEGIN {printf "ratio pendular / best Yade (dry): %.1f\n", a / b}'
  awk -v a="$ours_wet_rate" -v b="$yade_wet_best" 'BEGIN {printf "ratio pendular / best Yade (wet): %.1f (goal: 20)\n", a / b}'
  yade --version 2>/dev/null | grep -i "yade" | head -1
fi
date -u +"measured %Y-%m-%d %H:%M UTC on $(nproc) cores${PIN:+ (every code pinned to core $PIN)}: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
