#!/usr/bin/env bash
# Installs missing dependencies, builds, and runs the whole test suite with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_deps.sh
./scripts/build.sh
cd "${USC_BUILD_DIR:-build}"
ctest --output-on-failure -j "$(nproc)" --timeout 300
