#!/usr/bin/env bash
# Installs the dependencies (Debian 12 packages), builds mesofrac and runs the default test suite.
# Idempotent: a second run only rebuilds what changed (ccache makes clean rebuilds quick).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > build-configure.log 2>&1 || { cat build-configure.log; exit 1; }
cmake --build build -j2
# A time limit per test: a GoogleTest assertion that fails on one MPI rank only leaves the other ranks
# waiting in a collective for ever (seen with a deliberately broken solver). The slowest test takes
# ~5 min on the 2 shared cores.
ctest --test-dir build -j2 --timeout 1200 --output-on-failure "$@"
