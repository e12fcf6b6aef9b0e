#!/usr/bin/env bash
# brdf-render's samplers: for each scene of the default pipeline matrix (materials lambert,
# blinn-phong, ward-aniso, ggx-0.3, ggx-0.05, disney under sky-sun, studio and, with
# blender-data, sunrise and forest) and each Monte Carlo mode (uniform, env-is, brdf-is,
# mis), --sampler sobol against random at SPP samples per pixel: relMSE against a
# convolution reference (median over RUNS seeds), the cost per sample (median render
# seconds, interleaved runs) and their product, the equal-time efficiency ratio. Then per
# mode and over all: the median relMSE ratio, the share of scenes at or below 0.5x, the
# worst ratio, and the median cost ratio (goals: <= 0.5x on >= 3/4 of the scenes, never
# above 1.1x, cost <= 1.15x).
# Usage: bench/samplers.sh [BUILD_DIR]; environment: RES (48), SPP (256), RUNS (3),
#        FACE (cube face size, 64), SCENES (e.g. "lambert@studio ggx-0.3@sky-sun"; empty: the cost
#        half only), MODES, COST_SCENES ("lambert@studio ggx-0.3@sky-sun"), COST_RES (128),
#        COST_PASSES (6: the cost is the least of passes 2 .. COST_PASSES).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
[ -x "$build/bin/brdf-render" ] || { echo "bench: $build/bin/brdf-render not built" >&2; exit 1; }
exec /usr/bin/python3 "$here/bench/samplers.py" "$build"
