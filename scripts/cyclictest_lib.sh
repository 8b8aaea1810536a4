# cyclictest_lib.sh — sourced by cyclictest_compare.sh and timer_test_vs_cyclictest.sh.
#
#   check_rt_args PERIOD_US PRIORITY DURATION_S   exits 2 with a message when one is out of range
#   cyclictest_measure PERIOD_US PRIORITY DURATION_S
#       runs rt-tests' cyclictest -m -p PRIORITY -i PERIOD_US -D DURATION_S -q -h 1000 (one
#       SCHED_FIFO thread, memory locked, 1 µs histogram up to 1000 µs) and sets
#       CT_SAMPLES CT_MIN_US CT_AVG_US CT_MAX_US CT_P99_US CT_OVERFLOWS
#       and CT_LINE (the one-line summary cyclictest_compare.sh prints).
#   find_build_file RELATIVE_PATH   the first executable build*/RELATIVE_PATH of this checkout
#
# p99 convention (the same as hil::rt's histograms): the upper edge of the 1 µs bucket holding
# the nearest-rank sample, i.e. "99 % of wake-ups were later than their deadline by less than
# this". A p99 among the overflows is reported as ">=1000".
# Needs root (or CAP_SYS_NICE + CAP_IPC_LOCK) for -p and -m.

check_rt_args() {
  local v
  for v in "$1" "$2" "$3"; do
    [[ $v =~ ^[0-9]+$ ]] || { echo "PERIOD_US, PRIORITY and DURATION_S must be whole numbers; got '$v'" >&2; exit 2; }
  done
  [ "$1" -ge 100 ] && [ "$1" -le 10000 ] || { echo "PERIOD_US must be in [100, 10000]; got $1" >&2; exit 2; }
  [ "$2" -ge 1 ] && [ "$2" -le 99 ] || { echo "PRIORITY must be in [1, 99]; got $2" >&2; exit 2; }
  [ "$3" -ge 1 ] || { echo "DURATION_S must be at least 1; got $3" >&2; exit 2; }
}

cyclictest_measure() {
  local period_us=$1 priority=$2 duration_s=$3 out parsed
  command -v cyclictest >/dev/null || { echo "cyclictest not found: apt-get install rt-tests" >&2; exit 1; }
  out=$(mktemp)
  cyclictest -m -p "$priority" -i "$period_us" -D "$duration_s" -q -h 1000 >"$out" 2>&1 || {
    echo "cyclictest failed:" >&2; cat "$out" >&2; rm -f "$out"; exit 1; }
  # Histogram lines are "BUCKET_US COUNT"; "# Total:" counts the in-histogram samples only, so
  # the overflows (>= 1000 µs) are added to get every sample.
  parsed=$(awk '
    /^# Min Latencies:/ { min = $4 + 0 }
    /^# Avg Latencies:/ { avg = $4 + 0 }
    /^# Max Latencies:/ { max = $4 + 0 }
    /^# Histogram Overflows:/ { over = $4 + 0 }
    /^[0-9]+ +[0-9]+/ { n++; bucket[n] = $1 + 0; count[n] = $2 + 0; inside += $2 }
    END {
      if (n == 0) { print "cyclictest printed no histogram" > "/dev/stderr"; exit 1 }
      total = inside + over
      rank = int(0.99 * total); if (rank < 0.99 * total) rank++
      if (rank < 1) rank = 1
      p99 = ">=1000"; cum = 0
      for (i = 1; i <= n; i++) { cum += count[i]; if (cum >= rank) { p99 = bucket[i] + 1; break } }
      print total, min, avg, max, p99, over
    }' "$out") || { rm -f "$out"; exit 1; }
  rm -f "$out"
  read -r CT_SAMPLES CT_MIN_US CT_AVG_US CT_MAX_US CT_P99_US CT_OVERFLOWS <<<"$parsed"
  CT_LINE=$(printf 'cyclictest  period %d us  priority %d  %d s: %d samples  min %d us  avg %d us  max %d us  p99 %s us  (overflows >= 1000 us: %d)' \
    "$period_us" "$priority" "$duration_s" "$CT_SAMPLES" "$CT_MIN_US" "$CT_AVG_US" "$CT_MAX_US" \
    "$CT_P99_US" "$CT_OVERFLOWS")
}

find_build_file() {  # sanitizer builds (build-*san*) are skipped: their timing is not the real one
  local here d
  here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  for d in "$here/build" "$here/build-rt" "$here/build-rtb" "$here"/build-*; do
    case $d in *san*) continue ;; esac
    [ -x "$d/$1" ] && { printf '%s\n' "$d/$1"; return 0; }
  done
  return 1
}
