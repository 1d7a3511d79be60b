#!/usr/bin/env bash
# A case killed with SIGKILL mid-shear and continued with --resume ends with the same series, bit for
# bit, as an uninterrupted run, and records the wall time of both segments; SIGTERM writes a
# checkpoint and exits with code 4 and a resume hint.
set -u
program=$1
source_dir=$2
fail() { echo "FAIL: $*"; exit 1; }
command -v h5dump > /dev/null || { echo "h5dump missing (install hdf5-tools)"; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
manifest="$source_dir/tests/lab/tiny-shear.yaml"
series() { h5dump -d /series/tau -d /series/shear_distance -d /series/z_gap "$1" | grep -v HDF5; }

# Reference: uninterrupted.
"$program" run "$manifest" --out "$out/straight" 2> /dev/null || fail "uninterrupted run failed"
ref="$out/straight/tiny-shear/sigma-300Pa_w-0.01.h5"

# Killed: prepare first (so the kill lands in the shear), then shear with frequent checkpoints.
"$program" prepare "$manifest" --out "$out/killed" 2> /dev/null || fail "prepare failed"
# The kill comes 0.1 s after the first checkpoint (0.2 s into the shear), so that records after it are
# lost and redone; the whole shear takes about a second here (0.5 s more once outran it).
"$program" run "$manifest" --out "$out/killed" --checkpoint-every 0.2 2> "$out/log" &
pid=$!
checkpoint="$out/killed/tiny-shear/sigma-300Pa_w-0.01.h5.checkpoint"
for _ in $(seq 1 400); do [ -f "$checkpoint" ] && break; sleep 0.02; done
[ -f "$checkpoint" ] || fail "no checkpoint appeared"
sleep 0.1
kill -9 "$pid"; wait "$pid" 2> /dev/null
[ -f "$out/killed/tiny-shear/sigma-300Pa_w-0.01.h5" ] && fail "the killed run finished before the kill; nothing tested"
attribute() { h5dump -a "/$2" "$1" 2> /dev/null | sed -n 's/.*(0): \([0-9.e+-]*\).*/\1/p'; }
killed_wall=$(attribute "$checkpoint" wall_time_s)
[ -n "$killed_wall" ] || fail "the checkpoint records no wall time"
"$program" run "$manifest" --out "$out/killed" --resume 2> "$out/log2" || fail "resume failed: $(tail -3 "$out/log2")"
grep -q "resuming from" "$out/log2" || fail "did not resume from the checkpoint"
resumed="$out/killed/tiny-shear/sigma-300Pa_w-0.01.h5"
[ -f "$resumed" ] || fail "no result after resume"
[ -f "$checkpoint" ] && fail "the checkpoint was left behind"
[ "$(series "$ref")" = "$(series "$resumed")" ] || fail "resumed series differ from the uninterrupted run"
# The case's cost is both segments': the killed one up to its checkpoint, and the resumed one.
resumed_wall=$(attribute "$resumed" wall_time_s)
[ "$(attribute "$resumed" earlier_wall_time_s)" = "$killed_wall" ] ||
  fail "the resumed case counts $(attribute "$resumed" earlier_wall_time_s) s before the resume, its checkpoint $killed_wall s"
awk -v a="$resumed_wall" -v b="$killed_wall" 'BEGIN {exit !(a > b && b > 0)}' ||
  fail "the resumed case records $resumed_wall s of wall time, the killed segment alone $killed_wall s"
[ "$(attribute "$ref" earlier_wall_time_s)" = 0 ] || fail "an uninterrupted case counts time before a resume"

# A preparation killed with SIGKILL after a checkpoint and continued with --resume gives the same
# sample, bit for bit, as the uninterrupted run's.
sample_data() { h5dump -d /position -d /free_liquid -d /bond_pairs -d /bond_volume "$1" | grep -v HDF5; }
"$program" prepare "$manifest" --out "$out/prep" --checkpoint-every 0.2 2> "$out/log4" &
pid=$!
for _ in $(seq 1 300); do ls "$out"/prep/samples/*.checkpoint > /dev/null 2>&1 && break; sleep 0.02; done
ls "$out"/prep/samples/*.checkpoint > /dev/null 2>&1 || fail "no preparation checkpoint appeared"
sleep 0.3
kill -9 "$pid"; wait "$pid" 2> /dev/null
ref_sample=$(ls "$out"/straight/samples/sample-*.h5)
name=$(basename "$ref_sample")
if [ -f "$out/prep/samples/$name" ]; then
  echo "note: the preparation finished before the kill; the preparation resume was not exercised"
else
  prep_killed_wall=$(attribute "$(ls "$out"/prep/samples/*.checkpoint | head -1)" wall_time_s)
  [ -n "$prep_killed_wall" ] || fail "the preparation checkpoint records no wall time"
  "$program" prepare "$manifest" --out "$out/prep" --resume 2> "$out/log5" || fail "prepare --resume failed: $(tail -3 "$out/log5")"
  grep -q "resuming the" "$out/log5" || fail "the preparation did not resume from its checkpoint"
  [ -f "$out/prep/samples/$name" ] || fail "no sample after the resumed preparation"
  ls "$out"/prep/samples/*.checkpoint > /dev/null 2>&1 && fail "the preparation checkpoint was left behind"
  [ "$(sample_data "$ref_sample")" = "$(sample_data "$out/prep/samples/$name")" ] || fail "the resumed sample differs from the uninterrupted one"
  prep_wall=$(attribute "$out/prep/samples/$name" preparation_wall_time_s)
  [ "$(attribute "$out/prep/samples/$name" preparation_earlier_wall_time_s)" = "$prep_killed_wall" ] ||
    fail "the resumed sample does not count its checkpoint's $prep_killed_wall s of preparation"
  awk -v a="$prep_wall" -v b="$prep_killed_wall" 'BEGIN {exit !(a > b && b > 0)}' ||
    fail "the resumed sample records $prep_wall s of preparation, the killed segment alone $prep_killed_wall s"
fi

# SIGTERM: a clean stop with a checkpoint and a hint.
"$program" prepare "$manifest" --out "$out/term" 2> /dev/null
"$program" run "$manifest" --out "$out/term" --checkpoint-every 1000 2> "$out/log3" &
pid=$!
sleep 2.5
kill -TERM "$pid"; wait "$pid"; code=$?
if [ -f "$out/term/tiny-shear/sigma-300Pa_w-0.01.h5" ]; then
  echo "note: the SIGTERM run finished before the signal; the stop path was not exercised"
else
  [ "$code" -eq 4 ] || fail "SIGTERM exit code $code, expected 4"
  grep -q -- "--resume" "$out/log3" || fail "no resume hint"
  [ -f "$out/term/tiny-shear/sigma-300Pa_w-0.01.h5.checkpoint" ] || fail "SIGTERM left no checkpoint"
  "$program" run "$manifest" --out "$out/term" --resume 2> /dev/null || fail "resume after SIGTERM failed"
  [ "$(series "$ref")" = "$(series "$out/term/tiny-shear/sigma-300Pa_w-0.01.h5")" ] || fail "series after SIGTERM differ"
fi
echo "resume CLI: all checks passed"
