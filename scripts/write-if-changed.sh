#!/usr/bin/env bash
# Usage: write-if-changed.sh FILE TEXT
# Writes TEXT (and a newline) to FILE, creating its folder, and leaves FILE (and its
# time) alone when it already holds exactly that: Makefile.pipeline's record of the
# arguments a file was made with, so that changing them re-makes it and nothing else.
set -euo pipefail
file="$1"
mkdir -p "$(dirname "$file")"
printf '%s\n' "$2" > "$file.tmp.$$"
if cmp -s "$file.tmp.$$" "$file"; then rm -f "$file.tmp.$$"; else mv "$file.tmp.$$" "$file"; fi
