#!/usr/bin/env bash
# --mpi with 2 ranks: the 100-case load sweep is stored exactly once per case, identical to a run
# without MPI (datasets bit for bit), and a reproduction under mpirun writes its report on rank 0.
set -u
program=$1
source_dir=$2
fail() { echo "FAIL: $*"; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mpi() { mpirun -np 2 "$program" "$@"; }

mpi run "$source_dir/tests/lab/load-100.yaml" --mpi --out "$out/mpi" --jobs 1 2> "$out/mpi.log" || fail "mpirun run exited $?: $(tail -3 "$out/mpi.log")"
grep -q "load-100: 2 MPI ranks, cases dealt round-robin" "$out/mpi.log" || fail "no MPI line: $(head -3 "$out/mpi.log")"
[ "$(grep -c "load-100: 4 sample(s) prepared, 0 reused, 0 failed; 100 case(s) run (0 resumed), 0 reused, 0 failed" "$out/mpi.log")" -eq 1 ] \
  || fail "rank 0 did not report all 100 cases once: $(grep 'case(s) run' "$out/mpi.log")"
[ "$(ls "$out/mpi/load-100" | grep -c '\.h5$')" -eq 100 ] || fail "$(ls "$out/mpi/load-100" | grep -c '\.h5$') case files, expected 100"
[ -z "$(find "$out/mpi" -name '*.partial*' -o -name '*.checkpoint')" ] || fail "partial files left behind"

"$program" run "$source_dir/tests/lab/load-100.yaml" --out "$out/plain" --jobs 2 2> /dev/null || fail "the run without MPI exited $?"
for f in "$out/plain/load-100"/*.h5; do
  diff=$(h5diff -r "$f" "$out/mpi/load-100/$(basename "$f")" | awk '/^(dataset|group)/ {what = $0} /differences found/ {if ($1 != "0" && what ~ /^dataset/) print what}')
  [ -z "$diff" ] || fail "$(basename "$f"): MPI and threads differ in $diff"
done

mpi reproduce --mpi --profile test --out "$out/reproduce" --jobs 1 2> "$out/reproduce.log" || fail "mpirun reproduce exited $?: $(tail -3 "$out/reproduce.log")"
[ -s "$out/reproduce/report/report.md" ] || fail "no report"
[ "$(grep -c "^reproduce: .* s; checks" "$out/reproduce.log")" -eq 1 ] || fail "the report was not written exactly once"
grep -q "^reproduce: [0-9]* jobs of [0-9]* manifests dealt over 2 MPI ranks" "$out/reproduce.log" || fail "no deal line: $(head -3 "$out/reproduce.log")"
# One deal over every manifest, samples then cases: the same files, bit for bit, as one process makes.
"$program" reproduce --profile test --out "$out/plain-reproduce" --jobs 2 2> "$out/plain-reproduce.log" || fail "reproduce without MPI exited $?"
mpi_files=$(cd "$out/reproduce" && find . -name '*.h5' -not -path './report/*' | sort)
plain_files=$(cd "$out/plain-reproduce" && find . -name '*.h5' -not -path './report/*' | sort)
[ "$(echo "$plain_files" | grep -c '\.h5$')" -ge 20 ] || fail "reproduce without MPI stored only: $plain_files"
[ "$mpi_files" = "$plain_files" ] || fail "reproduce under MPI stored other files: $(diff <(echo "$plain_files") <(echo "$mpi_files") | head -5)"
for f in $(cd "$out/plain-reproduce" && find . -path './*/*.h5' -not -path './report/*'); do
  diff=$(h5diff -r "$out/plain-reproduce/$f" "$out/reproduce/$f" | awk '/^(dataset|group)/ {what = $0} /differences found/ {if ($1 != "0" && what ~ /^dataset/ && what !~ /wall_time/) print what}')
  [ -z "$diff" ] || fail "$f: reproduce under MPI and in one process differ in $diff"
done
echo "MPI CLI: all checks passed (100 cases over 2 ranks, identical to threads; reproduce dealt over 2 ranks, its files identical to one process's; report on rank 0)"
