#!/usr/bin/env bash
# scripts/check_layers.sh passes on the tree, and fails, naming the file, on a copy of it where an
# include and a link run back up (validation reaching the report and the orchestrator).
set -u
source_dir=$1
fail_count=0
fail() { echo "FAIL: $*"; fail_count=$((fail_count + 1)); }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
check="$source_dir/scripts/check_layers.sh"

"$check" "$source_dir" > "$out/tree.log" 2>&1 || fail "the tree: $(cat "$out/tree.log")"
grep -q "all one way" "$out/tree.log" || fail "the tree's log says nothing of the layers: $(cat "$out/tree.log")"

for folder in engine config store experiments validation render report cli; do
  cp -r "$source_dir/$folder" "$out/$folder"
done
echo '#include "report/report.hpp"' >> "$out/validation/fits.cpp"
"$check" "$out" > "$out/include.log" 2>&1
[[ $? == 1 ]] || fail "a validation file including the report passed: $(cat "$out/include.log")"
grep -q '^validation/fits.cpp:[0-9]*: validation includes report' "$out/include.log" \
  || fail "the message does not name the file and include: $(cat "$out/include.log")"

cp "$source_dir/validation/fits.cpp" "$out/validation/fits.cpp"
sed -i 's/PUBLIC pendular_config pendular_store/PUBLIC pendular_config pendular_store pendular_experiments/' \
  "$out/validation/CMakeLists.txt"
grep -q pendular_experiments "$out/validation/CMakeLists.txt" || fail "could not plant the link"
"$check" "$out" > "$out/link.log" 2>&1
[[ $? == 1 ]] || fail "validation linking the orchestrator passed: $(cat "$out/link.log")"
grep -q 'validation links pendular_experiments' "$out/link.log" || fail "the message: $(cat "$out/link.log")"

echo "layers: $fail_count failure(s)"
exit $((fail_count > 0))
