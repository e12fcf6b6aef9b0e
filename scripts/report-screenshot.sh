#!/usr/bin/env bash
# A screenshot of a pipeline report in headless Chromium (Debian's `chromium`,
# not installed by install-deps.sh: apt-get install chromium), to see it as a
# reader does: the overview table, rendered code, the plots' time axes.
# Usage: scripts/report-screenshot.sh REPORT.html OUT.png [WIDTHxHEIGHT]   (default 1280x2400)
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 REPORT.html OUT.png [WIDTHxHEIGHT]" >&2; exit 64; }
report=$(realpath "$1") out=$(realpath -m "$2") size=${3:-1280x2400}
[ -f "$report" ] || { echo "report-screenshot.sh: $1: no such file" >&2; exit 1; }
command -v chromium >/dev/null || { echo "report-screenshot.sh: chromium is not installed (apt-get install chromium)" >&2; exit 1; }
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
# --no-sandbox: Chromium's sandbox refuses to run as root (CI, containers).
chromium --headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update \
  --disable-sync --no-first-run --hide-scrollbars --user-data-dir="$profile" \
  --window-size="${size/x/,}" --screenshot="$out.tmp.png" "file://$report" >/dev/null 2>&1
mv "$out.tmp.png" "$out"
echo "$out"
