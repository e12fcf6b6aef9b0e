#!/usr/bin/env bash
# What the .envcdf checksum (format 3, XXH3-64 of the whole file, verified on
# every load) costs where a user pays for loading a 2048-face table (384 MB):
#   - envcdf info: its "loaded" step (-v: open, header, mapping, checks), which is all it does;
#   - envcdf sample --count 16: the whole process (load, GL context, table upload, one draw);
#   - brdf-render env-is --cdf at 8x8, 1 spp (--verbose steps): the distribution's step, the
#     table's load to the first draw (that step + uploading the environment's textures, the
#     GL context between them left out), and the whole process.
# BASE is this commit with the checksum taken out of the load (bench/lib/build_unverified.sh:
# the alias check alone, as format 2 had), reading the same file, so the two differ in the
# checksum only. FORMAT2, when given, is a build from before format 3 (`git archive 18e9750^`
# built apart) and adds envcdf info on its own format-2 file, as the earlier entries measured.
# Runs alternate (each build first in half of them); medians of RUNS (default 7) of the wall
# and the CPU time (all threads, user + system; on a shared machine wall is mostly waiting
# for a core), and their ratios this / base. The goal: ratios under 1.05. Last, the
# distribution step's difference as a share of the base's table load and whole process:
# the totals' medians move more from run to run than the checksum costs.
# Usage: bench/envcdf_checksum.sh BUILD_DIR BASE_BUILD_DIR [FORMAT2_BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
new=${1:?BUILD_DIR}/bin base=${2:?BASE_BUILD_DIR (bench/lib/build_unverified.sh)}/bin
f2=${3:+$3/bin}
runs=${RUNS:-7} F=${FACES:-2048}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

. "$here/bench/lib/timing.sh"
data() { echo "$(dirname "$1")/share/brdf-ibl"; }
# "wall cpu" of envcdf info's loaded step
info() { "$1/envcdf" info "$2" -v 2>&1 >/dev/null | tr -d ')' | awk '$4 == "loaded" { print $2, $7 }'; }
# "wall cpu" of a whole process, its output dropped
whole() {
  /usr/bin/time -f '%e %U %S' -o "$work/time" "$@" >/dev/null 2>"$work/err" ||
    { echo "bench: failed: $* ($(tail -n 1 "$work/err"))" >&2 && exit 1; }
  awk '{ print $1, $2 + $3 }' "$work/time"
}
# "cdf-wall cdf-cpu table-wall table-cpu whole-wall whole-cpu" of brdf-render
render() {
  local t
  t=$(whole env BRDFIBL_DATA_DIR="$(data "$1")" "$1/brdf-render" "$here/brdfs/lambert.brdf" --ibl "$work/cube.exr" \
    --cdf "$work/new.envcdf" --mode env-is --resolution 8 --samples 1 --export "$work/r.exr" --quiet --verbose)
  tr -d ')' <"$work/err" | awk -v t="$t" '
    $4 == "loaded" { cw = $2; cc = $(NF - 1) }
    $4 == "uploaded" { uw = $2; uc = $(NF - 1) }
    END { if (cw == "" || uw == "") exit 1; print cw, cc, cw + uw, cc + uc, t }'
}
sample() {
  whole env BRDFIBL_DATA_DIR="$(data "$1")" "$1/envcdf" sample "$work/new.envcdf" --count 16 -o "$work/s.csv"
}

# What the two builds are: BASE takes a table whose last probability has a flipped bit, this refuses it.
/usr/bin/python3 "$here/bench/lib/strip_cube.py" "$work/cube.exr" 8 random
"$new/envcdf" build "$work/cube.exr" -o "$work/flip.envcdf"
/usr/bin/python3 -c 'import sys; b = bytearray(open(sys.argv[1], "rb").read()); b[-1] ^= 1; open(sys.argv[1], "wb").write(b)' \
  "$work/flip.envcdf"
"$base/envcdf" info "$work/flip.envcdf" >/dev/null 2>&1 || { echo "bench: $base checks the checksum" >&2 && exit 1; }
! "$new/envcdf" info "$work/flip.envcdf" >/dev/null 2>&1 || { echo "bench: $new takes a damaged file" >&2 && exit 1; }
rm "$work/flip.envcdf"

/usr/bin/python3 "$here/bench/lib/strip_cube.py" "$work/cube.exr" "$F" random
"$new/envcdf" build "$work/cube.exr" -o "$work/new.envcdf"
[ -z "$f2" ] || "$f2/envcdf" build "$work/cube.exr" -o "$work/f2.envcdf"
# The same page-cache state for the files before every run: how a file came into the
# cache (written by the build, copied, read, and how long ago) changes its load time by
# up to 3x here (10x for a fresh copy), more than the checksum does. So each is dropped
# and read back alike each time (both builds read new.envcdf).
recache() {
  for f in "$work"/*.envcdf "$work/cube.exr"; do
    sync "$f"  # a dirty page cannot be dropped
    dd if="$f" iflag=nocache count=0 status=none
    cat "$f" >/dev/null
  done
}
declare -a ib in i2 rb rn sb sn
one() {  # one build's every measurement; $1 base or this
  if [ "$1" = base ]; then
    ib+=("$(info "$base" "$work/new.envcdf")") rb+=("$(render "$base")") sb+=("$(sample "$base")")
  else
    in+=("$(info "$new" "$work/new.envcdf")") rn+=("$(render "$new")") sn+=("$(sample "$new")")
  fi
}
for ((r = 0; r < runs; ++r)); do
  recache
  [ -z "$f2" ] || i2+=("$(info "$f2" "$work/f2.envcdf")")
  if ((r % 2)); then one this && one base; else one base && one this; fi
done

col() { printf '%s\n' "${@:2}" | awk -v c="$1" '{ print $c }' | median; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { print (b > 0) ? a / b : "nan" }'; }
printf 'faces %d, file %.0f MB, %d runs alternated, medians (s), this / base:\n' "$F" \
  "$(echo "$(stat -c %s "$work/new.envcdf") / 1048576" | bc -l)" "$runs"
printf '  %-48s %8s %8s %8s %8s %8s %8s\n' "" "base" "this" "ratio" "base" "this" "ratio"
printf '  %-48s %8s %8s %8s %8s %8s %8s\n' "" "wall" "wall" "" "cpu" "cpu" ""
# row NAME WALL-COLUMN BASE-ARRAY-NAME THIS-ARRAY-NAME
row() {
  local -n b=$3 n=$4
  local c=$2 bw nw bc nc
  bw=$(col "$c" "${b[@]}") nw=$(col "$c" "${n[@]}") bc=$(col $((c + 1)) "${b[@]}") nc=$(col $((c + 1)) "${n[@]}")
  printf '  %-48s %8.4f %8.4f %8.3f %8.4f %8.4f %8.3f\n' "$1" "$bw" "$nw" "$(ratio "$nw" "$bw")" "$bc" "$nc" \
    "$(ratio "$nc" "$bc")"
}
row "envcdf info: loaded" 1 ib in
[ -z "$f2" ] || row "envcdf info: loaded (base: format 2, own file)" 1 i2 in
row "envcdf sample --count 16: whole process" 1 sb sn
row "brdf-render: the distribution's step" 1 rb rn
row "brdf-render: table load to first draw" 3 rb rn
row "brdf-render: whole process" 5 rb rn
# The table window's medians move more from run to run than the checksum costs at this load:
# the distribution step's own difference, as a share of the base's table load and process.
share() {
  local -n b=rb n=rn
  local c=$1 d
  d=$(awk -v a="$(col "$c" "${n[@]}")" -v z="$(col "$c" "${b[@]}")" 'BEGIN { print a - z }')
  printf '    %s: %+.4f s, %.1f%% of the table load to first draw, %.1f%% of the whole process\n' "$2" "$d" \
    "$(awk -v d="$d" -v t="$(col $((c + 2)) "${b[@]}")" 'BEGIN { print 100 * d / t }')" \
    "$(awk -v d="$d" -v t="$(col $((c + 4)) "${b[@]}")" 'BEGIN { print 100 * d / t }')"
}
echo "  brdf-render, the distribution step this - base:"
share 1 wall
share 2 cpu
