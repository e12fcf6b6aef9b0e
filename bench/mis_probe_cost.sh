#!/usr/bin/env bash
# mis's probes' cost (issue 21's goal: at most 5% of a 256-spp render): per scene and
# resolution, brdfibl:misProbeSeconds and its share of brdfibl:renderSeconds for a 256-spp
# render (16 passes of 16) of --mis-env-fraction per-pixel (and with --mis-heuristic optimal),
# medians of RUNS runs, interleaved over each build given (the first is measured; more are
# baselines of the same invocation).
# Usage: bench/mis_probe_cost.sh [BUILD_DIR [BASE_BUILD_DIR ...]]; environment: RUNS (5),
#        RESOLUTIONS ("64 128"), FACE (64), SCENES (name:brdf stem[ params]:map:allocation[ heuristic];...).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
[ $# -gt 0 ] || set -- "$here/build"
for b in "$@"; do [ -x "$b/bin/brdf-render" ] || { echo "bench: $b/bin/brdf-render not built" >&2; exit 1; }; done
exec /usr/bin/python3 "$here/bench/mis_probe_cost.py" "$@"
