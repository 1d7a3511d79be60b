#!/usr/bin/env bash
# A tiny end-to-end reproduce (the manifests' `test` profile): every manifest runs, the report is
# written in Markdown and HTML, every file the report links exists, it holds the verdicts, and the
# HTML loads in chromium without an error (browser_check.sh).
set -u
program=$1
fail() { echo "FAIL: $*"; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$program" reproduce --profile test --out "$out/results" --jobs 2 2> "$out/log" || fail "reproduce exited $?: $(tail -5 "$out/log")"
report="$out/results/report"
[ -s "$report/report.md" ] || fail "no report.md"
[ -s "$report/report.html" ] || fail "no report.html"
links=$(grep -o '](\([^)]*\))' "$report/report.md" | sed 's/^](//; s/)$//' | grep -v '^#' | sort -u)  # files; anchors are the browser's
[ -n "$links" ] || fail "the report links nothing"
for f in $links; do [ -s "$report/$f" ] || fail "the report links $f, which is missing"; done
for figure in fig8 fig9 fig10a fig10b fig12 fig13a fig13b fig13c fig14a fig14b fig16 fig17; do
  [ -s "$report/$figure.png" ] && [ -s "$report/$figure.svg" ] && [ -s "$report/$figure.gp" ] || fail "$figure is incomplete"
done
for render in fig11a fig11b; do [ -s "$report/$render.png" ] || fail "no $render render (OSMesa)"; done
grep -q "^### Fig. 11(a)" "$report/report.md" || fail "the report does not show Fig. 11"
grep -q "^### Stability map" "$report/report.md" || fail "the report does not show the stability map"
[ -s "$report/stability.png" ] && [ -s "$report/stability_map.csv" ] || fail "the stability map is incomplete"
grep -q "^### Speed against accuracy" "$report/report.md" || fail "the report does not show the speed/accuracy chart"
grep -q "^## Speed against accuracy" "$report/report.md" || fail "the report has no speed/accuracy table"
[ -s "$report/speed_accuracy.png" ] && [ -s "$report/speed_accuracy.csv" ] || fail "the speed/accuracy chart is incomplete"
# Test profile: the base scene and the 0.1 mm scene, each its knob's value once -> two table rows.
[ "$(grep -c '^| output interval |' "$report/report.md")" = 2 ] || fail "expected 2 speed/accuracy rows for the test profile's knob"
# Its knob records the same trajectory less often: every record of the 0.1 mm scene is the base
# scene's record at the same shear distance, bit for bit, dry and wet (a knob that leaked into the
# dynamics would fail this). Whether the study's check then passes depends on the realization: c is
# the difference of two noisy steady states, a few Pa in some 558-grain samples, and the sampling
# alone can move it by more than its band. So the check must give a verdict, not a pass.
records() {  # "distance tau", one record a line, at full precision
  h5dump -m %.17g -y -w 0 -d /series/shear_distance -d /series/tau "$1" |
    awk '/^ *DATASET/ {k++} /DATA \{/ {getline; if ($0 ~ /[0-9]/) {gsub(/ /, ""); line[k] = $0}}
         END {n = split(line[1], d, ","); split(line[2], t, ","); for (i = 1; i <= n; i++) print d[i], t[i]}'
}
for w in 0 0.01; do
  study="$out/results/speed-accuracy"
  awk 'NR == FNR {base[$1] = $2; next} {n++; if (!($1 in base) || base[$1] != $2) bad++} END {exit !(n > 2 && bad == 0)}' \
    <(records "$study/base/sigma-300Pa_w-$w.h5") <(records "$study/interval-0.1mm/sigma-300Pa_w-$w.h5") ||
    fail "w = $w: the 0.1 mm output interval's records are not the base scene's (the knob changed the trajectory)"
done
grep -Eq "^\| speed.chosen_within \| (pass|fail) \| one packing \| [0-9.e+-]+ \|" "$report/report.md" ||
  fail "the study's check gave no verdict: $(grep '^| speed.chosen_within |' "$report/report.md")"
# The savings the profile takes, each with its cost in c, tau_m and mu (the test study chooses a 0.1 mm
# output interval against its 0.05 mm reference).
grep -Eq "^The savings this profile's manifests take, .*output interval 0.1 mm against 0.05 mm: c [+-][0-9.]+ %, tau_m [+-][0-9.]+ %, mu [+-][0-9.]+, [0-9.e+-]+ times cheaper" \
  "$report/report.md" || fail "the report does not list the savings the profile takes: $(grep -i 'savings' "$report/report.md")"
grep -q "^| table2.c_th | pass" "$report/report.md" || fail "no Table II verdict"
# sigma two ways: against N/S alone the intercept is higher by about mu times the weight above the
# shear plane over S, so with mu > 0 every c_load_only exceeds its c.
head -1 "$report/fig10b.csv" | grep -q "c_load_only_Pa" || fail "fig10b.csv has no fit against N/S alone"
awk -F, 'NR > 1 {n++; if (!($6 > 0 && $4 > $2)) bad++} END {exit !(n >= 1 && bad == 0)}' "$report/fig10b.csv" ||
  fail "a fit against N/S alone has no higher intercept than at the shear plane: $(cat "$report/fig10b.csv")"
grep -q "data:image/png;base64," "$report/report.html" || fail "the HTML does not embed its figures"
grep -q "checks: \*\*" "$report/report.md" || fail "no summary line"
# The reference values and cards are read once, at the start, and kept as used.
cmp -s "$report/inputs/references.yaml" "$(dirname "$0")/../../validation/references.yaml" || fail "report/inputs/references.yaml is not the references used"
[ -s "$report/inputs/cards/simulation-mix.yaml" ] || fail "report/inputs/cards holds no simulation-mix card"
# The first screen: one row per figure and table of the paper, each with its checks' verdicts.
[ "$(sed -n '/^## What reproduces/,/^## /p' "$report/report.md" | grep -c -E '^\| (Fig\. [0-9]+|Table II|text) \|')" -eq 11 ] ||
  fail "the summary does not hold the paper's 11 figures and tables: $(sed -n '/^## What reproduces/,/^## /p' "$report/report.md")"
grep -q "^| Fig. 8 | capillary force of one bridge | kappa 0.4 +- 3.2 %" "$report/report.md" || fail "the summary's Fig. 8 row lacks the paper's kappa"
grep -q "href='#fig-8'><img alt='Fig. 8 (thumbnail)'" "$report/report.html" || fail "the summary has no thumbnail linking to Fig. 8"
# The cost table: this run's wall time and what the case files record; a report-only run (nothing
# run) still shows the recorded cost of every stored case.
grep -Eq '^\| yield-loci \| [0-9]+ \| 0 \| [0-9.e+]+ \| [1-9][0-9]* \| [0-9]+ \|$' "$report/report.md" ||
  fail "no cost row for yield-loci: $(grep '^| yield-loci |' "$report/report.md")"
"$program" reproduce --report-only --out "$out/results" 2>> "$out/log" || fail "reproduce --report-only exited $?"
grep -Eq '^\| yield-loci \|  \|  \|  \| [1-9][0-9]* \| [0-9]+ \|$' "$report/report.md" ||
  fail "report-only lost the recorded cost: $(grep '^| yield-loci |' "$report/report.md")"
grep -q "^Profile \*\*test\*\*" "$report/report.md" || fail "report-only without --profile did not name the stored results' profile"
# What a reader sees: the HTML in a real browser, every image and link loaded, no console error; the
# screenshot stays under build/ (beside the program) for a look.
"$(dirname "$0")/browser_check.sh" "$report" "$(dirname "$program")/report-screenshot.png" || exit 1
echo "reproduce CLI: all checks passed ($(grep -c '^| ' "$report/report.md") table rows)"
