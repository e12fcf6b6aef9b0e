#!/usr/bin/env bash
# The README's first command: installs what is missing, builds, and runs the
# main job (Makefile.pipeline: the default experiment matrix, docs/pipeline.md)
# with make -j(cores), as the build. Extra arguments go to make after it, e.g.
# quick (a first taste, about a minute), OUT=/tmp/r, SCENES=stiff or -j1.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
make -f Makefile.pipeline -j"$(nproc)" "$@"
