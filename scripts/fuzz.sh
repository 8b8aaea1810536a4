#!/bin/sh
# Builds the libFuzzer targets with clang (-fsanitize=fuzzer,address) into build-fuzz/ and runs
# each for RUNS executions (default 1 000 000), printing executions, time and whether it crashed.
# Not part of CI. Usage: scripts/fuzz.sh [RUNS] [TARGET...]   (targets: config set trajectory datagram spec results)
set -eu
cd "$(dirname "$0")/.."
runs=${1:-1000000}
[ $# -gt 0 ] && shift
targets=${*:-config set trajectory datagram spec results}
for p in clang libclang-rt-14-dev; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    as_root=""; [ "$(id -u)" -eq 0 ] || as_root="sudo"
    $as_root apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $as_root apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev
    break
  fi
done
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DHILBENCH_FUZZ=ON -DHILBENCH_BUILD_GUI=OFF >/dev/null
for t in $targets; do cmake --build build-fuzz -j2 --target "fuzz_$t" >/dev/null; done
mkdir -p build-fuzz/corpus
status=0
for t in $targets; do
  corpus=build-fuzz/corpus/$t
  mkdir -p "$corpus"
  # Seeds: the presets for the config reader, a few lines and rows for the others.
  case $t in
    config) cp resources/presets/*.json "$corpus"/ ;;
    set)
      i=0
      for line in 'plant.parameters.m=7' 'reference={"type":"step"}' 'simulation.substeps=1' \
          'controller.gains.k_1=1e-400' 'daq.backend=sim' 'realtime.cpu=0' 'safety.reaction=stop' \
          'faults=[{"at_s":1,"target":"valve","kind":"stuck_spool"}]'; do
        i=$((i + 1)); printf '%s' "$line" >"$corpus/seed$i"
      done ;;
    trajectory) printf 't_s,theta_deg\n0,0\n0.5,5\n1,0\n' >"$corpus/seed1" ;;
    spec) cp resources/sweeps/*.json "$corpus"/ ;;
    results)
      printf '# spec_hash: ab\n# points: 2\n# grid: k\nindex,k,status,rms\n0,1,ok,0.5\n1,"2,5",failed,\n' \
        >"$corpus/seed1" ;;
    # Mode byte 1 (the target puts the true tag in), header v2 (count 1, session 1, sequence 2),
    # the value 1.0, a 32-byte tag to be replaced; then the same with count 6 and no mode bit.
    datagram)
      { printf '\001HILB\002\000\001\000\001\000\000\000\000\000\000\000\002\000\000\000\000\000\000\000'
        printf '\000\000\000\000\000\000\360\077'; head -c 32 /dev/zero; } >"$corpus/seed1"
      { printf '\000HILB\002\000\006\000\001\000\000\000\000\000\000\000\002\000\000\000\000\000\000\000'
        head -c 80 /dev/zero; } >"$corpus/seed2" ;;
  esac
  start=$(date +%s)
  if ASAN_OPTIONS=detect_leaks=1 build-fuzz/tests/fuzz/fuzz_$t -runs="$runs" -max_len=4096 \
      -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "$corpus" >"build-fuzz/fuzz_$t.log" 2>&1; then
    result="no crash"
  else
    result="FAILED (see build-fuzz/fuzz_$t.log)"; status=1
  fi
  log=build-fuzz/fuzz_$t.log
  stat() { grep -o "stat::$1: *[0-9]*" "$log" | grep -o '[0-9]*$' || echo "?"; }
  # The last status line: "#N DONE cov: C ft: F corp: U/SIZE ...".
  done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -n 1)
  field() { printf '%s\n' "$done_line" | grep -o "$1: *[^ ]*" | sed 's/.*: *//' || echo "?"; }
  printf '%-11s %8s execs in %5d s (%s exec/s), cov %s, ft %s, corpus %s, crashes %s: %s\n' \
    "$t" "$(stat number_of_executed_units)" "$(( $(date +%s) - start ))" \
    "$(stat average_exec_per_sec)" "$(field cov)" "$(field ft)" "$(field corp)" \
    "$(grep -c -E '^==[0-9]+==ERROR|deadly signal|ALARM: working on the last Unit' "$log" || true)" "$result"
done
exit $status
