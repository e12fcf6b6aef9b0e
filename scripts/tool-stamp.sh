#!/usr/bin/env bash
# Usage: tool-stamp.sh STAMP TOOL [DIR...]
# Writes STAMP with the hash of the tool's binary and of every file under each DIR
# (names relative to it), and replaces an existing STAMP only when that changed, so
# Make re-makes a tool's outputs only when the tool itself changed (Makefile.pipeline).
set -euo pipefail
stamp="$1"; shift
tool="$1"; shift
[ -x "$tool" ] || { echo "tool-stamp.sh: $tool: missing" >&2; exit 1; }
{
  printf '%s %s\n' "$(basename "$tool")" "$(sha256sum < "$tool" | cut -d' ' -f1)"
  for dir in "$@"; do
    (cd "$dir" && find . -type f -print0 | LC_ALL=C sort -z | xargs -0 sha256sum)
  done
} > "$stamp.tmp.$$"
if cmp -s "$stamp.tmp.$$" "$stamp"; then rm -f "$stamp.tmp.$$"; else mv "$stamp.tmp.$$" "$stamp"; fi
