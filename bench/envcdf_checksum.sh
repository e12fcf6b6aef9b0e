#!/usr/bin/env bash
# What the .envcdf checksum (format 3, XXH3-64 of the whole file, verified on
# every load) costs next to loading a 2048-face table (384 MB) without it:
# `envcdf info -v`'s "loaded" step (open, header, mapping the table, checks) of
# this build on its format-3 file against the base build's on its format-2 file,
# the same cube, the runs alternated. Prints both medians of RUNS runs
# (default 7) and their ratio; the goal is a ratio under 1.05.
# Usage: bench/envcdf_checksum.sh BUILD_DIR BASE_BUILD_DIR   (the base: a build from before format 3)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
new=${1:?BUILD_DIR}/bin base=${2:?BASE_BUILD_DIR}/bin
runs=${RUNS:-7} F=${FACES:-2048}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

. "$here/bench/lib/timing.sh"
loaded() { "$1/envcdf" info "$2" -v 2>&1 >/dev/null | awk '$4 == "loaded" { print $2 }'; }

/usr/bin/python3 - "$work/cube.exr" "$F" <<'PY'
import sys
import numpy as np
import OpenImageIO as oiio
path, f = sys.argv[1], int(sys.argv[2])
rng = np.random.default_rng(1)
px = rng.random((f, 6 * f, 3), dtype=np.float32)
px[f // 3, 4 * f + f // 2] = 1e8
spec = oiio.ImageSpec(6 * f, f, 3, oiio.FLOAT)
spec.attribute("brdfibl:cubeLayout", "strip")
spec.attribute("brdfibl:faceOrder", "+X -X +Y -Y +Z -Z")
out = oiio.ImageOutput.create(path)
out.open(path, spec)
out.write_image(px)
out.close()
PY
"$base/envcdf" build "$work/cube.exr" -o "$work/base.envcdf"
"$new/envcdf" build "$work/cube.exr" -o "$work/new.envcdf"
rm "$work/cube.exr"
loaded "$base" "$work/base.envcdf" >/dev/null && loaded "$new" "$work/new.envcdf" >/dev/null  # warm the page cache
b=() n=()
for ((r = 0; r < runs; ++r)); do
  b+=("$(loaded "$base" "$work/base.envcdf")") n+=("$(loaded "$new" "$work/new.envcdf")")
done
mb=$(printf '%s\n' "${b[@]}" | median) mn=$(printf '%s\n' "${n[@]}" | median)
printf 'faces %d, file %.0f MB, %d runs alternated, load medians (s):\n' "$F" \
  "$(echo "$(stat -c %s "$work/new.envcdf") / 1048576" | bc -l)" "$runs"
printf '  base (format 2, no checksum) %s\n  this (format 3, checksum)    %s\n  ratio %.3f\n' "$mb" "$mn" \
  "$(echo "$mn / $mb" | bc -l)"
