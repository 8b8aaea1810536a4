#!/usr/bin/env bash
# cyclictest_compare.sh PERIOD_US PRIORITY DURATION_S
#
# Measures this machine's wake-up latency with rt-tests' cyclictest
#   cyclictest -m -p PRIORITY -i PERIOD_US -D DURATION_S -q -h 1000
# and prints its min/avg/max and p99 in µs (p99 from the histogram). If rt_probe (built with the
# rt_worker tests) is found, runs hil::rt::PeriodicThread the same way right after and prints the
# same figures, so the two can be compared. Set HILBENCH_RT_PROBE to the rt_probe to use.
#
# p99 convention (both rows): the upper edge of the 1 µs bucket holding the nearest-rank sample,
# i.e. "99 % of wake-ups were later than their deadline by less than this".
# Needs root (or CAP_SYS_NICE + CAP_IPC_LOCK) for -p and -m.
set -euo pipefail

usage() { echo "usage: $0 PERIOD_US PRIORITY DURATION_S   (e.g. $0 1000 80 10)" >&2; exit 2; }
[ $# -eq 3 ] || usage
period_us=$1 priority=$2 duration_s=$3
for v in "$period_us" "$priority" "$duration_s"; do [[ $v =~ ^[0-9]+$ ]] || usage; done
[ "$period_us" -ge 100 ] && [ "$period_us" -le 10000 ] || { echo "PERIOD_US must be in [100, 10000]" >&2; exit 2; }
[ "$priority" -ge 1 ] && [ "$priority" -le 99 ] || { echo "PRIORITY must be in [1, 99]" >&2; exit 2; }
[ "$duration_s" -ge 1 ] || { echo "DURATION_S must be at least 1" >&2; exit 2; }
command -v cyclictest >/dev/null || { echo "cyclictest not found: apt-get install rt-tests" >&2; exit 1; }

out=$(mktemp)
trap 'rm -f "$out"' EXIT
cyclictest -m -p "$priority" -i "$period_us" -D "$duration_s" -q -h 1000 >"$out" 2>&1 || {
  echo "cyclictest failed:" >&2; cat "$out" >&2; exit 1; }

# Histogram lines are "BUCKET_US COUNT"; "# Total:" counts the in-histogram samples only, so the
# overflows (>= 1000 µs) are added to get every sample.
awk -v period="$period_us" -v prio="$priority" -v dur="$duration_s" '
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
    printf "cyclictest  period %d us  priority %d  %d s: %d samples  min %d us  avg %d us  max %d us  p99 %s us  (overflows >= 1000 us: %d)\n",
           period, prio, dur, total, min, avg, max, p99, over
  }' "$out"

probe=${HILBENCH_RT_PROBE:-}
if [ -z "$probe" ]; then
  here=$(cd "$(dirname "$0")/.." && pwd)
  for p in "$here/build-rt/tests/rt_worker/rt_probe" "$here/build/tests/rt_worker/rt_probe"; do
    [ -x "$p" ] && { probe=$p; break; }
  done
fi
if [ -z "$probe" ] || [ ! -x "$probe" ]; then
  echo "rt_probe not found (build the rt_worker tests, or set HILBENCH_RT_PROBE): PeriodicThread not measured"
  exit 0
fi
probe_out=$("$probe" --period-us "$period_us" --priority "$priority" --duration-ms $((duration_s * 1000)))
json=$(printf '%s\n' "$probe_out" | sed -n 's/^json=//p')
field() {  # field CHANNEL NAME -> value in ns from rt_probe's JSON line
  printf '%s\n' "$json" | sed -n "s/.*\"$1\":{[^}]*\"$2\":\([0-9.]*\).*/\1/p"
}
us() { awk -v ns="$1" 'BEGIN { printf "%.1f", ns / 1000 }'; }
missed=$(printf '%s\n' "$json" | sed -n 's/.*"missed_periods":\([0-9]*\).*/\1/p')
printf 'rt_probe    period %d us  priority %d  %d s: %s samples  min %s us  avg %s us  max %s us  p99 %s us  (missed periods: %s)\n' \
  "$period_us" "$priority" "$duration_s" "$(field latency_ns count)" "$(us "$(field latency_ns min)")" \
  "$(us "$(field latency_ns mean)")" "$(us "$(field latency_ns max)")" "$(us "$(field latency_ns p99)")" "$missed"
printf '%s\n' "$probe_out" | sed -n 's/^rt_probe: /rt_probe    /p'
