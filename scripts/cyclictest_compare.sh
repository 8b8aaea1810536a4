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
# The cyclictest part lives in cyclictest_lib.sh (shared with timer_test_vs_cyclictest.sh).
set -euo pipefail
. "$(dirname "$0")/cyclictest_lib.sh"

usage() { echo "usage: $0 PERIOD_US PRIORITY DURATION_S   (e.g. $0 1000 80 10)" >&2; exit 2; }
[ $# -eq 3 ] || usage
period_us=$1 priority=$2 duration_s=$3
check_rt_args "$period_us" "$priority" "$duration_s"

cyclictest_measure "$period_us" "$priority" "$duration_s"
printf '%s\n' "$CT_LINE"

probe=${HILBENCH_RT_PROBE:-$(find_build_file tests/rt_worker/rt_probe || true)}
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
