#!/usr/bin/env bash
# The rate criterion over five samples (tests/bench/tangential-rate-seeds.yaml): runs it with seeds
# 1 to 5 (a copy per seed under DIR/manifests, the card's path made absolute), writes each one's
# study table (`analyze`: DIR/seedN/analysis/tangential-rate-seeds_study.csv) and prints, per
# velocity, the mean over the samples of tau_m dry, tau_m wet and c with their standard errors, and
# their change against a quarter of the velocity. Not a test: a benchmark (about 10 minutes on two
# cores). Usage: rate_seeds.sh PROGRAM DIR [JOBS]
set -euo pipefail
program=$1
out=$2
jobs=${3:-2}
template="$(dirname "$0")/tangential-rate-seeds.yaml"
card=$(realpath "$(dirname "$0")/../../materials/cards/simulation-mix.yaml")
mkdir -p "$out/manifests"
for seed in 1 2 3 4 5; do
  manifest="$out/manifests/tangential-rate-seeds-$seed.yaml"
  sed -e "s|^material: .*|material: $card|" -e "s|preparation: {seed: 1,|preparation: {seed: $seed,|" "$template" > "$manifest"
  grep -q "seed: $seed," "$manifest" || { echo "rate_seeds.sh: could not set the seed in $manifest"; exit 1; }
  "$program" run "$manifest" --profile paper --out "$out/seed$seed" --jobs "$jobs"
  "$program" analyze "$out/seed$seed" > /dev/null
done
# Columns of the study CSV: knob,value,scene,reference,cost_s(5),tau_dry_Pa(6),tau_wet_Pa(7),c_Pa(8),...
cat "$out"/seed*/analysis/tangential-rate-seeds_study.csv | awk -F, '
  $1 == "\"shear velocity\"" {
    v = $2; gsub(/"| mm\/s/, "", v); v += 0
    n[v]++; dry[v] += $6; wet[v] += $7; c[v] += $8
    dry2[v] += $6 * $6; wet2[v] += $7 * $7; c2[v] += $8 * $8; cost[v] += $5
  }
  function se(s, s2, k) { return k > 1 ? sqrt((s2 - s * s / k) / (k - 1) / k) : 0 }
  END {
    printf "| v (mm/s) | samples | tau_m dry (Pa) | tau_m wet (Pa) | c (Pa) | change against v/4: dry, wet, c | cost a sample (s) |\n"
    printf "| --- | --- | --- | --- | --- | --- | --- |\n"
    for (v = 2.5; v <= 40; v *= 2) {
      if (!(v in n)) continue
      k = n[v]; q = v / 4
      change = "";
      if (q in n) change = sprintf("%+.1f %%, %+.1f %%, %+.1f %%", 100 * (dry[v] / k / (dry[q] / n[q]) - 1),
                                   100 * (wet[v] / k / (wet[q] / n[q]) - 1), 100 * (c[v] / k / (c[q] / n[q]) - 1))
      printf "| %g | %d | %.1f +- %.1f | %.1f +- %.1f | %.1f +- %.1f | %s | %.0f |\n", v, k, dry[v] / k, se(dry[v], dry2[v], k),
             wet[v] / k, se(wet[v], wet2[v], k), c[v] / k, se(c[v], c2[v], k), change, cost[v] / k
    }
  }'
