#!/usr/bin/env bash
# Builds the loaders' fuzz target with clang (a configuration of its own in BUILD_DIR/fuzz), replays
# every input kept in tests/fuzz/crashes/ (each a past finding, now a regression test), then fuzzes
# for SECONDS from the corpus in tests/fuzz/corpus/ (new inputs go to a scratch copy, not the repo).
# Usage: run_fuzz.sh SOURCE_DIR BUILD_DIR [SECONDS=60]
set -euo pipefail
source_dir=$1
build_dir=$2/fuzz
seconds=${3:-60}
command -v clang++ > /dev/null || { echo "run_fuzz: clang++ is missing (apt-get install clang libclang-rt-14-dev libomp-14-dev)"; exit 1; }
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$source_dir" -B "$build_dir" -DPENDULAR_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DPENDULAR_NATIVE=OFF > "$build_dir.configure.log" 2>&1 || { cat "$build_dir.configure.log"; exit 1; }
fi
cmake --build "$build_dir" -j "$(nproc 2>/dev/null || echo 2)" --target fuzz_loaders > "$build_dir.build.log" 2>&1 \
  || { tail -30 "$build_dir.build.log"; exit 1; }
fuzzer=$build_dir/tests/fuzz/fuzz_loaders
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
crashes=("$source_dir"/tests/fuzz/crashes/*)
if [ -e "${crashes[0]}" ]; then
  "$fuzzer" "${crashes[@]}" > replay.log 2>&1 || { tail -40 replay.log; echo "run_fuzz: a kept crash input fails again"; exit 1; }
  echo "run_fuzz: ${#crashes[@]} kept crash input(s) replayed without a fault"
fi
mkdir corpus
"$fuzzer" corpus "$source_dir/tests/fuzz/corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=4096 -artifact_prefix="$scratch/" -print_final_stats=1 > fuzz.log 2>&1 || {
  tail -60 fuzz.log
  mkdir -p "$2/fuzz-findings"
  cp "$scratch"/crash-* "$scratch"/timeout-* "$scratch"/oom-* "$2/fuzz-findings/" 2> /dev/null || true
  echo "run_fuzz: the fuzzer found a fault; its input is in $2/fuzz-findings/ (keep it in tests/fuzz/crashes/ once fixed)"
  exit 1
}
grep -E "stat::number_of_executed_units|Done [0-9]+ runs" fuzz.log | tail -2
echo "run_fuzz: no fault in $seconds s"
