#!/usr/bin/env bash
# brdf-render per mode: GGX (alpha 0.1) on the sphere at 256x256 under a real HDRI
# (Blender's courtyard, --sanitize): object samples per second (median of RUNS runs),
# the cost per sample of mis over env-is, and relMSE reached in a fixed time against
# a converged reference, with efficiency 1 / (relMSE x seconds).
# Usage: bench/render.sh [BUILD_DIR] [RUNS] [SECONDS] [REFERENCE_SPP]   (defaults: build, 5, 1, 4096)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
[ -x "$build/bin/brdf-render" ] || { echo "bench: $build/bin/brdf-render not built" >&2; exit 1; }
export BRDFIBL_DATA_DIR="${BRDFIBL_DATA_DIR:-$build/share/brdf-ibl}"
exec /usr/bin/python3 "$here/bench/render_bench.py" "$build" "${2:-5}" "${3:-1}" "${4:-4096}"
