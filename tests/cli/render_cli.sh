#!/usr/bin/env bash
# `pendular render` as a user drives it: the three network images and a grain view of a tiny run,
# the same bytes on a second render, a frame per snapshot, and one-line errors with exit code 2.
set -u
program=$1
source_dir=$2
fail() { echo "FAIL: $*"; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

"$program" run "$source_dir/tests/lab/tiny-shear.yaml" --out "$out/results" --jobs 1 2> "$out/log" || fail "run exited $?: $(cat "$out/log")"
case_file="$out/results/tiny-shear/sigma-300Pa_w-0.01.h5"

"$program" render "$case_file" --size 500x400 --out "$out/net.png" > "$out/render.log" || fail "render exited $?"
for kind in compressive tensile combined; do
  [ -s "$out/net-$kind.png" ] || fail "no $kind image"
  grep -q "wrote $out/net-$kind.png (500x400): [0-9]* bonds drawn, [0-9]* weaker left out; rendered in" "$out/render.log" \
    || fail "no report line for $kind: $(cat "$out/render.log")"
done
cmp -s "$out/net-compressive.png" "$out/net-tensile.png" && fail "compressive and tensile images are identical"
ls "$out" | grep -q partial && fail "a .partial image was left behind"
"$program" render "$case_file" --size 500x400 --network compressive --out "$out/again.png" > /dev/null || fail "second render exited $?"
cmp -s "$out/net-compressive.png" "$out/again.png" || fail "rendering the same snapshot twice gave different bytes"

"$program" render "$case_file" --what grains --colour displacement --camera orbit --size 400x300 --out "$out/grains.png" \
  > /dev/null || fail "grains render exited $?"
[ -s "$out/grains.png" ] || fail "no grains image"

"$program" render "$case_file" --sequence "$out/frames" --size 300x240 > "$out/seq.log" || fail "sequence exited $?"
[ -s "$out/frames/frame-000-compressive.png" ] || [ -s "$out/frames/frame-000.png" ] || fail "no first frame: $(ls "$out/frames")"

expect_usage_error() {  # exit 2 and the message fragment
  local fragment=$1; shift
  local err code
  err=$("$program" render "$@" 2>&1 > /dev/null); code=$?
  [ "$code" -eq 2 ] || fail "render $* exited $code, expected 2 ($err)"
  case "$err" in *"$fragment"*) ;; *) fail "render $*: expected '$fragment' in: $err" ;; esac
  [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || fail "render $*: the error is not one line: $err"
}
expect_usage_error "--size: expected WxH" "$case_file" --size 10x10
expect_usage_error "--slab: expected Y0:THICKNESS" "$case_file" --slab 3
expect_usage_error "--slab: expected a length such as 3.3 (mm)" "$case_file" --slab 0:thick
expect_usage_error "--what: " "$case_file" --what forces
expect_usage_error "case_file: File does not exist" /nonexistent.h5
err=$("$program" render "$case_file" --snapshot 7 2>&1 > /dev/null); code=$?
[ "$code" -eq 1 ] || fail "a missing snapshot exited $code, expected 1"
case "$err" in *"snapshot 7 asked for, the file holds 1"*) ;; *) fail "unexpected error: $err" ;; esac
echo "render CLI: all checks passed"
