#!/usr/bin/env bash
# envcdf build and load times for 256, 1024 and 2048 faces (2048 faces is what
# an 8k lat-long map becomes), on a cube with one texel 1e8 times the rest.
# Prints the median of RUNS runs (default 5) of:
#   build: `envcdf build -v`'s "built the distribution" step (weights + alias table),
#          not the EXR read or the file write, which are listed apart;
#   load:  `envcdf info -v`'s "loaded" step (header checks, mapping the table, alias checks).
# Usage: bench/envcdf.sh [BUILD_DIR]   (default: build next to this script's folder)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$here/build}/bin
runs=${RUNS:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

. "$here/bench/lib/timing.sh"
step() { awk -v what="$1" '$4 == what { print $2 }'; }

printf '%-6s %10s %10s %10s %10s %12s\n' faces read_s build_s write_s load_s file_MB
for F in 256 1024 2048; do
  /usr/bin/python3 "$here/bench/lib/strip_cube.py" "$work/cube$F.exr" "$F" ones zip
  reads=() builds=() writes=() loads=()
  for ((r = 0; r < runs; ++r)); do
    log=$("$bin/envcdf" build "$work/cube$F.exr" -o "$work/c$F.envcdf" -v 2>&1)
    reads+=("$(step read <<<"$log")") builds+=("$(step built <<<"$log")") writes+=("$(step wrote <<<"$log")")
    loads+=("$("$bin/envcdf" info "$work/c$F.envcdf" -v 2>&1 >/dev/null | step loaded)")
  done
  size=$(stat -c %s "$work/c$F.envcdf")
  printf '%-6s %10s %10s %10s %10s %12.1f\n' "$F" \
    "$(printf '%s\n' "${reads[@]}" | median)" "$(printf '%s\n' "${builds[@]}" | median)" \
    "$(printf '%s\n' "${writes[@]}" | median)" "$(printf '%s\n' "${loads[@]}" | median)" \
    "$(echo "$size / 1048576" | bc -l)"
  rm -f "$work/cube$F.exr" "$work/c$F.envcdf"
done
