#!/usr/bin/env bash
# Hostile names (issue "hostile files and names, part two"): a results directory whose name is a shell
# command or a gnuplot backquote is only a name (figures run gnuplot from an argument vector), and a
# case file's name, not its attributes, names what the report writes: a file renamed to a name that
# is not a plain case name, or whose attribute 'case' differs from its name, is refused.
set -u
program=$1
source_dir=$2
fail() { echo "FAIL: $*"; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cd "$out" || fail "cannot enter $out"

# A report into a directory named like a command: nothing runs, the figures are drawn.
for name in 'r$(touch PWNED-dollar)' 'r`touch PWNED-backquote`' "r'; touch PWNED-quote; '" 'r"; touch PWNED-dq; "'; do
  "$program" reproduce --profile test --report-only --out "$out/$name" > "$out/report.log" 2>&1 \
    || fail "a report into '$name' failed: $(tail -3 "$out/report.log")"
  [ -f "$out/$name/report/report.html" ] || fail "no report.html in '$name'"
done
found=$(find "$out" / -maxdepth 1 -name 'PWNED*' 2> /dev/null)
[ -z "$found" ] || fail "a name ran as a command: $found"

# A case file copied under another name is not read under that name, nor under its attribute's.
tiny=("$source_dir/tests/lab/tiny-shear.yaml" --out "$out/r1" --jobs 1)
"$program" run "${tiny[@]}" > "$out/run.log" 2>&1 || fail "the tiny shear failed: $(tail -2 "$out/run.log")"
case_file="$out/r1/tiny-shear/sigma-300Pa_w-0.01.h5"
[ -f "$case_file" ] || fail "no case file at $case_file"
"$program" analyze "$out/r1" > "$out/analyze0.log" 2>&1 || fail "analyze of a plain run failed: $(tail -3 "$out/analyze0.log")"
grep -q "sigma-300Pa_w-0.01" "$out/analyze0.log" || fail "analyze does not list the case: $(cat "$out/analyze0.log")"
mv "$case_file" "$out/r1/tiny-shear/sigma-300Pa_w-0.01\`touch PWNED-case\`.h5"
"$program" analyze "$out/r1" > "$out/analyze1.log" 2>&1
grep -q "not a plain case name" "$out/analyze1.log" || fail "a renamed case was read: $(cat "$out/analyze1.log")"
mv "$out/r1/tiny-shear/sigma-300Pa_w-0.01\`touch PWNED-case\`.h5" "$out/r1/tiny-shear/sigma-300Pa_w-0.02.h5"
"$program" analyze "$out/r1" > "$out/analyze2.log" 2>&1
grep -q "its attribute 'case' differ" "$out/analyze2.log" || fail "a case under another case's name was read: $(cat "$out/analyze2.log")"
"$program" reproduce --profile test --report-only --out "$out/r1" > "$out/report2.log" 2>&1 \
  || fail "the report over a misnamed case failed: $(tail -3 "$out/report2.log")"
[ -z "$(find "$out" -name 'PWNED*')" ] || fail "a case's name ran as a command"

# Numbers an option cannot mean are refused with exit 2, naming the option.
refuse() {  # refuse OPTION-NAMED-IN-MESSAGE ARGS...
  local option=$1; shift
  "$program" "$@" > "$out/number.log" 2>&1
  local code=$?
  [ "$code" -eq 2 ] || fail "'$*' exited $code, expected 2: $(cat "$out/number.log")"
  grep -q -- "$option" "$out/number.log" || fail "'$*' did not name $option: $(cat "$out/number.log")"
}
pair=(capillary --r1 1e-3 --r2 1e-3 --volume 1e-11)
refuse --theta "${pair[@]}" --theta nan --gap 0
refuse --gap "${pair[@]}" --gap inf
refuse --gap "${pair[@]}" --gap 1e400
refuse --volume "${pair[@]/1e-11/-inf}" --gap 0
refuse --elevation render "$out/r1/tiny-shear/sigma-300Pa_w-0.02.h5" --elevation nan
refuse --seed bench --seed -1 --steps 1
refuse --water-content bench --wet --water-content -0.0
refuse --grain-steps-per-second plan "$source_dir/tests/lab/tiny-shear.yaml" --grain-steps-per-second 1e-300

# Output that parses: a card named with a comma and quotes stays one CSV field and one JSON string.
sed 's/^name: .*/name: "beads, wet \\"A\\""/' "$source_dir/materials/cards/gb3.yaml" > "$out/odd-card.yaml"
"$program" theory "$out/odd-card.yaml" --format csv > "$out/theory.csv" || fail "theory --format csv exited $?"
/usr/bin/python3 -c 'import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
assert len(rows) == 2 and len(rows[1]) == len(rows[0]) and rows[1][0] == "beads, wet \"A\"", rows' "$out/theory.csv" \
  || fail "theory's CSV does not parse: $(cat "$out/theory.csv")"
"$program" theory "$out/odd-card.yaml" --format json > "$out/theory.json" || fail "theory --format json exited $?"
/usr/bin/python3 -c 'import json, sys
assert json.load(open(sys.argv[1]))[0]["material"] == "beads, wet \"A\""' "$out/theory.json" \
  || fail "theory's JSON does not parse: $(cat "$out/theory.json")"
echo "hostile names: commands in names stay names, a case's file name is the only name read, bad numbers refused, output parses"
