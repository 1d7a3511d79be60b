#!/usr/bin/env bash
# The main job: install what is missing, build, and run the default reproduction.
# The shear cell does not exist yet, so the main job is the engine benchmark on the standard bed.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
echo "main job: the direct shear cell is not built yet; running the engine benchmark (standard settled bed)"
build/pendular bench "$@"
