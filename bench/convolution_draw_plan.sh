#!/usr/bin/env bash
# The convolution's draw plans on near-delta lobes, both from the same build in the same
# invocation: `--convolution-draw-plan blocks` (each llvmpipe lane block its own range) against
# `bound` (the worst case), 128-face sky-sun cube, definition auto, transparent background.
# Prints per case and plan the draws and the median render seconds of REPEAT runs, and the
# ratio bound / blocks. Cases: ward alpha 1e-3 at RES (default 16) and GGX alpha 1e-3 at RES
# (GGX alpha 1e-4 takes the bound 200-400 s at 16x16: BENCH_GGX4=1 adds it).
# Usage: bench/convolution_draw_plan.sh [BUILD_DIR]   (REPEAT=3, RES=16)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
[ -x "$build/bin/brdf-render" ] || { echo "bench: $build/bin/brdf-render not built" >&2; exit 1; }
export BRDFIBL_DATA_DIR="${BRDFIBL_DATA_DIR:-$build/share/brdf-ibl}"
repeat="${REPEAT:-3}" res="${RES:-16}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$build/bin/latlong2cube" --face-size 128 "$here/envmaps/sky-sun.exr" -o "$tmp/sky128.exr"
for b in ggx ward; do "$build/bin/brdf-compile" "$here/brdfs/$b.brdf" -o "$tmp/$b.brdfc"; done
cases=("ward alpha=0.001 anisotropy=0" "ggx alpha=0.001")
[ "${BENCH_GGX4:-0}" = 1 ] && cases+=("ggx alpha=0.0001")
echo "case | plan | draws | median render s | bound / blocks (loaded machine: medians of $repeat)"
for c in "${cases[@]}"; do
  read -r brdf p1 p2 <<<"$c"
  params=(--param "$p1"); [ -n "${p2:-}" ] && params+=(--param "$p2")
  declare -A med
  for plan in blocks bound; do
    secs=()
    for ((i = 0; i < repeat; ++i)); do
      "$build/bin/brdf-render" --quiet --background transparent "$tmp/$brdf.brdfc" --resolution "$res" "${params[@]}" \
        --ibl "$tmp/sky128.exr" --mode convolution --convolution-draw-plan "$plan" --export "$tmp/x.exr" \
        --stats "$tmp/s.json"
      secs+=("$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[0]["render_seconds"])' "$tmp/s.json")")
    done
    draws="$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[0]["draws"])' "$tmp/s.json")"
    med[$plan]="$(printf '%s\n' "${secs[@]}" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')"
    echo "$brdf ${p1}${p2:+ $p2} | $plan | $draws | ${med[$plan]}"
  done
  echo "$brdf ${p1}${p2:+ $p2} | ratio | | $(awk -v a="${med[bound]}" -v b="${med[blocks]}" 'BEGIN {printf "%.2f", a / b}')"
  unset med
done
