#!/usr/bin/env bash
# Compile time and --check time per BRDF in brdfs/, the median of RUNS runs.
# Usage: bench/brdf-compile.sh [BUILD_DIR] [RUNS]   (defaults: build, 5)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
runs="${2:-5}"
tool="$build/bin/brdf-compile"
[ -x "$tool" ] || { echo "bench: $tool not built" >&2; exit 1; }
export BRDFIBL_DATA_DIR="${BRDFIBL_DATA_DIR:-$build/share/brdf-ibl}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

. "$here/bench/lib/timing.sh"

printf '%-20s %12s %12s   (median of %d runs, %s)\n' brdf "compile s" "--check s" "$runs" \
  "$("$build/bin/gl-info" 2>/dev/null | grep -m1 -i renderer | sed 's/^[^:]*: *//' || echo 'GL renderer unknown')"
for brdf in "$here"/brdfs/*.brdf; do
  name="$(basename "$brdf" .brdf)"
  compile=$(for _ in $(seq "$runs"); do seconds "$tool" "$brdf" -o "$tmp/$name.brdfc"; done | median)
  check=$(for _ in $(seq "$runs"); do seconds "$tool" "$brdf" --check; done | median)
  printf '%-20s %12.3f %12.3f\n' "$name" "$compile" "$check"
done
