#!/usr/bin/env bash
# The cost model of mis's auto and per-pixel allocations (--mis-cost, docs/mis.md) on this
# machine's GL driver: render seconds per sample of mis with every sample from the BRDF
# (--mis-env-fraction 0) over every sample from the environment (F = 1), for lambert, GGX 0.1
# and Ward under the studio map (a real map's distribution), RES x RES, SPP samples, runs
# interleaved; prints each BRDF's median ratio and the median over them as "--mis-cost C".
# Usage: bench/mis_cost.sh [BUILD_DIR]; environment: RES (128), SPP (256), RUNS (5).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
[ -x "$build/bin/brdf-render" ] || { echo "bench: $build/bin/brdf-render not built" >&2; exit 1; }
exec /usr/bin/python3 "$here/bench/mis_cost.py" "$build"
