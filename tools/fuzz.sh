#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz) with clang in build-fuzz/ and runs each for a
# bounded time from its seed corpus (tests/data/fuzz/NAME), through CTest (label fuzz).
#   tools/fuzz.sh [SECONDS_EACH]      (default 60)
# New inputs are kept in build-fuzz/corpus/NAME, crashing ones in build-fuzz/findings/NAME
# (reproduce one: build-fuzz/tests/fuzz/NAME_fuzzer FILE); the whole output is in
# build-fuzz/fuzz.log. Needs clang, libclang-rt-14-dev and libomp-dev (tools/setup.sh installs
# them). Exits non-zero when a harness finds something.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DUPANEL_FUZZ=ON -DUPANEL_FUZZ_SECONDS="$seconds" "${launcher[@]}" > /dev/null
cmake --build build-fuzz -j"${UPANEL_JOBS:-$(nproc)}"
# One harness at a time: each is single-threaded and its bound is wall time.
status=0
ctest --test-dir build-fuzz -L fuzz -V > build-fuzz/fuzz.log 2>&1 || status=$?
# Per harness: the executions, the peak memory, and any finding's sanitizer summary.
grep -E "Test +#|stat::number_of_executed_units|stat::peak_rss_mb|SUMMARY|Test unit written" \
  build-fuzz/fuzz.log || true
if [ "$status" -ne 0 ]; then echo "fuzz: findings in build-fuzz/findings/ (see build-fuzz/fuzz.log)" >&2; fi
exit "$status"
