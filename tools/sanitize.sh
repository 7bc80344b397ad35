#!/usr/bin/env bash
# Builds everything with AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/
# (-DUPANEL_SANITIZE=ON) and runs CTest there.
#   tools/sanitize.sh [CTEST ARGS...]     e.g. tools/sanitize.sh -L 'solver|cli'
# A sanitizer report fails the test that made it (no recovery; leaks are reported at exit).
set -euo pipefail
cd "$(dirname "$0")/.."
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUPANEL_SANITIZE=ON "${launcher[@]}" > /dev/null
cmake --build build-asan -j"${UPANEL_JOBS:-$(nproc)}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/tools/lsan.supp}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"
ctest --test-dir build-asan --output-on-failure -j2 "$@"
