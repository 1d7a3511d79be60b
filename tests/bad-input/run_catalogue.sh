#!/usr/bin/env bash
# Runs every file of the bad-input catalogue (tests/bad-input/expected.tsv) and checks that pendular
# refuses it with exit code 2 and exactly the expected one-line error: file, line, key, value, what
# was expected. No crash, no stack trace, nothing written.
set -u
program=$1
source_dir=$2
cd "$source_dir" || exit 1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
failures=0
count=0
while IFS=$'\t' read -r file expected; do
  case "$file" in '#'* | '') continue ;; esac
  count=$((count + 1))
  case "$file" in
    tests/bad-input/cards/*) actual=$("$program" theory "$file" 2>&1 > /dev/null); code=$? ;;
    *) actual=$("$program" prepare "$file" --out "$out/results" 2>&1 > /dev/null); code=$? ;;
  esac
  if [ "$code" -ne 2 ]; then
    echo "FAIL: $file: exit code $code, expected 2 ($actual)"; failures=$((failures + 1))
  elif [ "$actual" != "$expected" ]; then
    printf 'FAIL: %s\n  expected: %s\n  actual:   %s\n' "$file" "$expected" "$actual"; failures=$((failures + 1))
  fi
done < tests/bad-input/expected.tsv
listed=$(grep -c $'\t' tests/bad-input/expected.tsv)
present=$(ls tests/bad-input/cards/*.yaml tests/bad-input/manifests/*.yaml | wc -l)
[ "$listed" -eq "$present" ] || { echo "FAIL: $present catalogue files but $listed listed in expected.tsv"; failures=$((failures + 1)); }
[ "$count" -ge 30 ] || { echo "FAIL: only $count catalogue entries (at least 30)"; failures=$((failures + 1)); }
[ -z "$(ls -A "$out" 2>/dev/null)" ] || [ -z "$(find "$out" -name '*.h5')" ] || { echo "FAIL: a refused manifest wrote results"; failures=$((failures + 1)); }
[ "$failures" -eq 0 ] || exit 1
echo "bad-input catalogue: all $count files refused with their exact error"
