#!/usr/bin/env bash
# mis against the best single technique per scene, measured against references (issue 21):
# bench/mis.sh ranks by each render's own variance image, which misses the rare events a
# technique never drew (a sun through a near-delta lobe's tail); this one takes a finished
# pipeline run's results folder (make -f Makefile.pipeline, e.g. SCENES=stiff) and, for each
# scene with a ref.exr, renders every technique over SEEDS seeds at SPP samples per pixel with
# the scene's own files and arguments, and measures efficiency 1 / (mean relMSE against the
# reference x median render seconds). Prints each mis variant's efficiency over the better of
# env-is and brdf-is, and every technique's mean relMSE.
# Usage: bench/mis_reference.sh RESULTS_DIR [BUILD_DIR]; environment: SEEDS (12), SPP (64),
#        SCENES (names under RESULTS_DIR/scenes; default all with a reference), TECHNIQUES
#        (name=brdf-render options;...).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
results="${1:?usage: bench/mis_reference.sh RESULTS_DIR [BUILD_DIR]}"
build="${2:-$here/build}"
[ -x "$build/bin/brdf-render" ] || { echo "bench: $build/bin/brdf-render not built" >&2; exit 1; }
[ -f "$results/results.csv" ] || { echo "bench: $results: no results.csv (a finished pipeline run's results folder)" >&2; exit 1; }
exec /usr/bin/python3 "$here/bench/mis_reference.py" "$build" "$results"
