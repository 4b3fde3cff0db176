#!/usr/bin/env bash
# Installs every Debian 12 package mesofrac needs to build, test and plot.
# Idempotent: when all packages are present it returns in about a second.
#   --benchmarks   also OpenTURNS (python3-openturns), for benchmarks/openturns_compare.py
#   --paraview     also ParaView's Python (python3-paraview), for the XDMF checks (test label paraview)
#   --fuzz         also clang 14 and libFuzzer, for tools/fuzz.sh
set -euo pipefail
packages=(
  build-essential cmake ninja-build ccache pkg-config
  trilinos-all-dev libptscotch-dev libscotch-dev
  libmetis-dev  # the fill-reducing order of the Cholesky factors
  libnlopt-cxx-dev  # the derivative-free optimizer of `mesofrac identify`
  libopenblas0-serial  # optimised BLAS/LAPACK (the reference BLAS made Tacho's Cholesky 5x slower)
  libcgal-dev libeigen3-dev
  libhdf5-openmpi-dev hdf5-tools libopenmpi-dev openmpi-bin
  libgtest-dev
  python3 python3-matplotlib python3-h5py python3-numpy python3-scipy  # scipy: the tests behind `mesofrac plot`'s study findings
  voro++-dev
)
for option in "$@"; do
  case "$option" in
    --benchmarks) packages+=(python3-openturns) ;;
    --paraview) packages+=(paraview python3-paraview) ;;
    --fuzz) packages+=(clang-14 libfuzzer-14-dev) ;;
    *) echo "install-deps.sh: unknown option '$option' (allowed: --benchmarks, --paraview, --fuzz)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "mesofrac: installing ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
