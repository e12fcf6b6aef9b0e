#!/usr/bin/env bash
# Measured BRDFs: the load time of a 33 MB MERL file (the tabulated twin of GGX
# alpha 0.3) and render throughput of the twin against the analytic GGX.
#   load: wall seconds of `brdf-compile FILE --list-params` (read, check, convert,
#   hash; no GL) for the twin minus the same for ggx.brdf (process start-up), median of RUNS.
#   render: object samples per second (brdf-render --stats), 256x256, mis and brdf-is,
#   analytic, twin with cosine sampling, twin with tabulated sampling; median of RUNS.
# Usage: bench/measured.sh [BUILD_DIR] [RUNS]   (defaults: build, 5)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
runs="${2:-5}"
for t in brdf-render brdf-compile brdf-tabulate; do
  [ -x "$build/bin/$t" ] || { echo "bench: $build/bin/$t not built" >&2; exit 1; }
done
export BRDFIBL_DATA_DIR="${BRDFIBL_DATA_DIR:-$build/share/brdf-ibl}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

. "$here/bench/lib/timing.sh"

ggx="$here/brdfs/ggx.brdf"
twin="$tmp/ggx-twin.binary"
tab=$(seconds "$build/bin/brdf-tabulate" "$ggx" --param alpha=0.3 -o "$twin")
echo "GL renderer: $("$build/bin/gl-info" 2>/dev/null | grep -m1 -i renderer | sed 's/^[^:]*: *//' || echo unknown)"
printf 'brdf-tabulate ggx alpha 0.3 -> %s (%d bytes): %.2f s\n' "$(basename "$twin")" "$(stat -c %s "$twin")" "$tab"

cold=$(for _ in $(seq "$runs"); do seconds "$build/bin/brdf-compile" "$twin" --list-params; done | median)
base=$(for _ in $(seq "$runs"); do seconds "$build/bin/brdf-compile" "$ggx" --list-params; done | median)
readonly_cat=$(for _ in $(seq "$runs"); do seconds cat "$twin"; done | median)
printf 'load (median of %d): twin %.3f s, analytic %.3f s, difference %.3f s (cat of the file alone %.3f s)\n' \
  "$runs" "$cold" "$base" "$(echo "$cold - $base" | bc -l)" "$readonly_cat"

# Build the tabulated cache once, outside the timing.
"$build/bin/brdf-render" "$twin" --measured-sampling tabulated --resolution 8 --samples 2 --quiet --export "$tmp/warm"
rate() {  # M object samples per second from --stats
  /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[0]["object_samples_per_second"] / 1e6)' "$1"
}
printf '\n%-9s %-22s %14s %9s\n' mode brdf "M samples/s" "vs analytic"
for mode in mis brdf-is; do
  ref=""
  for variant in analytic twin-cosine twin-tabulated; do
    case $variant in
      analytic) args=("$ggx" --param alpha=0.3) ;;
      twin-cosine) args=("$twin") ;;
      twin-tabulated) args=("$twin" --measured-sampling tabulated) ;;
    esac
    r=$(for k in $(seq "$runs"); do
      "$build/bin/brdf-render" "${args[@]}" --mode "$mode" --resolution 256 --samples 64 --passes 4 --quiet \
        --export "$tmp/r" --stats "$tmp/s$k.json"
      rate "$tmp/s$k.json"
    done | median)
    [ -z "$ref" ] && ref=$r
    printf '%-9s %-22s %14.1f %9.2f\n' "$mode" "$variant" "$r" "$(echo "$r / $ref" | bc -l)"
  done
done
