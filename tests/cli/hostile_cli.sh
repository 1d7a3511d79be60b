#!/usr/bin/env bash
# Hostile and careless inputs at the command line (issue "hostile inputs"): nothing is written
# through a symbolic link planted in the results directory, --out / is refused, devices, FIFOs and
# link loops given as manifests are refused at once, as is a FIFO where a result file goes (run sets
# it aside; analyze, validate and plan do not wait on it), and exit codes say what happened.
set -u
program=$1
source_dir=$2
fail() { echo "FAIL: $*"; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
capillary=("$source_dir/experiments/capillary-law.yaml" --profile test)

# A victim outside the results directory, and links to it where pendular writes.
echo "precious" > "$out/victim"
mkdir -p "$out/r1/capillary-law"
ln -s "$out/victim" "$out/r1/capillary-law/curves.h5.partial"
"$program" run "${capillary[@]}" --out "$out/r1" 2> "$out/log1" || fail "a planted .partial link stopped the run: $(cat "$out/log1")"
[ "$(cat "$out/victim")" = precious ] || fail "the .partial link's target was written"
[ -f "$out/r1/capillary-law/curves.h5" ] && [ ! -L "$out/r1/capillary-law/curves.h5" ] || fail "no curves.h5 of its own"

mkdir -p "$out/r2"
ln -s "$out/victim" "$out/r2/.pendular.lock"
"$program" run "${capillary[@]}" --out "$out/r2" 2> "$out/log2"
code=$?
[ "$code" -ne 0 ] || fail "a lock that is a link was accepted"
grep -q ".pendular.lock is a symbolic link" "$out/log2" || fail "the lock link was not named: $(cat "$out/log2")"
[ "$(cat "$out/victim")" = precious ] || fail "the lock link's target was truncated"

mkdir -p "$out/r3" "$out/elsewhere"
"$program" run "${capillary[@]}" --out "$out/r3" 2> /dev/null || fail "a plain run failed"
rm -rf "$out/r3/capillary-law"
ln -s "$out/elsewhere" "$out/r3/capillary-law"
"$program" run "${capillary[@]}" --out "$out/r3" 2> "$out/log3" && fail "an experiment directory that is a link was written into"
grep -q "is a symbolic link inside the results directory" "$out/log3" || fail "the directory link was not named: $(cat "$out/log3")"
[ -z "$(ls -A "$out/elsewhere")" ] || fail "files were written through the directory link"

# The results directory itself may be a link (the user chose it).
mkdir -p "$out/real"
ln -s "$out/real" "$out/r4"
"$program" run "${capillary[@]}" --out "$out/r4" 2> "$out/log4" || fail "--out given as a link failed: $(cat "$out/log4")"
[ -f "$out/real/capillary-law/curves.h5" ] || fail "--out as a link: no results in its target"

"$program" run "${capillary[@]}" --out / 2> "$out/log5" && fail "--out / was accepted"
grep -q "is the root of the filesystem" "$out/log5" || fail "--out / not explained: $(cat "$out/log5")"
[ ! -e /capillary-law ] || fail "--out / wrote /capillary-law"

# Inputs that are not regular files: refused at once (timeout guards a hang), exit 2.
mkfifo "$out/fifo.yaml"
ln -s "$out/loop-b.yaml" "$out/loop-a.yaml"
ln -s "$out/loop-a.yaml" "$out/loop-b.yaml"
for input in /dev/zero /dev/urandom "$out/fifo.yaml" "$out/loop-a.yaml"; do
  timeout 20 "$program" prepare "$input" --out "$out/r6" 2> "$out/log6"
  code=$?
  [ "$code" -eq 2 ] || fail "$input: exit $code, expected 2 ($(cat "$out/log6"))"
  grep -q -E "not a regular file|a loop of symbolic links" "$out/log6" || fail "$input: $(cat "$out/log6")"
done
# Exit codes say what happened: a preparation whose every sample stops on a fault exits 3, not 0
# (a lid load of 1 MPa on the tiny cell presses grains into the lid beyond the engine's bound).
mkdir -p "$out/tree/tests/lab" "$out/tree/materials/cards"
cp "$source_dir/materials/cards/simulation-mix.yaml" "$out/tree/materials/cards/"
sed 's/consolidation_stress: 300 Pa/consolidation_stress: 1e6 Pa/' "$source_dir/tests/lab/tiny-shear.yaml" > "$out/tree/tests/lab/fault.yaml"
"$program" prepare "$out/tree/tests/lab/fault.yaml" --out "$out/r7" 2> "$out/log7"
code=$?
[ "$code" -eq 3 ] || fail "every sample failed, but prepare exited $code: $(tail -2 "$out/log7")"
grep -q "0 sample(s) prepared, 0 reused, 1 failed" "$out/log7" || fail "the failed sample was not counted: $(tail -1 "$out/log7")"

# The resume hint is a command a shell runs as printed, even with a space and a quote in --out.
cp "$source_dir/tests/lab/tiny-shear.yaml" "$out/tree/tests/lab/tiny shear.yaml"
odd="$out/results with a space and a ' quote"
"$program" prepare "$out/tree/tests/lab/tiny shear.yaml" --out "$odd" 2> "$out/log8" &
pid=$!
sleep 1
kill -TERM $pid
wait $pid
code=$?
[ "$code" -eq 4 ] || fail "an interrupted prepare exited $code, expected 4: $(tail -2 "$out/log8")"
hint=$(sed -n 's/.*interrupted; continue with: pendular //p' "$out/log8")
[ -n "$hint" ] || fail "no resume hint: $(tail -2 "$out/log8")"
eval "set -- $hint"
"$program" "$@" 2> "$out/log9" || fail "the resume hint, run as printed, exited $?: $hint"
grep -q "1 sample(s) prepared" "$out/log9" || fail "the resume hint did not finish the sample: $(tail -1 "$out/log9")"

# Integrity: a case file whose tau was changed on disk, and a sample with a flipped byte, are named
# by validate (which refuses to judge them) and set aside by run, which redoes them; nothing else stops.
if command -v h5dump > /dev/null; then
  tiny=("$source_dir/tests/lab/tiny-shear.yaml" --out "$out/r10" --jobs 1)
  "$program" run "${tiny[@]}" 2> "$out/log10" || fail "the tiny shear failed: $(tail -2 "$out/log10")"
  case_file="$out/r10/tiny-shear/sigma-300Pa_w-0.01.h5"
  sample=$(ls "$out/r10"/samples/sample-*.h5)
  flip() {  # the first byte of a contiguous dataset, changed in place
    local offset
    offset=$(h5dump -p -H -d "$2" "$1" | awk '/OFFSET/ {print $2; exit}')
    [ -n "$offset" ] || fail "no offset for $2 in $1"
    printf '\x5a' | dd of="$1" bs=1 seek="$offset" count=1 conv=notrunc status=none
  }
  flip "$case_file" /series/tau
  flip "$sample" /position
  "$program" validate "$out/r10" --manifest "$source_dir/tests/lab/tiny-shear.yaml" > /dev/null 2> "$out/log11"
  code=$?
  [ "$code" -eq 2 ] || fail "validate of an edited case exited $code: $(tail -2 "$out/log11")"
  grep -q "sigma-300Pa_w-0.01.h5 has changed since pendular wrote it" "$out/log11" || fail "validate did not name the edited case: $(cat "$out/log11")"
  "$program" run "${tiny[@]}" 2> "$out/log12" || fail "a rerun over damaged files exited $?: $(tail -2 "$out/log12")"
  grep -q "set aside as $case_file.rejected" "$out/log12" || fail "the edited case was not set aside: $(cat "$out/log12")"
  grep -q "set aside as $sample.rejected" "$out/log12" || fail "the damaged sample was not set aside: $(cat "$out/log12")"
  grep -q "1 sample(s) prepared, 0 reused, 0 failed; 1 case(s) run" "$out/log12" || fail "not redone: $(tail -1 "$out/log12")"
  "$program" validate "$out/r10" --manifest "$source_dir/tests/lab/tiny-shear.yaml" > /dev/null 2> "$out/log13"
  [ $? -ne 2 ] || fail "validate still refuses after the rerun: $(tail -2 "$out/log13")"
  # A FIFO where the case file goes (H5Fopen waited on it for ever, deaf to SIGTERM): set aside, redone.
  rm "$case_file"
  mkfifo "$case_file"
  timeout 120 "$program" run "${tiny[@]}" 2> "$out/log14"
  code=$?
  [ "$code" -eq 0 ] || fail "a run over a FIFO case file exited $code: $(tail -2 "$out/log14")"
  grep -q "$case_file is not a regular file" "$out/log14" || fail "the FIFO was not named: $(cat "$out/log14")"
  [ -f "$case_file" ] && [ -p "$case_file.rejected" ] || fail "the FIFO was not set aside and the case redone"
fi

# The readers of results never wait on a FIFO named as a result file: analyze, validate and plan
# --rates-from end at once (timeout guards a hang) and name it where they report it.
mkdir -p "$out/r15/tiny-shear"
mkfifo "$out/r15/tiny-shear/sigma-1Pa_w-0.h5"
timeout 20 "$program" analyze "$out/r15" > "$out/log15" 2>&1
code=$?
[ "$code" -ne 124 ] || fail "analyze waited on a FIFO"
grep -q "skipped sigma-1Pa_w-0.h5: .* is not a regular file" "$out/log15" || fail "analyze did not name the FIFO: $(cat "$out/log15")"
timeout 20 "$program" validate "$out/r15" --manifest "$source_dir/tests/lab/tiny-shear.yaml" > /dev/null 2> "$out/log16"
code=$?
[ "$code" -ne 124 ] || fail "validate waited on a FIFO"
grep -q "not a regular file" "$out/log16" || fail "validate did not name the FIFO: $(cat "$out/log16")"
timeout 20 "$program" plan "$source_dir/tests/lab/tiny-shear.yaml" --profile test --out "$out/r16" --rates-from "$out/r15" \
  > /dev/null 2> "$out/log17"
code=$?
[ "$code" -ne 124 ] || fail "plan --rates-from waited on a FIFO"

echo "hostile inputs: links, --out /, devices, FIFOs and loops all refused as they should be"
