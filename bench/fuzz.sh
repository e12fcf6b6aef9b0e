#!/usr/bin/env bash
# Runs each libFuzzer harness (tests/fuzz) for SECONDS and prints, per harness,
# executions per second, total executions, coverage and findings (crashes,
# leaks, timeouts, out-of-memory inputs, which land in build-fuzz/findings/<harness>/).
# Usage: bench/fuzz.sh SECONDS [HARNESS...]   (default: every harness)
# Needs Debian's clang (apt-get install clang); builds build-fuzz/ with
# -DBRDFIBL_FUZZ=ON. One harness at a time, one core each, under nice.
# A harness stops at its first finding: fix the reader, copy the input into
# tests/fuzz/regressions/<harness>/ and run again.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:?usage: bench/fuzz.sh SECONDS [HARNESS...]}"
shift
build="${BRDFIBL_FUZZ_BUILD:-$here/build-fuzz}"
command -v clang++ > /dev/null || { echo "fuzz: clang++ not found (apt-get install clang)" >&2; exit 1; }

harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  for f in "$here"/tests/fuzz/*_fuzz.cpp; do harnesses+=("$(basename "$f" _fuzz.cpp)"); done
fi

# Warnings are not errors here: clang warns where g++ (the project's compiler) does not,
# e.g. -Wunused-private-field; the normal build keeps -Werror.
# ccache (scripts/install-deps.sh) where present: worktrees side by side share one cache.
launcher=()
if command -v ccache > /dev/null; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$here")}"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$here" -B "$build" -DBRDFIBL_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" "${launcher[@]}" > /dev/null
fi
cmake "$build" -DBRDFIBL_WERROR=OFF > /dev/null
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}" > /dev/null

export BRDFIBL_DATA_DIR="$build/share/brdf-ibl"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
printf '%-12s %8s %12s %10s %8s %9s\n' harness seconds executions "exec/s" coverage findings
for h in "${harnesses[@]}"; do
  # New inputs go to a working corpus in the build folder, never into the committed seeds.
  work="$build/corpus/$h" findings="$build/findings/$h" log="$build/fuzz-$h.log"
  rm -rf "$findings"
  mkdir -p "$work" "$findings"
  seeds=("$here/tests/fuzz/corpus/$h")
  [ -d "$here/tests/fuzz/regressions/$h" ] && seeds+=("$here/tests/fuzz/regressions/$h")
  nice -n 10 "$build/bin/fuzz_$h" -max_total_time="$seconds" -print_final_stats=1 -timeout=10 \
    -rss_limit_mb=2048 -artifact_prefix="$findings/" "$work" "${seeds[@]}" > "$log" 2>&1 || true
  execs=$(awk '/stat::number_of_executed_units/ {print $2}' "$log")
  rate=$(awk '/stat::average_exec_per_sec/ {print $2}' "$log")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | awk '{print $2}')
  found=$(find "$findings" -type f | wc -l)
  printf '%-12s %8s %12s %10s %8s %9s\n' "$h" "$seconds" "${execs:-?}" "${rate:-?}" "${cov:-?}" "$found"
  [ "$found" -eq 0 ] || find "$findings" -type f -printf '             finding: %p\n'
done
