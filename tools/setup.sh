#!/usr/bin/env bash
# Installs every Debian package bubbledem needs to build, test, render and plot.
# Idempotent: packages already present are skipped by apt-get.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libbullet-dev libeigen3-dev libassimp-dev libspdlog-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev catch2
  libosmesa6-dev libpng-dev
  libqhull-dev  # the convex hull (Qhull)
  openmpi-bin libopenmpi-dev  # `study --mpi` (mpirun)
  slurm-wlm munge  # the Slurm test: a single-node slurmctld + slurmd (daemons not enabled)
  python3 python3-matplotlib python3-numpy
  python3-dev pybind11-dev python3-pybind11  # the Python module (python/, docs/python.md)
  ffmpeg  # render --video, and ffprobe for its test
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q "${missing[@]}"
fi
# ParaView (pvpython), for the test that opens `simulate --vtk` output with ParaView's own
# reader; that test skips without it. About 130 MB to download, without recommends.
# BUBBLEDEM_NO_PARAVIEW=1 leaves it out.
if [ "${BUBBLEDEM_NO_PARAVIEW:-0}" != 1 ] && ! command -v pvpython >/dev/null 2>&1; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  [ ${#missing[@]} -gt 0 ] || $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends \
    paraview python3-paraview
fi
