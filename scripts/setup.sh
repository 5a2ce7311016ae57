#!/usr/bin/env bash
# Installs every Debian 12 package Recto needs to build, test and run.
# Idempotent: when everything is present it returns at once without touching apt.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git ca-certificates
  qt6-base-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libqt6opengl6-dev
  qt6-charts-dev qt6-image-formats-plugins qt6-svg-dev
  libsqlite3-dev sqlite3 nlohmann-json3-dev libssl-dev
  libopencv-dev libopencv-contrib-dev
  colmap
  libcgal-dev libgmp-dev libmpfr-dev
  libembree-dev libfreetype-dev
  libopenimageio-dev openimageio-tools
  libeigen3-dev libsuitesparse-dev
  libgphoto2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  fonts-urw-base35 fonts-dejavu-core
  xvfb xauth libgl1-mesa-dri
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
