#!/usr/bin/env bash
# `pendular run` as a user drives it: a tiny manifest runs, its file opens with h5dump, a second run
# reuses the finished case, and a bad manifest is refused with exit code 2 naming file, line and key;
# `bench` keeps the OpenMP wait setting a user gives and chooses a short spin otherwise.
set -u
program=$1
source_dir=$2
fail() { echo "FAIL: $*"; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# --version: the version and the revision the build was configured from, exit 0.
version=$("$program" --version) || fail "--version exited $?"
grep -qE '^pendular [0-9]+\.[0-9]+\.[0-9]+ \(git ([0-9a-f]{7,}(-dirty)?|unknown)\)$' <<< "$version" \
  || fail "--version printed: $version"

# The repository's inputs are found where the program runs, not where it was built: a copy of the
# program elsewhere finds them in the working directory, or where PENDULAR_HOME says.
mkdir -p "$out/bin" "$out/elsewhere"
cp "$program" "$out/bin/pendular"
(cd "$source_dir" && "$out/bin/pendular" validate --help) | grep -q -- "=$(realpath "$source_dir")/validation/references.yaml" \
  || fail "a copied program does not find references.yaml in the working directory"
(cd "$out/elsewhere" && PENDULAR_HOME="$source_dir" "$out/bin/pendular" theory > /dev/null) \
  || fail "PENDULAR_HOME does not point the program at the cards"

"$program" run "$source_dir/tests/lab/tiny-shear.yaml" --out "$out/results" --jobs 1 2> "$out/log" || fail "run exited $?: $(cat "$out/log")"
case_file="$out/results/tiny-shear/sigma-300Pa_w-0.01.h5"
[ -f "$case_file" ] || fail "no case file"
ls "$out/results/tiny-shear/" | grep -q partial && fail "a .partial file was left behind"
if command -v h5dump > /dev/null; then
  h5dump -H "$case_file" > "$out/dump" || fail "h5dump cannot read the case file"
  grep -q 'DATASET "tau"' "$out/dump" || fail "h5dump shows no tau dataset"
fi
"$program" run "$source_dir/tests/lab/tiny-shear.yaml" --out "$out/results" --jobs 1 2> "$out/log2" || fail "second run exited $?"
grep -q "0 case(s) run (0 resumed), 1 reused" "$out/log2" || fail "the finished case was not reused: $(tail -1 "$out/log2")"
grep -q "0 sample(s) prepared, 1 reused" "$out/log2" || fail "the sample was not reused: $(tail -1 "$out/log2")"

# The tiny run stops at 1.5 mm, short of <d> = 1.65 mm: analyze says it has no steady state.
"$program" analyze "$out/results" > "$out/analysis.md" 2> /dev/null || fail "analyze exited $?"
grep -q "skipped sigma-300Pa_w-0.01.h5: steady_state: no record beyond the start of the steady state" "$out/analysis.md" \
  || fail "analyze did not report the short run: $(cat "$out/analysis.md")"
[ -f "$out/results/analysis/cases.csv" ] || fail "analyze wrote no cases.csv"

mkdir -p "$out/tree/tests/lab" "$out/tree/materials/cards"  # same relative path to the card
cp "$source_dir/materials/cards/simulation-mix.yaml" "$out/tree/materials/cards/"
sed 's/water_content: \[0.01\]/water_content: [0.07]/' "$source_dir/tests/lab/tiny-shear.yaml" > "$out/tree/tests/lab/bad-water.yaml"
err=$("$program" run "$out/tree/tests/lab/bad-water.yaml" --out "$out/bad" 2>&1); code=$?
[ "$code" -eq 2 ] || fail "bad manifest exited $code, expected 2"
case "$err" in *"bad-water.yaml:10: sweep.water_content: every value must lie in the pendular range"*) ;; *) fail "unexpected error: $err" ;; esac
"$program" run /nonexistent.yaml > /dev/null 2>&1; [ $? -eq 2 ] || fail "a missing manifest must exit 2"
# validate: exit 0 when nothing fails, 1 when a check fails.
"$program" validate "$out/results" > "$out/verdicts.md" || fail "validate on the tiny results exited $? (nothing there can fail)"
grep -q "not run" "$out/verdicts.md" || fail "validate reported no check as not run"
sed 's/tolerance: 0.015/tolerance: 0.000001/' "$source_dir/validation/references.yaml" > "$out/strict.yaml"
"$program" validate "$out/results" --references "$out/strict.yaml" > /dev/null; [ $? -eq 1 ] || fail "a failing check must exit 1"
# A results directory that is not there is a usage error (exit 2), not "1 passed, 25 not run" (issue 23, item 12).
"$program" validate "$out/no-such-results" > /dev/null 2>&1; code=$?
[ "$code" -eq 2 ] || fail "validate of a missing directory exited $code, expected 2"
# validate refuses results made from other inputs than the manifest it is given.
"$program" validate "$out/results" --manifest "$source_dir/tests/lab/tiny-shear.yaml" > /dev/null || fail "validate with the run's own manifest exited $?"
sed 's|shear: {velocity: 50 mm/s|shear: {velocity: 30 mm/s|' "$source_dir/tests/lab/tiny-shear.yaml" > "$out/tree/tests/lab/tiny-shear.yaml"
grep -q "velocity: 30 mm/s" "$out/tree/tests/lab/tiny-shear.yaml" || fail "the test could not edit the manifest"
err=$("$program" validate "$out/results" --manifest "$out/tree/tests/lab/tiny-shear.yaml" 2>&1 > /dev/null); code=$?
[ "$code" -eq 2 ] || fail "validate against a changed manifest exited $code, expected 2"
case "$err" in *"sigma-300Pa_w-0.01.h5 was made from other inputs than $out/tree/tests/lab/tiny-shear.yaml (profile quick): line"*"velocity"*) ;;
  *) fail "unexpected refusal: $err" ;; esac
# A stored case made from other inputs is run again, never reused; then it validates against them.
"$program" run "$out/tree/tests/lab/tiny-shear.yaml" --out "$out/results" 2> "$out/log3" || fail "run with the changed manifest exited $?"
grep -q "sigma-300Pa_w-0.01.h5 was made from other inputs (manifest or card changed since); running it again" "$out/log3" \
  || fail "the stale case was not run again: $(tail -2 "$out/log3")"
grep -q "1 case(s) run (0 resumed), 0 reused" "$out/log3" || fail "unexpected summary: $(tail -1 "$out/log3")"
"$program" validate "$out/results" --manifest "$out/tree/tests/lab/tiny-shear.yaml" > /dev/null || fail "the rerun case does not validate against its manifest"

# The OpenMP wait: with no variable set the program starts again with GOMP_SPINCOUNT=1000 (libgomp's
# default spin makes two threads 2-4x slower than one beside another program, tests/bench/README.md); a
# user's own setting is kept. A bed of 500 grains: the box's layer is at least two grains high.
bench=$(env -u GOMP_SPINCOUNT -u OMP_WAIT_POLICY "$program" bench --particles 500 --steps 2 --json --cache-dir "$out/beds" 2> /dev/null) \
  || fail "bench on 500 grains exited $?"
case "$bench" in *'"openmp_wait": "GOMP_SPINCOUNT=1000"'*) ;; *) fail "no spin chosen: $bench" ;; esac
bench=$(env -u GOMP_SPINCOUNT OMP_WAIT_POLICY=passive "$program" bench --particles 500 --steps 2 --json --cache-dir "$out/beds" 2> /dev/null)
case "$bench" in *'"openmp_wait": "OMP_WAIT_POLICY=passive"'*) ;; *) fail "the user's wait policy was not kept: $bench" ;; esac
echo "run CLI: all checks passed"
