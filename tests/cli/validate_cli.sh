#!/usr/bin/env bash
# `validate`'s exit status says an empty verdict is no pass (issue 42, class 7): a directory with no
# results, and --ci where references.yaml marks no check for the CI stage, exit 1 saying why.
set -u
program=$1
source_dir=$2
fail() { echo "FAIL: $*"; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

mkdir "$out/empty"
"$program" validate "$out/empty" > "$out/empty.md" 2> "$out/empty.log"
code=$?
[ "$code" -eq 1 ] || fail "validate of a directory with no results exited $code, expected 1: $(cat "$out/empty.log")"
grep -q "holds no result file" "$out/empty.log" || fail "no reason given: $(cat "$out/empty.log")"

sed 's/ci: true/ci: false/g' "$source_dir/validation/references.yaml" > "$out/no-ci.yaml"
grep -q 'ci: true' "$out/no-ci.yaml" && fail "the crafted references still mark a check ci"
"$program" validate "$out/empty" --ci --references "$out/no-ci.yaml" > "$out/ci.md" 2> "$out/ci.log"
code=$?
[ "$code" -eq 1 ] || fail "validate --ci with no CI check exited $code, expected 1: $(cat "$out/ci.log")"
grep -q "no check is marked for the CI stage" "$out/ci.log" || fail "no reason given: $(cat "$out/ci.log")"
echo "validate CLI: all checks passed"
