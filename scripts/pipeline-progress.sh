#!/usr/bin/env bash
# Makefile.pipeline's progress line, printed after each render when stdout is a
# terminal (silent otherwise: logs and tests see nothing): renders made in this
# run against those missing when it started, the time since it started, and
# what is left at the mean time per render so far. A stale result being re-made
# was already there at the start and is not foreseen: the total then grows.
# Usage: pipeline-progress.sh SCENES_DIR START_EPOCH_SECONDS TO_DO
[ -t 1 ] || exit 0
dir=$1 start=$2 todo=$3
now=$(date +%s)
made=$(find "$dir" -name '*.stats.json' -newermt "@$start" 2>/dev/null | wc -l)
[ "$made" -gt "$todo" ] && todo=$made
elapsed=$((now - start))
clock() { printf '%d:%02d:%02d' $(($1 / 3600)) $(($1 / 60 % 60)) $(($1 % 60)); }
if [ "$made" -gt 0 ]; then left="about $(clock $((elapsed * (todo - made) / made))) left"; else left="-"; fi
printf 'pipeline: %d/%d renders, %s elapsed, %s\n' "$made" "$todo" "$(clock "$elapsed")" "$left"
exit 0
