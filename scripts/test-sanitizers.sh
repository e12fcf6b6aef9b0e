#!/usr/bin/env bash
# Builds everything with AddressSanitizer and UndefinedBehaviorSanitizer into
# build-sanitize/ (clang, through ccache) and runs the whole test suite under
# them, printing its wall time. Usage: scripts/test-sanitizers.sh [CTEST ARGS...]
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
# ccache keeps a rebuild after a small change to minutes; paths below the base
# folder hash alike, so worktrees side by side share one cache.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(cd .. && pwd)}"
[ -z "${CCACHE_DIR:-}" ] || export CCACHE_DIR
# clang: it compiles this project faster than g++ under instrumentation, and
# g++ 12 reports false -Wmaybe-uninitialized in libstdc++ under ASan.
# Warnings are not errors here (clang warns where g++, the project's compiler,
# does not); the normal build keeps -Werror. The sanitized build sets the ctest
# timeouts BRDFIBL_TEST_TIMEOUT_SCALE times longer (tests/CMakeLists.txt).
CC=clang CXX=clang++ cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DBRDFIBL_SANITIZE=ON -DBRDFIBL_WERROR=OFF -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null
start=$(date +%s)
cmake --build build-sanitize -j"$(nproc)"
built=$(date +%s)
# Leak checking stays off: Mesa's llvmpipe keeps driver allocations until exit.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)" "$@" || status=$?
done_at=$(date +%s)
echo "test-sanitizers: build $((built - start)) s, ctest $((done_at - built)) s, ctest exit $status"
exit "$status"
