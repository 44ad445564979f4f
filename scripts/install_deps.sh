#!/usr/bin/env bash
# Installs the Debian packages usc-testbed builds against. Idempotent: installs only what is missing.
set -euo pipefail
PKGS=(
  build-essential cmake pkg-config python3 ccache
  libbox2d-dev libeigen3-dev
  libmujoco-dev libqhull-dev libgl-dev libopengl-dev libglx-dev
  libfcl-dev libccd-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libcairo2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  ffmpeg                            # usc video: H.264 MP4 and GIF encoding (PNG frames work without it)
  python3-matplotlib python3-scipy  # the results scripts (scripts/plot_*.py, refine_knn_bench.py)
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#PKGS[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "install_deps: installing ${missing[*]}"
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
