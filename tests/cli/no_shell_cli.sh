#!/usr/bin/env bash
# No project code reaches a shell: no std::system, popen or exec through "sh -c" in any C++ file
# (external programs run from an argument vector, render/program.cpp). The check fails on a planted call.
set -u
source_dir=$1
fail_count=0
fail() { echo "FAIL: $*"; fail_count=$((fail_count + 1)); }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
folders=(engine config store experiments validation render report cli tests)
pattern='std::system[[:space:]]*\(|(^|[^_[:alnum:]])system\(|popen[[:space:]]*\(|execl[pe]?[[:space:]]*\('
pattern2='"(/bin/)?sh" *, *"-c"'

scan() {  # scan ROOT: prints each offending line as FILE:LINE: TEXT
  local root=$1
  (cd "$root" && grep -rnE --include='*.cpp' --include='*.hpp' "$pattern|$pattern2" "${folders[@]}" 2>/dev/null)
}

found=$(scan "$source_dir")
[[ -z "$found" ]] || fail "a shell is reached from: $found"
scanned=$(cd "$source_dir" && find "${folders[@]}" \( -name '*.cpp' -o -name '*.hpp' \) | wc -l)
(( scanned > 50 )) || fail "only $scanned C++ files were scanned"

for folder in "${folders[@]}"; do cp -r "$source_dir/$folder" "$out/$folder"; done
echo 'int planted() { return std::system("true"); }' >> "$out/render/plots.cpp"
echo 'void planted_pipe() { popen ("ls", "r"); }' >> "$out/report/report.cpp"
planted=$(scan "$out")
grep -q '^render/plots.cpp:[0-9]*:' <<< "$planted" || fail "a planted std::system was not found: $planted"
grep -q '^report/report.cpp:[0-9]*:' <<< "$planted" || fail "a planted popen was not found: $planted"

echo "no shell: $scanned C++ files scanned, $fail_count failure(s)"
exit $((fail_count > 0))
