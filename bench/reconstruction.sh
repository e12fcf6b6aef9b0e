#!/usr/bin/env bash
# latlong2cube --reconstruction box against bilinear (the default) on a real
# 2048x1024 HDRI at the default face size, in the same run: the median wall and
# CPU seconds of the conversion step (latlong2cube -v), runs interleaved, and
# the ratio box / bilinear.
#   bench/reconstruction.sh [RUNS]     (default 5; needs a build in build/, or BIN=dir)
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${1:-5}
BIN=${BIN:-build/bin}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
SRC=/usr/share/blender/datafiles/studiolights/world/sunrise.exr
[ -f "$SRC" ] || { echo "bench: $SRC missing (install blender-data)" >&2; exit 1; }
# The same input as bench/latlong2cube.sh: Blender's sunrise enlarged to 2048x1024.
oiiotool "$SRC" --resize:filter=triangle 2048x1024 --clamp:min=0 -d float --compression zip -o "$WORK/in.exr"

. bench/lib/timing.sh
# The conversion step's wall and CPU seconds.
convert() {
  "$BIN/latlong2cube" --sanitize -v --reconstruction "$1" "$WORK/in.exr" -o "$WORK/$1.exr" 2>&1 >/dev/null |
    awk '/ converted /{w=$2; for(i=1;i<=NF;i++) if($i=="(cpu") c=$(i+1)} END{print w, c}'
}
: >"$WORK/bilinear"; : >"$WORK/box"
for run in $(seq "$RUNS"); do
  if [ $((run % 2)) -eq 0 ]; then convert box >>"$WORK/box"; convert bilinear >>"$WORK/bilinear"
  else convert bilinear >>"$WORK/bilinear"; convert box >>"$WORK/box"; fi
done
col() { awk -v c="$1" '{print $c}' "$2" | median; }
echo "input: 2048x1024 float (sunrise, Blender CC0), default face size, $RUNS runs, $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg)"
for r in bilinear box; do
  printf "%-9s convert: median %.3f s wall, %.3f s cpu\n" "$r" "$(col 1 "$WORK/$r")" "$(col 2 "$WORK/$r")"
done
printf "ratio box / bilinear: %.2fx wall, %.2fx cpu\n" "$(echo "$(col 1 "$WORK/box") / $(col 1 "$WORK/bilinear")" | bc -l)" \
  "$(echo "$(col 2 "$WORK/box") / $(col 2 "$WORK/bilinear")" | bc -l)"
