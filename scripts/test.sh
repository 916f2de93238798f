#!/usr/bin/env bash
# Builds bullgear and runs every test suite twice: a Release build (GCC; plus the install test,
# scripts/test_install.sh), then an AddressSanitizer + UndefinedBehaviorSanitizer build (clang) with shared
# libraries (BUILD_SHARED_LIBS=ON: the .so build is tested at no extra build cost, plus a quick
# install check of its .so files); then every libFuzzer harness, in its own clang tree (build-fuzz, the
# libraries and the harnesses only), for a bounded time (FUZZ_SECONDS each, default 15; scripts/fuzz.sh).
# The sanitizer run leaves out kill_resume_quick (below).
# Usage: scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
# Each phase's start in the log (wall seconds since the script started): where the CI time goes.
phase() { echo "== test.sh phase [+${SECONDS} s, $(date -u +%H:%M:%S) UTC]: $*"; }
phase "install-deps"
scripts/install-deps.sh
jobs=$(nproc)
phase "Release configure + build"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBULLGEAR_BUILD_BENCH=ON
cmake --build build -j "$jobs"
phase "Release ctest"
ctest --test-dir build --output-on-failure -j "$jobs"
phase "install test (Release tree)"
BULLGEAR_JOBS="$jobs" scripts/test_install.sh build   # install, relocate, examples against the prefix, .deb
# The sanitizer suites are built by clang, which compiles ASan+UBSan code about 4x faster than GCC does
# (gear_dyn/case.cpp: 15 s against 60 s of CPU at -O2 -g; docs/performance/build.md). Without libFuzzer's
# coverage instrumentation: it made the tests 2.5-4x slower (trace-cmp calls in every loop; gear_dyn
# tests 1.70 -> 0.42 s and 5.43 -> 2.16 s of CPU without it), more than a second compile of the five
# libraries for the fuzz tree costs. Line tables only: what a report's stack trace needs.
phase "sanitizer configure + build"
CC=clang CXX=clang++ cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBULLGEAR_SANITIZE=ON \
  -DBULLGEAR_FUZZ=OFF -DBULLGEAR_BUILD_BENCH=OFF -DBUILD_SHARED_LIBS=ON \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG"
cmake --build build-asan -j "$jobs"
# Every test but kill_resume_quick: that Python script SIGKILLs the Release-tested CLI at fixed events
# and compares the resumed files; the C++ it exercises (checkpoint writing, atomic publication,
# resume) is sanitizer-tested by the doctest resume cases, which interrupt at every point. Under ASan it
# was 125 s of the 336 s run (docs/performance/build.md).
phase "sanitizer ctest"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -E '^kill_resume_quick$'
phase "install test (sanitizer tree, libraries only)"
ASAN_OPTIONS=detect_leaks=0 scripts/test_install.sh build-asan --libraries-only  # the .so files install and load
phase "fuzz tree build + fuzz smoke"
BULLGEAR_FUZZ_BUILD=build-fuzz JOBS="$jobs" scripts/fuzz.sh "${FUZZ_SECONDS:-15}"
phase "done"
