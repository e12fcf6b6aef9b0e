#!/usr/bin/env bash
# Compile time and --check time per BRDF in brdfs/: the median of RUNS runs of
# the wall time and of the CPU time (user + sys, every thread: on a loaded
# machine the wall time mostly measures the other jobs). With BASE_BUILD, the
# same for that build's --check and the ratio new / base. With SEEDS=N, also
# runs --check with --seed 2..N+1 and counts the runs that fail (the shipped
# files are right, so every failure is a false one). BRDFS="lambert ggx" limits
# the files.
# Usage: bench/brdf-compile.sh [BUILD_DIR] [RUNS] [BASE_BUILD]   (defaults: build, 5, none)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
runs="${2:-5}"
base="${3:-}"
seeds="${SEEDS:-0}"
tool="$build/bin/brdf-compile"
[ -x "$tool" ] || { echo "bench: $tool not built" >&2; exit 1; }
[ -z "$base" ] || [ -x "$base/bin/brdf-compile" ] || { echo "bench: $base/bin/brdf-compile not built" >&2; exit 1; }
data="${BRDFIBL_DATA_DIR:-$build/share/brdf-ibl}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

. "$here/bench/lib/timing.sh"

# cpu DATA_DIR CMD...: the CPU seconds (user + sys) CMD takes; a failed CMD stops the bench.
cpu() {
  local data="$1"
  shift
  if ! BRDFIBL_DATA_DIR="$data" /usr/bin/time -f '%U %S' -o "$tmp/time" "$@" >/dev/null 2>"$tmp/err"; then
    echo "bench: failed: $* ($(tail -n 1 "$tmp/err"))" >&2
    exit 1
  fi
  awk '{print $1 + $2}' "$tmp/time"
}

export BRDFIBL_DATA_DIR="$data"
printf '%-18s %9s %9s %9s' brdf "compile s" "check s" "check cpu"
[ -z "$base" ] || printf ' %9s %9s %7s' "base s" "base cpu" "cpu x"
[ "$seeds" -eq 0 ] || printf ' %9s' "false/$seeds"
printf '   (median of %d runs, %s; load %s)\n' "$runs" \
  "$("$build/bin/gl-info" 2>/dev/null | grep -m1 -i renderer | sed 's/^[^:]*: *//' || echo 'GL renderer unknown')" \
  "$(cut -d' ' -f1-3 /proc/loadavg)"
names="${BRDFS:-$(for f in "$here"/brdfs/*.brdf; do basename "$f" .brdf; done)}"
for name in $names; do
  brdf="$here/brdfs/$name.brdf"
  compile=$(for _ in $(seq "$runs"); do seconds "$tool" "$brdf" -o "$tmp/$name.brdfc"; done | median)
  check=$(for _ in $(seq "$runs"); do seconds "$tool" "$brdf" --check; done | median)
  checkCpu=$(for _ in $(seq "$runs"); do cpu "$data" "$tool" "$brdf" --check; done | median)
  printf '%-18s %9.3f %9.3f %9.3f' "$name" "$compile" "$check" "$checkCpu"
  if [ -n "$base" ]; then
    baseData="$base/share/brdf-ibl"
    baseCheck=$(for _ in $(seq "$runs"); do BRDFIBL_DATA_DIR="$baseData" seconds "$base/bin/brdf-compile" "$brdf" --check; done | median)
    baseCpu=$(for _ in $(seq "$runs"); do cpu "$baseData" "$base/bin/brdf-compile" "$brdf" --check; done | median)
    printf ' %9.3f %9.3f %7.2f' "$baseCheck" "$baseCpu" "$(echo "$checkCpu / $baseCpu" | bc -l)"
  fi
  if [ "$seeds" -gt 0 ]; then
    failed=0
    for s in $(seq 2 $((seeds + 1))); do
      "$tool" "$brdf" --check --seed "$s" >"$tmp/out" 2>&1 || { failed=$((failed + 1)); grep FAIL "$tmp/out" | head -3 >&2; }
    done
    printf ' %9d' "$failed"
  fi
  printf '\n'
done
