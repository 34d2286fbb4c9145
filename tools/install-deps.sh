#!/usr/bin/env bash
# Installs, from Debian 12's packages, whatever benthic needs that is not yet installed.
# Says what it installs; installs nothing when everything is present.
#   tools/install-deps.sh               what building and running benthic needs
#   tools/install-deps.sh --test-tools  also what the test suite drives for real: a single-node
#                                       SLURM (label `slurm`), ParaView under Xvfb (`paraview`) and
#                                       Chromium (the `benthic report` page, rendered headless)
#   tools/install-deps.sh --fuzz        also clang with libFuzzer (`make fuzz`, docs/bad-input.md)
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libopenmpi-dev openmpi-bin
  libeigen3-dev
  libhdf5-dev hdf5-tools
  libboost-serialization-dev
  libgtest-dev libgmock-dev
  libbenchmark-dev
  libcli11-dev libtoml11-dev nlohmann-json3-dev
  python3-h5py python3-matplotlib python3-scipy python3-numpy python3-pandas python3-pil
  ffmpeg
)
case "${1:-}" in
  --test-tools) packages+=(slurmctld slurmd slurm-client munge paraview python3-paraview xvfb xauth chromium) ;;
  --fuzz) packages+=(clang-14 libclang-rt-14-dev) ;;
  "") ;;
  *) echo "install-deps: unknown option '$1' (known: --test-tools, --fuzz)" >&2; exit 2 ;;
esac
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} required Debian packages are already installed."
  exit 0
fi
echo "install-deps: installing ${#missing[@]} missing Debian package(s): ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install-deps: done."
