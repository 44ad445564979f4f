#!/usr/bin/env bash
# Configures and builds usc-testbed (Release, -march=native by default) into ./build.
# Extra arguments go to CMake's configure step, e.g. scripts/build.sh -DUSC_NATIVE=OFF.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${USC_BUILD_DIR:-build}"
JOBS="${USC_JOBS:-$(nproc)}"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "$@" > "$BUILD_DIR.configure.log" 2>&1 || {
  cat "$BUILD_DIR.configure.log"; echo "build.sh: CMake configure failed (log above)"; exit 1; }
cmake --build "$BUILD_DIR" -j "$JOBS"
