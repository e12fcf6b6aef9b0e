#!/usr/bin/env bash
# Builds bench/envcdf_checksum.sh's base: this commit with bench/lib/unverified-load.patch
# applied (an .envcdf loads with its alias check alone, no checksum), envcdf and brdf-render
# only, so that the A/B differs in nothing but the checksum. Never for use otherwise: it
# renders from a damaged cache. Under the project folder by default, where ccache's
# base_dir makes every unpatched file a cache hit.
# Usage: bench/lib/build_unverified.sh [DEST]   (default build-unverified; the build: DEST/src/build)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
dest=$(realpath -m "${1:-$here/build-unverified}")
rm -rf "$dest/src"
mkdir -p "$dest/src"
git -C "$here" archive HEAD | tar -x -C "$dest/src"
(cd "$dest/src" && patch -p1 --quiet <"$here/bench/lib/unverified-load.patch")
cmake -S "$dest/src" -B "$dest/src/build" -DCMAKE_BUILD_TYPE=Release -DBRDFIBL_WERROR=ON \
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache >/dev/null
cmake --build "$dest/src/build" -j"$(nproc)" --target envcdf brdf-render >/dev/null
echo "$dest/src/build"
