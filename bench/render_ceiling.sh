#!/usr/bin/env bash
# Where env-is's time goes on this driver: a ladder of shaders through brdf-render's own
# GL path (shaders/bench/ceiling, each put in place of a mode's shader in a copy of the
# shader tree), from the bare loop with one hash to env-is as shipped, next to brdf-is,
# mis, one-sample mis, and draws of 1 spp (per-draw cost, the 4 targets of two-sample mis);
# then mis's BRDF technique taken apart (rows "mis, no ...": the shipped render/mis.frag with
# one piece replaced by a cheap stand-in, or its random point shared by a tile of pixels).
# Besides the wall-clock rate, CPU ns per sample (the process's CPU seconds at SPP less
# those at SPP/8), which other jobs on the machine disturb less.
# GGX alpha 0.1, sphere 256x256, Blender's courtyard (--sanitize). Medians of RUNS
# interleaved runs. BASE_BUILD: also the shipped modes of another build (e.g. the
# previous commit's), in the same invocation.
# Usage: bench/render_ceiling.sh [BUILD_DIR] [RUNS] [SPP] [BASE_BUILD]   (defaults: build, 5, 512, none)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
[ -x "$build/bin/brdf-render" ] || { echo "bench: $build/bin/brdf-render not built" >&2; exit 1; }
export BRDFIBL_DATA_DIR="${BRDFIBL_DATA_DIR:-$build/share/brdf-ibl}"
exec /usr/bin/python3 "$here/bench/render_ceiling.py" "$build" "${2:-5}" "${3:-512}" "${4:-}"
