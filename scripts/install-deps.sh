#!/usr/bin/env bash
# Install ryushi's build and test dependencies from Debian 12 packages.
# Idempotent: packages already present are skipped by apt; safe to run again.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libtomlplusplus-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libsuitesparse-dev  # optional: UMFPACK for the 'umfpack' linear solver (GPL-2+)
  libopenblas0-openmp  # optional: an optimised BLAS for UMFPACK (Debian's default is the reference one, 5x slower here)
  libhypre-dev  # optional: hypre BoomerAMG for the '*_amg' linear solvers (brings OpenMPI)
  python3 python3-numpy python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
