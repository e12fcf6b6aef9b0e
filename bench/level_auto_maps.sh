#!/usr/bin/env bash
# How well --level auto keeps its tolerance: for each of Blender's eight world maps (64-face
# cubes, --sanitize), lambert, GGX alpha 0.5, 0.3, 0.15, 0.1 and ward, ortho and persp, at 64^2:
# the level (cut) chosen, its texels, the probe's relMSE against level 0, the image's, their
# ratio, the render's own check of its cut (brdfibl:levelCheck) and image/check, and the renders
# whose image or check exceeds the tolerance (1e-4). Accuracy, not speed: the
# figures are deterministic for a build.
# Usage: bench/level_auto_maps.sh [BUILD_DIR]   (default: build)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
[ -x "$build/bin/brdf-render" ] || { echo "bench: $build/bin/brdf-render not built" >&2; exit 1; }
export BRDFIBL_DATA_DIR="${BRDFIBL_DATA_DIR:-$build/share/brdf-ibl}"
exec /usr/bin/python3 "$here/bench/level_auto_maps.py" "$build"
