#!/usr/bin/env bash
# brdf-render per mode: GGX (alpha 0.1) on the sphere at 256x256, per scene (SCENES,
# default "courtyard sky-sun": Blender's courtyard --sanitize, the shipped sun map):
# object samples per second, the cost per sample of mis over env-is, the relMSE reached
# in a fixed time against a converged mis reference (its own variance subtracted), and
# efficiency 1 / (relMSE x seconds), for each mode, mis at F = 1/2 (the default),
# mis --mis-env-fraction auto and mis with a compensated table; the ratio of each mis
# to the best single technique. Medians of RUNS interleaved runs. BASE_BUILD: also the
# modes of another build (e.g. the previous commit's) in the same invocation.
# Usage: bench/render.sh [BUILD_DIR] [RUNS] [SECONDS] [REFERENCE_SPP] [BASE_BUILD]
#        (defaults: build, 5, 1, 16384, none)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
[ -x "$build/bin/brdf-render" ] || { echo "bench: $build/bin/brdf-render not built" >&2; exit 1; }
exec /usr/bin/python3 "$here/bench/render_bench.py" "$build" "${2:-5}" "${3:-1}" "${4:-16384}" "${5:-}"
