#!/usr/bin/env bash
# The CI validation stage: the test profile's reproduction, then `validate --ci`, which judges the
# checks references.yaml marks `ci: true` (the laws, the attribution, Table II, the methods: what a
# 14 mm cell supports) and fails if any of them fails, is unresolved (its 95 % interval straddles the
# band: the cell no longer settles it) or cannot run. A change that breaks one of them breaks CI. The results stay in build/ci-validation for a look.
set -u
program=$1
fail() { echo "FAIL: $*"; exit 1; }
out="$(dirname "$program")/ci-validation"
rm -rf "$out"
"$program" reproduce --profile test --out "$out" --jobs 2 2> "$out.log" || fail "reproduce exited $?: $(tail -5 "$out.log")"
"$program" validate "$out" --ci > "$out.md" 2>> "$out.log"
code=$?
cat "$out.md"
[ "$code" -eq 0 ] || fail "validate --ci exited $code: the CI stage's checks above must all pass"
judged=$(grep -c '^| [a-z0-9_.]* | pass |' "$out.md")
[ "$judged" -ge 5 ] || fail "only $judged checks judged by the CI stage"
echo "CI validation stage: $judged checks passed"
