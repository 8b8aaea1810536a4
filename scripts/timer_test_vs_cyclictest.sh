#!/usr/bin/env bash
# timer_test_vs_cyclictest.sh [PERIOD_US] [PRIORITY] [DURATION_S]     (default 1000 80 10)
#
# The worker against this machine's own floor: runs
#   hilbench timer-test --period PERIOD_USus --priority PRIORITY --duration DURATION_S --load model
# (the paper's timer test with the real loop's work in every period: the two-chamber plant,
# backstepping, the sim cards, the sample ring and its recorder), then, right after it, rt-tests'
#   cyclictest -m -p PRIORITY -i PERIOD_US -D DURATION_S -q -h 1000
# and prints both wake-up latencies side by side with the ratios worker / cyclictest of p99 and
# max, plus the worker's compute time per period, missed periods and ring overruns.
# Both p99 are the upper edge of the 1 µs bucket holding the nearest-rank sample.
# Set HILBENCH_BINARY to the hilbench to use (default: the first non-sanitizer build found).
# Needs root (or CAP_SYS_NICE + CAP_IPC_LOCK) for real-time figures; without them the worker
# reports "not real-time" and cyclictest fails.
set -euo pipefail
. "$(dirname "$0")/cyclictest_lib.sh"

[ $# -le 3 ] || { echo "usage: $0 [PERIOD_US] [PRIORITY] [DURATION_S]   (default 1000 80 10)" >&2; exit 2; }
period_us=${1:-1000} priority=${2:-80} duration_s=${3:-10}
check_rt_args "$period_us" "$priority" "$duration_s"

hilbench=${HILBENCH_BINARY:-$(find_build_file hilbench || true)}
[ -n "$hilbench" ] && [ -x "$hilbench" ] || {
  echo "hilbench not found: build it (cmake --build --preset default) or set HILBENCH_BINARY" >&2; exit 1; }

echo "== hilbench timer-test --load model ($hilbench)"
worker_out=$("$hilbench" timer-test --period "${period_us}us" --priority "$priority" \
  --duration "$duration_s" --wave square --load model --json) || {
  echo "hilbench timer-test failed" >&2; exit 1; }
printf '%s\n' "$worker_out" | grep -v '^{'
json=$(printf '%s\n' "$worker_out" | grep '^{' | tail -n 1)

echo
echo "== cyclictest, right after"
cyclictest_measure "$period_us" "$priority" "$duration_s"
printf '%s\n\n' "$CT_LINE"

channel() {  # channel NAME FIELD -> value from the worker's JSON ("latency_ns":{...,"p99":N,...})
  printf '%s\n' "$json" | sed -n "s/.*\"$1\":{[^}]*\"$2\":\([0-9.]*\).*/\1/p"
}
top() {  # top NAME -> a top-level number or boolean of the worker's JSON
  printf '%s\n' "$json" | sed -n "s/.*\"$1\":\([0-9.a-z]*\).*/\1/p"
}
us() { awk -v ns="$1" 'BEGIN { printf "%.1f", ns / 1000 }'; }
ratio() {  # ratio WORKER_US CYCLICTEST_US
  awk -v w="$1" -v c="$2" 'BEGIN { if (c ~ /^[0-9.]+$/ && c > 0) printf "%.2f", w / c; else printf "n/a" }'
}

w_min=$(us "$(channel latency_ns min)") w_avg=$(us "$(channel latency_ns mean)")
w_p99=$(us "$(channel latency_ns p99)") w_max=$(us "$(channel latency_ns max)")
printf '%-22s %16s %12s %20s\n' "wake-up latency (us)" "worker" "cyclictest" "worker / cyclictest"
printf '%-22s %16s %12s %20s\n' "min" "$w_min" "$CT_MIN_US" ""
printf '%-22s %16s %12s %20s\n' "avg" "$w_avg" "$CT_AVG_US" ""
printf '%-22s %16s %12s %20s\n' "p99" "$w_p99" "$CT_P99_US" "$(ratio "$w_p99" "$CT_P99_US")"
printf '%-22s %16s %12s %20s\n' "max" "$w_max" "$CT_MAX_US" "$(ratio "$w_max" "$CT_MAX_US")"
echo

period_ns=$((period_us * 1000))
pct() { awk -v c="$1" -v p="$period_ns" 'BEGIN { printf "%.2f", 100 * c / p }'; }
compute_p99_pct=$(pct "$(channel compute_ns p99)") compute_max_pct=$(pct "$(channel compute_ns max)")
printf 'worker: %s periods, %s missed; compute per period mean %s us, p99 %s us (%s%%), p99.9 %s us, max %s us (%s%% of the period); ring overruns %s (%s rows, continuous %s); realtime %s\n' \
  "$(top periods_run)" "$(top missed_periods)" "$(us "$(channel compute_ns mean)")" \
  "$(us "$(channel compute_ns p99)")" "$compute_p99_pct" "$(us "$(channel compute_ns p99_9)")" \
  "$(us "$(channel compute_ns max)")" "$compute_max_pct" \
  "$(top ring_overruns)" "$(top ring_rows)" "$(top ring_continuous)" "$(top realtime)"
verdict() { [ "$1" = 1 ] && echo met || echo "NOT met"; }
below() { awk -v v="$1" -v lim="$2" 'BEGIN { print (v != "n/a" && v + 0 <= lim) }'; }
p99_ratio=$(ratio "$w_p99" "$CT_P99_US")
printf 'targets: p99 <= 1.5x cyclictest: %s (%s); compute < 10%% of the period: p99 %s (%s%%), max %s (%s%%); no ring overrun: %s\n' \
  "$(verdict "$(below "$p99_ratio" 1.5)")" "$p99_ratio" \
  "$(verdict "$(below "$compute_p99_pct" 9.999)")" "$compute_p99_pct" \
  "$(verdict "$(below "$compute_max_pct" 9.999)")" "$compute_max_pct" \
  "$(verdict "$([ "$(top ring_overruns)" = 0 ] && echo 1 || echo 0)")"
