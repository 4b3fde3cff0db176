#!/usr/bin/env bash
# Installs the dependencies, builds mesofrac if needed, and runs the main job on the shipped
# example: the EVSB 2015 random field (79 x 59 x 14 grid, l_c = 40 mm, 24 realizations),
# evaluated on the grid. Results go to results/ (HDF5 + XDMF + PNG).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
if [ ! -x build/bin/mesofrac ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > build-configure.log 2>&1 || { cat build-configure.log; exit 1; }
fi
cmake --build build -j2 --target mesofrac
mkdir -p results
cd results
mpirun --allow-run-as-root -np 2 ../build/bin/mesofrac field ../examples/field_evsb2015_lc40.yaml
