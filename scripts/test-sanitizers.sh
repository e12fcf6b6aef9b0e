#!/usr/bin/env bash
# Builds everything with AddressSanitizer and UndefinedBehaviorSanitizer into
# build-sanitize/ and runs the whole test suite under them.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
# Warnings are not errors here: g++ 12 reports false -Wmaybe-uninitialized in
# libstdc++ (std::regex) under sanitizer instrumentation; the normal build keeps -Werror.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBRDFIBL_SANITIZE=ON -DBRDFIBL_WERROR=OFF >/dev/null
cmake --build build-sanitize -j"$(nproc)"
# Leak checking stays off: Mesa's llvmpipe keeps driver allocations until exit.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)" --timeout 1800
