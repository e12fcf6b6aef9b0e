#!/usr/bin/env bash
# mis against the best single technique, per scene, at equal time (issue 21). For each
# scene of the pipeline's default and stiff matrices (pipeline/scenes.mk; directional scenes
# have no environment and are left out) renders env-is, brdf-is and each mis variant with
# --time-budget T, and measures the efficiency 1 / (relVar x render seconds), relVar the mean
# over object pixels and RGB of the render's own variance of the mean / (mean^2 + 0.01) (every
# estimator here is unbiased, tests/python/test_mis_allocation.py, so its variance is its MSE).
# Each program is drawn once untimed first (the driver's compile); repeats interleave the variants;
# medians over repeats. Prints per scene each mis variant's
# efficiency over the best single technique, then the goals' figures: variants within 10% of
# the best single technique on every scene, the ratio on the scenes where both techniques
# matter (glossy lobes under sky-sun and sunrise), and the probes' share of a 256-spp render.
# Usage: bench/mis.sh [BUILD_DIR]; environment: RES (64), FACE (64), T (0.5 s), REPEATS (3),
#        SCENES (default stiff: matrices or scene names m@e@v), VARIANTS (see bench/mis.py).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
[ -x "$build/bin/brdf-render" ] || { echo "bench: $build/bin/brdf-render not built" >&2; exit 1; }
exec /usr/bin/python3 "$here/bench/mis.py" "$build"
