#!/usr/bin/env bash
# Wall time of Makefile.pipeline from scratch: the smoke target and the default
# matrix (each into a fresh temporary OUT, with make -jJOBS), and how many renders
# each made. The renders' own times are in each run's results.csv.
# Usage: bench/pipeline.sh [BUILD_DIR] [JOBS] [TARGETS]   (defaults: build, nproc, "smoke all")
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
jobs="${2:-$(nproc)}"
targets="${3:-smoke all}"
[ -x "$build/bin/brdf-render" ] || { echo "bench: $build/bin/brdf-render not built" >&2; exit 1; }
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
printf '%-8s %10s %8s  (make -j%s, %s)\n' target seconds renders "$jobs" "$(nproc) cores"
for target in $targets; do
  out="$scratch/$target"
  start=$(date +%s.%N)
  make --no-print-directory -s -C "$here" -f Makefile.pipeline "$target" OUT="$out" BIN="$build/bin" -j"$jobs" \
    >"$scratch/$target.log" 2>&1 || { echo "bench: make $target failed:" >&2; tail -20 "$scratch/$target.log" >&2; exit 1; }
  end=$(date +%s.%N)
  renders=$(find "$out" -name '*.stats.json' | wc -l)
  printf '%-8s %10.1f %8d\n' "$target" "$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')" "$renders"
done
