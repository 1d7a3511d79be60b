#!/usr/bin/env bash
# Nothing lost, nothing silent (issue "faults"): a small reproduction killed with SIGKILL at several
# moments (preparation, shearing, analysis) and resumed ends with the same results as an
# uninterrupted one, bit for bit; SIGTERM stops it cleanly with a resume hint; a second process on
# the same directory is refused; a full disk or an unwritable directory is named and corrupts nothing.
set -u
program=$1
source_dir=$2
fail() { echo "FAIL: $*"; exit 1; }
out=$(mktemp -d)
trap 'kill -9 $(jobs -p) 2> /dev/null; rm -rf "$out"' EXIT
export OMP_NUM_THREADS=2  # the same thread count for every run: results are compared bit for bit
reproduce_args=(reproduce --profile test --jobs 2 --checkpoint-every 1 --out)  # run directly, so that $! is pendular itself

# Objects that differ between two HDF5 files, less those that record the run rather than the result
# (wall times, the sample's path, whether a case was resumed, and the content digest that covers them).
differing() {
  h5diff -r "$1" "$2" | awk '/^(attribute|dataset|group)/ {what = $0} /differences found/ {if ($1 != "0") print what}' \
    | grep -v -E "<(wall_time_s|earlier_wall_time_s|preparation_wall_time_s|preparation_earlier_wall_time_s|sample_file|resumed|content_digest) of|<\/wall_time>" || true
}
# Every file with a final name opens: a partial one only ever carries the .partial suffix.
all_whole() {
  local f
  while IFS= read -r f; do
    h5dump -H "$f" > /dev/null 2>&1 || fail "$f has its final name but does not open (killed at $1)"
  done < <(find "$out/killed" -name '*.h5')
}

"$program" "${reproduce_args[@]}" "$out/reference" 2> "$out/reference.log" || fail "the uninterrupted reproduction exited $?: $(tail -3 "$out/reference.log")"

# Waits (up to 5 minutes) until a file matching the pattern is written under the killed run's
# directory after the current start.
wait_for() {
  local k
  for k in $(seq 1 1500); do
    [ -n "$(find "$out/killed" -name "$1" -newer "$out/started" 2> /dev/null | head -1)" ] && return 0
    sleep 0.2
  done
  fail "no $1 appeared within 5 minutes"
}
# SIGKILL during the preparation (2 s in), then twice in the middle of a shear (once a checkpoint
# exists, which needs a case running for a second; samples have checkpoints too, so the case
# files are named), each restart reusing what was finished.
for moment in preparation shear shear-again; do
  touch "$out/started"
  sleep 0.01
  "$program" "${reproduce_args[@]}" "$out/killed" 2>> "$out/killed.log" &
  pid=$!
  if [ "$moment" = preparation ]; then sleep 2; else wait_for 'sigma-*.h5.checkpoint'; sleep 0.5; fi
  kill -9 $pid 2> /dev/null
  wait $pid 2> /dev/null
  all_whole "$moment"
done
"$program" "${reproduce_args[@]}" "$out/killed" 2>> "$out/killed.log" || fail "the resumed reproduction exited $?: $(tail -3 "$out/killed.log")"
grep -q ": resuming from " "$out/killed.log" || fail "no case was resumed from a checkpoint: the kills missed every shear"
# Killed during the analysis and report (every case reused), then finished.
rm -rf "$out/killed/report"
"$program" "${reproduce_args[@]}" "$out/killed" 2>> "$out/killed.log" &
sleep 1
kill -9 $! 2> /dev/null
wait $! 2> /dev/null
"$program" "${reproduce_args[@]}" "$out/killed" 2>> "$out/killed.log" || fail "the reproduction after a kill in the analysis exited $?"

count=0
while IFS= read -r ref; do
  rel=${ref#"$out/reference/"}
  [ -f "$out/killed/$rel" ] || fail "$rel is missing after the interrupted runs"
  diff=$(differing "$ref" "$out/killed/$rel")
  [ -z "$diff" ] || fail "$rel differs from the uninterrupted run: $diff"
  count=$((count + 1))
done < <(find "$out/reference" -name '*.h5' | sort)
[ "$count" -gt 5 ] || fail "only $count result files compared"
[ -z "$(find "$out/killed" -name '*.partial*')" ] || fail "a .partial file outlived the finished run"
# (Verdicts name their results directory; only that may differ.)
"$program" validate "$out/reference" 2> /dev/null | sed "s|$out/reference|DIR|g" > "$out/ref.verdicts"
"$program" validate "$out/killed" 2> /dev/null | sed "s|$out/killed|DIR|g" > "$out/killed.verdicts"
cmp -s "$out/ref.verdicts" "$out/killed.verdicts" || fail "the verdicts differ: $(diff "$out/ref.verdicts" "$out/killed.verdicts" | head -5)"
cmp -s "$out/reference/report/fig13.csv" "$out/killed/report/fig13.csv" || fail "the report's data differ"

# SIGTERM: a checkpoint, a clean exit (code 4) and how to resume.
"$program" "${reproduce_args[@]}" "$out/term" 2> "$out/term.log" &
pid=$!
sleep 8
kill -TERM $pid
wait $pid; code=$?
[ "$code" -eq 4 ] || fail "SIGTERM: exit code $code, expected 4 ($(tail -2 "$out/term.log"))"
grep -q "interrupted; run the same command again to continue from the checkpoints" "$out/term.log" || fail "SIGTERM: no resume hint"

# Two processes on one directory: the second is refused while the first runs.
"$program" "${reproduce_args[@]}" "$out/term" 2> /dev/null &
pid=$!
sleep 1
err=$("$program" "${reproduce_args[@]}" "$out/term" 2>&1 > /dev/null); code=$?
kill -9 $pid 2> /dev/null; wait $pid 2> /dev/null
[ "$code" -ne 0 ] || fail "a second reproduce on the same directory was not refused"
case "$err" in *"$out/term is in use by another pendular process (pid $pid: reproduce --profile test"*) ;; *) fail "unexpected lock message: $err" ;; esac

# An unwritable output directory is named.
err=$("$program" run "$source_dir/tests/lab/tiny-shear.yaml" --out /proc/pendular-results 2>&1 > /dev/null); code=$?
[ "$code" -eq 1 ] || fail "an unwritable directory exited $code"
case "$err" in *"cannot create the output directory /proc/pendular-results"*) ;; *) fail "unexpected error: $err" ;; esac

# A full disk (a file size limit stands in for it): the new case fails with its path named, the
# finished results beside it are untouched and nothing half-written remains.
"$program" run "$source_dir/tests/lab/tiny-shear.yaml" --out "$out/full" 2> /dev/null || fail "tiny run exited $?"
mkdir -p "$out/tree/tests/lab" "$out/tree/materials/cards"
cp "$source_dir/materials/cards/simulation-mix.yaml" "$out/tree/materials/cards/"
sed 's/confining_stress: \[300 Pa\]/confining_stress: [400 Pa]/' "$source_dir/tests/lab/tiny-shear.yaml" > "$out/tree/tests/lab/tiny-400.yaml"
before=$(cd "$out/full" && find . -name '*.h5' -exec md5sum {} + | sort)
err=$(trap '' XFSZ; ulimit -f 64; "$program" run "$out/tree/tests/lab/tiny-400.yaml" --out "$out/full" 2>&1 > /dev/null); code=$?
[ "$code" -ne 0 ] || fail "a write beyond the size limit did not fail"
case "$err" in *"cannot write $out/full/tiny-shear/sigma-400Pa_w-0.01.h5"*"(disk full?)"*) ;; *) fail "unexpected disk-full error: $(echo "$err" | tail -2)" ;; esac
after=$(cd "$out/full" && find . -name '*.h5' -exec md5sum {} + | sort)
[ "$before" = "$after" ] || fail "files that were there before changed"
[ -z "$(find "$out/full" -name '*.partial*')" ] || fail "a .partial file was left behind by the failed write"
echo "faults CLI: all checks passed ($count result files identical after 4 kills)"
