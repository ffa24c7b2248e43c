#!/usr/bin/env bash
# Install every build and script dependency from Debian's archive. Idempotent: packages already
# present are skipped, so a second run does no network access.
# usage: scripts/install_deps.sh   (no arguments; uses sudo when not run as root)
set -euo pipefail
case "${1:-}" in -h | --help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;; esac

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libhdf5-dev hdf5-tools libfftw3-dev
  libopenmpi-dev openmpi-bin
  libgtest-dev googletest
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  python3-numpy python3-h5py python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
