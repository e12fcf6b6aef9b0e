#!/usr/bin/env bash
# The README's first command: installs what is missing, builds, and runs the
# main job (Makefile.pipeline: the default experiment matrix, docs/pipeline.md). Extra arguments go to make, e.g. OUT=/tmp/r.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
make -f Makefile.pipeline "$@"
