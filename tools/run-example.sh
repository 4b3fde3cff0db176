#!/usr/bin/env bash
# Installs the dependencies, builds mesofrac if needed, and runs the main job on a shipped
# example: `mesofrac run` of a small notched beam (examples/run_small_notched_beam.yaml) on 2 MPI
# ranks, from self-weight through the peak to 30 % of the peak load on the softening branch.
# Results go to results/ (HDF5 + XDMF + 3 PNGs). `--field` runs the EVSB 2015 random-field example
# (examples/field_evsb2015_lc40.yaml) instead.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
if [ ! -x build/bin/mesofrac ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > build-configure.log 2>&1 || { cat build-configure.log; exit 1; }
fi
cmake --build build -j2 --target mesofrac
mkdir -p results
cd results
if [ "${1:-}" = "--field" ]; then
  mpirun --allow-run-as-root -np 2 ../build/bin/mesofrac field ../examples/field_evsb2015_lc40.yaml
else
  mpirun --allow-run-as-root -np 2 ../build/bin/mesofrac run ../examples/run_small_notched_beam.yaml
fi
