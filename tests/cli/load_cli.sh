#!/usr/bin/env bash
# The load test: a sweep of 100 tiny cases through `run --jobs 2` finishes with every case stored
# exactly once and none lost, and the analysis counts all 100.
set -u
program=$1
source_dir=$2
fail() { echo "FAIL: $*"; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$program" run "$source_dir/tests/lab/load-100.yaml" --out "$out/results" --jobs 2 2> "$out/log" || fail "run exited $?: $(tail -3 "$out/log")"
grep -q "load-100: 4 sample(s) prepared, 0 reused, 0 failed; 100 case(s) run (0 resumed), 0 reused, 0 failed, 0 interrupted" "$out/log" \
  || fail "unexpected summary: $(tail -1 "$out/log")"
dir="$out/results/load-100"
[ "$(ls "$dir" | grep -c '\.h5$')" -eq 100 ] || fail "$(ls "$dir" | grep -c '\.h5$') case files, expected 100"
[ -z "$(ls "$dir" | grep -v '\.h5$')" ] || fail "left behind: $(ls "$dir" | grep -v '\.h5$' | head -3)"
# Each (stress, water content) once: the names are the expected set, and every file is whole and its own case.
expected=$(for w in 0 0.001 0.01 0.02; do for s in $(seq 200 20 680); do echo "sigma-${s}Pa_w-${w}.h5"; done; done | sort)
[ "$(ls "$dir" | sort)" = "$expected" ] || fail "the case files are not the 100 expected ones"
for f in "$dir"/*.h5; do
  name=$(basename "$f" .h5)
  h5dump -a case "$f" 2> /dev/null | grep -q "\"$name\"" || fail "$f does not open or holds another case"
done
"$program" analyze "$out/results" > "$out/analysis.md" 2> /dev/null || fail "analyze exited $?"
grep -q "^100 case file(s): " "$out/analysis.md" || fail "the analysis does not count 100 cases: $(sed -n 3p "$out/analysis.md")"
# A second run stores nothing twice: every case is reused.
"$program" run "$source_dir/tests/lab/load-100.yaml" --out "$out/results" --jobs 2 2> "$out/log2" || fail "second run exited $?"
grep -q "0 case(s) run (0 resumed), 100 reused" "$out/log2" || fail "the second run did not reuse all 100: $(tail -1 "$out/log2")"
echo "load CLI: all checks passed (100 cases stored once each)"
