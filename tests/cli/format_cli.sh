#!/usr/bin/env bash
# Every C++ file of the house is as .clang-format makes it (clang-format-14, Debian 12's), and the
# check fails on a file that is not (a copy of one, its indentation broken).
set -u
source_dir=$1
fail_count=0
fail() { echo "FAIL: $*"; fail_count=$((fail_count + 1)); }
format=clang-format-14
command -v "$format" > /dev/null || { echo "FAIL: $format is missing (bash scripts/install-deps.sh --tests)"; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

mapfile -d '' files < <(find "$source_dir"/{engine,config,store,experiments,validation,render,report,cli,tests} \
                           -type f \( -name '*.cpp' -o -name '*.hpp' \) -print0)
((${#files[@]} > 50)) || fail "only ${#files[@]} C++ files found under $source_dir"
if ! "$format" --style=file --dry-run --Werror "${files[@]}" > "$out/tree.log" 2>&1; then
  fail "files not in the house style (run: $format -i FILE): $(grep -o '^[^:]*:[0-9]*:[0-9]*: error' "$out/tree.log" \
    | cut -d: -f1 | sort -u | sed "s#^$source_dir/##" | tr '\n' ' ')"
fi

# The check can fail: the same file with its first indented line's indentation doubled.
cp "$source_dir/.clang-format" "$out/"
cp "$source_dir/validation/fits.cpp" "$out/fits.cpp"
sed -i '0,/^  [a-z]/s/^  \([a-z]\)/    \1/' "$out/fits.cpp"
cmp -s "$out/fits.cpp" "$source_dir/validation/fits.cpp" && fail "could not break the copy's indentation"
"$format" --style=file --dry-run --Werror "$out/fits.cpp" > /dev/null 2>&1 && fail "a misindented file passed"

echo "format: ${#files[@]} files, $fail_count failure(s)"
exit $((fail_count > 0))
