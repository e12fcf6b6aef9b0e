#!/usr/bin/env bash
# brdf-render --mode convolution at 128x128 under a real HDRI (Blender's courtyard,
# --sanitize; envmaps/studio.exr without blender-data), for GGX alpha 0.3, GGX alpha
# 0.01 and lambert, on cubes of 64, 128 and 256 faces: seconds of the full
# convolution (level 0, definition auto, linear order), texels visited, K, and the
# seconds `--level auto --convolution-order luminance` takes to reach relMSE 1e-4
# against that full result (its render seconds up to the first pass at or below it,
# planning probes included; --level-tolerance 1e-4), next to the seed's figures.
# Usage: bench/convolution.sh [BUILD_DIR] [FACE_SIZES]   (defaults: build, "64 128 256")
# BASE_BUILD=DIR: each row also for that build, run just before this build's (same load).
# BENCH_BRDFS="ggx a=0.3,lambert": only those rows.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
[ -x "$build/bin/brdf-render" ] || { echo "bench: $build/bin/brdf-render not built" >&2; exit 1; }
export BRDFIBL_DATA_DIR="${BRDFIBL_DATA_DIR:-$build/share/brdf-ibl}"
exec /usr/bin/python3 "$here/bench/convolution_bench.py" "$build" "${2:-64 128 256}"
