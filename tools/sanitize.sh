#!/usr/bin/env bash
# The libraries, the program and the tests built with AddressSanitizer + UndefinedBehaviorSanitizer
# (GCC, mpicxx; UB is fatal) in build-asan, then the tests run there: by default every test but the
# long ones; pass ctest arguments to choose (e.g. `tools/sanitize.sh -L unit`).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
if [ ! -f build-asan/build.ninja ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMESOFRAC_SANITIZE=ON -DMESOFRAC_BUILD_BENCHMARKS=OFF \
        > build-asan-configure.log
fi
cmake --build build-asan -j2
# Open MPI's own allocations are reported as leaks at exit: leak checking stays off.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:detect_stack_use_after_return=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-asan -j2 --timeout 7200 --output-on-failure "$@"
