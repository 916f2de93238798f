#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/, clang, -fsanitize=fuzzer,address,undefined) in build-fuzz/ and
# runs each for SECONDS (default 60), JOBS (default 2) at a time. Fails on any finding: a crash, a sanitizer
# report, a leak, an uncaught exception other than bullgear's InputError, or a slow input (> 10 s).
#   scripts/fuzz.sh [SECONDS] [HARNESS...]      e.g. scripts/fuzz.sh 600 json case
# Seeds (read recursively) come from cases/, tests/data/ and fuzz/seeds/; the growing corpus, the logs and any crashing
# input (artifacts/) stay in build-fuzz/.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-60}
shift || true
ALL=(json bearing case table checkpoint cli_options vary_free)
if [[ $# -gt 0 ]]; then HARNESSES=("$@"); else HARNESSES=("${ALL[@]}"); fi
BUILD=${BULLGEAR_FUZZ_BUILD:-build-fuzz}
JOBS=${JOBS:-2}

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
# A tree configured with BULLGEAR_FUZZ=ON already is used as it is; otherwise configure a fuzz-only one
# (the libraries and the harnesses; scripts/test.sh uses build-fuzz so). -gline-tables-only: file and
# line in a finding's stack trace, without full debug info's build time.
if ! grep -qs '^BULLGEAR_FUZZ:BOOL=ON' "$BUILD/CMakeCache.txt"; then
  CC=clang CXX=clang++ cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBULLGEAR_FUZZ=ON \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" \
    -DBULLGEAR_BUILD_TESTS=OFF -DBULLGEAR_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null
fi
targets=()
for h in "${HARNESSES[@]}"; do targets+=(--target "fuzz_$h"); done
cmake --build "$BUILD" -j"$JOBS" "${targets[@]}"

seeds_for() {
  case "$1" in
    json)        echo "cases tests/data fuzz/seeds" ;;
    bearing)     echo "cases/bearings" ;;
    case)        echo "cases tests/data" ;;
    table)       echo "fuzz/seeds/table" ;;
    checkpoint)  echo "fuzz/seeds/checkpoint" ;;
    cli_options) echo "fuzz/seeds/cli_options" ;;
    vary_free)   echo "fuzz/seeds/vary_free" ;;
  esac
}

mkdir -p "$BUILD/corpus" "$BUILD/artifacts" "$BUILD/logs"
# One harness: its verdict goes to logs/<h>.verdict (printed in order at the end), its status is the
# function's.
run_one() {
  local h=$1 corpus="$BUILD/corpus/$1" log="$BUILD/logs/$1.log" verdict="$BUILD/logs/$1.verdict"
  mkdir -p "$corpus"
  local seed_dirs=() d
  for d in $(seeds_for "$h"); do [[ -d "$d" ]] && seed_dirs+=("$d"); done
  local start
  start=$(date +%s)
  if "$BUILD/fuzz/fuzz_$h" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
       -print_final_stats=1 -artifact_prefix="$BUILD/artifacts/$h-" "$corpus" "${seed_dirs[@]}" >"$log" 2>&1; then
    local runs
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    echo "  clean: $runs inputs in $(( $(date +%s) - start )) s, corpus $(ls "$corpus" | wc -l) files" >"$verdict"
  else
    { echo "  FINDING (see $log and $BUILD/artifacts/$h-*):"
      grep -m5 -E 'ERROR|SUMMARY|terminate|what\(\)' "$log" | sed 's/^/    /' || true; } >"$verdict"
    return 1
  fi
}

# JOBS harnesses at a time (each is single-threaded): CI's 7 x 15 s take 4 rounds on 2 cores, not 7.
status=0
running=0
for h in "${HARNESSES[@]}"; do
  echo "fuzz_$h: ${SECONDS_EACH} s (log $BUILD/logs/$h.log)"
  run_one "$h" &
  running=$((running + 1))
  if (( running >= JOBS )); then
    wait -n || status=1
    running=$((running - 1))
  fi
done
while (( running > 0 )); do
  wait -n || status=1
  running=$((running - 1))
done
for h in "${HARNESSES[@]}"; do
  echo "fuzz_$h:"
  cat "$BUILD/logs/$h.verdict"
done
exit $status
