#!/bin/bash
# Instructions in a function's hottest loop, read from the binary (no hardware counters needed, so
# the count does not depend on the machine's load): the longest span closed by a conditional
# backward jump, with its gathers, moves and divisions counted.
#   tests/bench/loop_instructions.sh build/pendular 'contacts_in_range<true, false, false>'
#   tests/bench/loop_instructions.sh build/pendular 'GrainSums::add_near'
# The pattern is an awk regular expression matched against objdump's demangled function labels.
# An omp simd loop's body covers as many pairs as its vector has lanes, times GCC's unrolling (two
# vsqrtpd a body for the contact law's two square roots mean one vector of pairs).
set -euo pipefail
[[ $# -eq 2 ]] || { echo "usage: $0 BINARY FUNCTION-PATTERN" >&2; exit 2; }
listing=$(mktemp)
trap 'rm -f "$listing"' EXIT
objdump -d --no-show-raw-insn -C "$1" | awk -v pattern="$2" '$0 ~ pattern && />:$/ {inside = 1; next} inside && /^$/ {inside = 0; done = 1} inside && !done' > "$listing"
[[ -s "$listing" ]] || { echo "no function matching '$2' in $1" >&2; exit 1; }
python3 - "$listing" <<'PY'
import re, sys
from collections import Counter
lines = [l for l in open(sys.argv[1]) if re.match(r'\s+[0-9a-f]+:', l)]
address = [int(l.split(':')[0], 16) for l in lines]
where = {a: k for k, a in enumerate(address)}
best = None
for k, line in enumerate(lines):
    jump = re.search(r'\sj(?!mp)\w+\s+([0-9a-f]+)\s<', line)  # conditional jumps only
    if jump:
        target = int(jump.group(1), 16)
        if target < address[k] and target in where:
            start = where[target]
            if best is None or k - start > best[1] - best[0]:
                best = (start, k)
if best is None:
    sys.exit("no loop found")
start, end = best
ops = Counter(lines[k].split()[1] for k in range(start, end + 1))
body = ''.join(lines[start:end + 1])
width = next((w for w in ('zmm', 'ymm', 'xmm') if '%' + w in body), 'none')
gathers = sum(n for op, n in ops.items() if op.startswith('vgather'))
print(f"loop {address[start]:#x}-{address[end]:#x}: {end - start + 1} instructions, {gathers} gathers, "
      f"{ops.get('mov', 0)} mov, {ops.get('vsqrtpd', 0)} vsqrtpd, {ops.get('vdivpd', 0)} vdivpd, "
      f"widest registers: {width}")
PY
