#!/usr/bin/env bash
# The README's picture of the report's first screen, made again from a results directory (so that it
# shows what the program gives today): checks the report in headless Chromium as the tests do
# (tests/cli/browser_check.sh), then keeps the top 1280 x 900 pixels.
# Usage: scripts/first_screen.sh RESULTS_DIR [OUT.png]   (default OUT: docs/report-first-screen.png)
#   e.g. build/pendular reproduce --profile quick --out results && scripts/first_screen.sh results
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
results=$1
out=${2:-$here/docs/report-first-screen.png}
browser=$(command -v chromium || command -v chromium-browser) || { echo "first_screen: chromium is not installed"; exit 1; }
"$here/tests/cli/browser_check.sh" "$results/report" "$(mktemp -d)/whole.png"
timeout 120 "$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars --virtual-time-budget=10000 \
  --window-size=1280,900 --screenshot="$out.partial.png" "file://$(realpath "$results/report/report.html")" > /dev/null 2>&1
[ -s "$out.partial.png" ] || { echo "first_screen: chromium wrote no screenshot"; exit 1; }
mv "$out.partial.png" "$out"
echo "first_screen: $out from $results/report/report.html"
