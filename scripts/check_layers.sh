#!/usr/bin/env bash
# The targets' dependencies run one way: each folder below includes only the folders listed for it
# and links only their targets (the README's "Layout"). Fails, naming the file, line and include or target,
# when a dependency runs back up.
# Usage: scripts/check_layers.sh [SOURCE_ROOT]   (default: the repository this script is in)
set -euo pipefail
root="${1:-$(cd "$(dirname "$0")/.." && pwd)}"

# Bottom to top; a folder may include itself and the folders named after it.
declare -A allowed=(
  [engine]="engine"
  [config]="config engine"
  [store]="store engine"
  [experiments]="experiments store config engine"
  [validation]="validation store config engine"
  [render]="render store"
  [report]="report render validation store config engine"
  [cli]="cli report render validation experiments store config engine"
)

failures=0
checked=0
for layer in "${!allowed[@]}"; do
  [[ -d "$root/$layer" ]] || { echo "check_layers: $root/$layer is missing"; exit 2; }
  while IFS= read -r -d '' file; do
    line_number=0
    while IFS= read -r line; do
      line_number=$((line_number + 1))
      [[ "$line" =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*\"([^/\"]+)/ ]] || continue
      target="${BASH_REMATCH[1]}"
      checked=$((checked + 1))
      [[ -n "${allowed[$target]+set}" ]] || continue   # not a project folder (none today)
      if [[ " ${allowed[$layer]} " != *" $target "* ]]; then
        echo "${file#"$root"/}:$line_number: $layer includes $target (${line#*include }), which runs back up:" \
             "$layer may include only ${allowed[$layer]}"
        failures=$((failures + 1))
      fi
    done < "$file"
  done < <(find "$root/$layer" -type f \( -name '*.cpp' -o -name '*.hpp' \) -print0)
done

# The same over the link lines of each folder's CMakeLists.txt (a target may link what it never includes).
declare -A folder_of=(
  [pendular_engine]=engine [pendular_config]=config [pendular_store]=store [pendular_safe_files]=store
  [pendular_experiments]=experiments [pendular_validation]=validation [pendular_render]=render
  [pendular_report]=report
)
for layer in "${!allowed[@]}"; do
  cmake_file="$root/$layer/CMakeLists.txt"
  [[ -f "$cmake_file" ]] || continue
  for target in $(grep -v '^[[:space:]]*#' "$cmake_file" | grep -o 'pendular_[a-z_]*' | sort -u); do
    [[ -n "${folder_of[$target]+set}" ]] || continue   # pendular_warnings, pendular_tuning, executables
    checked=$((checked + 1))
    if [[ " ${allowed[$layer]} " != *" ${folder_of[$target]} "* ]]; then
      echo "$layer/CMakeLists.txt: $layer links $target (${folder_of[$target]}), which runs back up:" \
           "$layer may use only ${allowed[$layer]}"
      failures=$((failures + 1))
    fi
  done
done

if ((failures > 0)); then
  echo "check_layers: $failures dependency(ies) against the layers"
  exit 1
fi
echo "check_layers: $checked project includes and links, all one way"
