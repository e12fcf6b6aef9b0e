# Sourced by the bench scripts: the median of several runs and the wall time of one.

# The median of the numbers on stdin, one per line.
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

# seconds CMD...: the wall seconds CMD takes, its output dropped. A failed CMD stops
# the bench with CMD's last error line (from a $(...) too: the scripts run under
# set -euo pipefail).
seconds() {
  local t0 t1 err
  err=$(mktemp)
  t0=$(date +%s.%N)
  if ! "$@" >/dev/null 2>"$err"; then
    echo "bench: failed: $* ($(tail -n 1 "$err"))" >&2
    rm -f "$err"
    exit 1
  fi
  t1=$(date +%s.%N)
  rm -f "$err"
  echo "$t1 - $t0" | bc -l
}
