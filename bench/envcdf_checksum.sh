#!/usr/bin/env bash
# What the .envcdf checksum (format 3, XXH3-64 of the whole file, verified on
# every load) costs next to loading a 2048-face table (384 MB) without it:
# `envcdf info -v`'s "loaded" step (open, header, mapping the table, checks) of
# this build on its format-3 file against the base build's on its format-2 file,
# the same cube, the runs alternated (each first in half the pairs). Prints both
# medians of RUNS runs (default 7) and their ratio, of the wall time and of the
# CPU time (all threads; on a shared machine the wall time is mostly waiting
# for a core); the goal is a ratio under 1.05. The base: a build from before
# format 3, e.g. `git archive 18e9750^` built apart.
# Usage: bench/envcdf_checksum.sh BUILD_DIR BASE_BUILD_DIR   (the base: a build from before format 3)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
new=${1:?BUILD_DIR}/bin base=${2:?BASE_BUILD_DIR}/bin
runs=${RUNS:-7} F=${FACES:-2048}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

. "$here/bench/lib/timing.sh"
# "wall cpu" of the loaded step
loaded() { "$1/envcdf" info "$2" -v 2>&1 >/dev/null | tr -d ')' | awk '$4 == "loaded" { print $2, $7 }'; }

/usr/bin/python3 "$here/bench/lib/strip_cube.py" "$work/cube.exr" "$F" random
"$base/envcdf" build "$work/cube.exr" -o "$work/base.envcdf"
"$new/envcdf" build "$work/cube.exr" -o "$work/new.envcdf"
rm "$work/cube.exr"
# The same page-cache state for both files, before every pair of runs: how a file came
# into the cache (written by the build, copied, read, and how long ago) changes its load
# time by up to 3x here (10x for a fresh copy), more than the checksum does. So both are
# dropped and read back alike each time.
recache() {
  for f in "$work/base.envcdf" "$work/new.envcdf"; do
    sync "$f"  # a dirty page cannot be dropped
    dd if="$f" iflag=nocache count=0 status=none
    cat "$f" >/dev/null
  done
}
b=() n=()
for ((r = 0; r < runs; ++r)); do
  recache
  if ((r % 2)); then  # each first in half the pairs
    n+=("$(loaded "$new" "$work/new.envcdf")") b+=("$(loaded "$base" "$work/base.envcdf")")
  else
    b+=("$(loaded "$base" "$work/base.envcdf")") n+=("$(loaded "$new" "$work/new.envcdf")")
  fi
done
col() { printf '%s\n' "${@:2}" | awk -v c="$1" '{ print $c }' | median; }
printf 'faces %d, file %.0f MB, %d runs alternated, load medians (s):\n' "$F" \
  "$(echo "$(stat -c %s "$work/new.envcdf") / 1048576" | bc -l)" "$runs"
printf '  %-30s %8s %8s\n' "" wall cpu
row() { printf '  %-30s %8s %8s\n' "$1" "$(col 1 "${@:2}")" "$(col 2 "${@:2}")"; }
row "base (format 2, no checksum)" "${b[@]}"
row "this (format 3, checksum)" "${n[@]}"
printf '  %-30s %8.3f %8.3f\n' ratio "$(echo "$(col 1 "${n[@]}") / $(col 1 "${b[@]}")" | bc -l)" \
  "$(echo "$(col 2 "${n[@]}") / $(col 2 "${b[@]}")" | bc -l)"
