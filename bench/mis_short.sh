#!/usr/bin/env bash
# mis's default on short renders (issue 21): per-pixel against F = 1/2 at fixed samples per pixel,
# the probe counted in the render seconds. Per scene and SPP, the median over REPEATS interleaved
# pairs of per-pixel's efficiency over F = 1/2, efficiency 1 / (relVar x render seconds) by each
# render's own variance image (bench/mis.sh's measure); the least per SPP. The default turns
# per-pixel where its probe draws at most 1/128 of the render's samples (docs/mis.md); this is the
# figure behind that threshold.
# Usage: bench/mis_short.sh [BUILD_DIR]; environment: RES (128), FACE (64), SPPS ("32 64 128 256",
#        multiples of 16), REPEATS (5), SCENES (name:brdf stem[ params]:map;...).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
[ -x "$build/bin/brdf-render" ] || { echo "bench: $build/bin/brdf-render not built" >&2; exit 1; }
exec /usr/bin/python3 "$here/bench/mis_short.py" "$build"
