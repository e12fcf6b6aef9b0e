#!/usr/bin/env bash
# latlong2cube against OpenEXR's exrenvmap on a real 2048x1024 HDRI, at the same
# face size, in the same run: median wall time of several runs of each, their
# ratio, and each tool's own round-trip error (lat-long -> cube -> lat-long vs
# the original, through imgdiff).
#   bench/latlong2cube.sh [RUNS]     (default 5; needs a build in build/, or BIN=dir)
#   BASE=other/bin bench/latlong2cube.sh [RUNS]: also times BASE's load + convert,
#   run for run interleaved with BIN's (same steps, same moments), and prints the ratio.
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${1:-5}
BIN=${BIN:-build/bin}  # BIN=other/bin: time another build (e.g. a baseline) against the same exrenvmap runs
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
SRC=/usr/share/blender/datafiles/studiolights/world/sunrise.exr
[ -f "$SRC" ] || { echo "bench: $SRC missing (install blender-data)" >&2; exit 1; }

# A 2048x1024 float map: Blender's sunrise, enlarged with a non-negative filter, zip-compressed.
oiiotool "$SRC" --resize:filter=triangle 2048x1024 --clamp:min=0 -d float --compression zip -o "$WORK/in.exr"
# The resize leaves a few values of -1e-6: both tools get the same input, ours with --sanitize.
F=656  # latlong2cube's default for W = 2048: the smallest multiple of 8 >= W / pi

. bench/lib/timing.sh
BASE=${BASE:-}
turn=0
# Load and convert only: the read and conversion steps of --verbose (also each step alone: read, convert).
load_convert() {
  "$1/latlong2cube" --sanitize -v "$WORK/in.exr" -o "$WORK/lc.exr" 2>&1 >/dev/null |
    awk '/ read /{r=$2} / converted /{c=$2} END{print r + c, r, c}'
}

: >"$WORK/ours" ; : >"$WORK/ours_zip"; : >"$WORK/exr"; : >"$WORK/load"
for _ in $(seq "$RUNS"); do
  seconds "$BIN/latlong2cube" --sanitize "$WORK/in.exr" -o "$WORK/ours.exr" >>"$WORK/ours"
  seconds "$BIN/latlong2cube" --sanitize "$WORK/in.exr" -o "$WORK/ours_zip.exr" --compression zip >>"$WORK/ours_zip"
  seconds exrenvmap -li -c -w "$F" "$WORK/in.exr" "$WORK/exr.exr" >>"$WORK/exr"
  # With BASE, the two take turns at running first, right after exrenvmap.
  if [ -n "$BASE" ] && [ $((++turn % 2)) -eq 0 ]; then
    load_convert "$BASE" >>"$WORK/base_load"
    load_convert "$BIN" >>"$WORK/load"
  else
    load_convert "$BIN" >>"$WORK/load"
    [ -z "$BASE" ] || load_convert "$BASE" >>"$WORK/base_load"
  fi
done
# Load and convert again, runs back to back (the loop above measures each right
# after exrenvmap, whose freed memory this VM must back again for our first touch).
: >"$WORK/load_alone"
for _ in $(seq "$RUNS"); do
  load_convert "$BIN" >>"$WORK/load_alone"
  [ -z "$BASE" ] || load_convert "$BASE" >>"$WORK/base_load_alone"
done
col() { awk -v c="$1" '{print $c}' "$2" | median; }
load_alone=$(col 1 "$WORK/load_alone")
ours=$(median <"$WORK/ours"); ours_zip=$(median <"$WORK/ours_zip"); exr=$(median <"$WORK/exr")
load=$(col 1 "$WORK/load")

# Round trips, each tool both ways, compared with the original.
"$BIN/cube2latlong" "$WORK/ours.exr" -o "$WORK/ours_back.exr" --width 2048
exrenvmap -l -w 2048 "$WORK/exr.exr" "$WORK/exr_back.exr" >/dev/null
err() { "$BIN/imgdiff" "$1" "$WORK/in.exr" --csv | awk -F, 'NR==1{for(i=1;i<=NF;i++) c[$i]=i} NR==2{printf "relMSE %.4g  RMSE %.4g", $c["relmse"], $c["rmse"]}'; }

echo "input: 2048x1024 float (sunrise, Blender CC0), face size $F, $RUNS runs, $(nproc) cores"
printf "latlong2cube (float32, rle):   median %.3f s  (the default)\n" "$ours"
printf "latlong2cube (float32, zip):   median %.3f s\n" "$ours_zip"
printf "exrenvmap -c (half, zip):      median %.3f s\n" "$exr"
printf "ratio exrenvmap / latlong2cube: %.2fx (rle), %.2fx (zip)\n" "$(echo "$exr / $ours" | bc -l)" \
  "$(echo "$exr / $ours_zip" | bc -l)"
printf "latlong2cube load + convert:   median %.3f s right after exrenvmap, %.3f s back to back\n" "$load" "$load_alone"
printf "  of which read / convert:     %.3f / %.3f s right after exrenvmap, %.3f / %.3f s back to back\n" \
  "$(col 2 "$WORK/load")" "$(col 3 "$WORK/load")" "$(col 2 "$WORK/load_alone")" "$(col 3 "$WORK/load_alone")"
if [ -n "$BASE" ]; then
  base_load=$(col 1 "$WORK/base_load"); base_alone=$(col 1 "$WORK/base_load_alone")
  printf "BASE (%s) load + convert: median %.3f s right after exrenvmap, %.3f s back to back\n" "$BASE" "$base_load" "$base_alone"
  printf "  of which read / convert:     %.3f / %.3f s right after exrenvmap, %.3f / %.3f s back to back\n" \
    "$(col 2 "$WORK/base_load")" "$(col 3 "$WORK/base_load")" "$(col 2 "$WORK/base_load_alone")" \
    "$(col 3 "$WORK/base_load_alone")"
  printf "ratio BASE / BIN load + convert: %.2fx right after exrenvmap, %.2fx back to back\n" \
    "$(echo "$base_load / $load" | bc -l)" "$(echo "$base_alone / $load_alone" | bc -l)"
fi
echo "round trip latlong2cube + cube2latlong: $(err "$WORK/ours_back.exr")"
echo "round trip exrenvmap -c + exrenvmap -l:  $(err "$WORK/exr_back.exr")"
