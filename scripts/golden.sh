#!/usr/bin/env bash
# Regenerates tests/golden/hashes.txt, the golden behaviour hashes checked by tests/reliability/test_golden.cpp
# (docs/testing.md): a rollout of every env and the parameters of every agent after a fixed stream, per
# build flavour. Run it only when a change of behaviour is meant, and say in the commit why it changed.
#
#   scripts/golden.sh                 the native build (build/) and the portable one (build-portable/, USC_NATIVE=OFF)
#   scripts/golden.sh --native-only   only build/
#
# Each flavour's lines are replaced and the others kept, so a flavour this machine cannot build stays as
# it was. Extra CMake arguments for the portable configure (e.g. a compiler launcher): $USC_CMAKE_ARGS.
# Jobs: $USC_JOBS (default nproc). Prints the diff of the file at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS="${USC_JOBS:-$(nproc)}"
NATIVE="${USC_BUILD_DIR:-build}"
PORTABLE="${USC_PORTABLE_BUILD_DIR:-build-portable}"
flavours=("$NATIVE")
case "${1:-}" in
  --native-only) ;;
  "") flavours+=("$PORTABLE") ;;
  *) echo "golden.sh: unknown argument '$1' (--native-only or nothing)" >&2; exit 2 ;;
esac

for dir in "${flavours[@]}"; do
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    opts=(-DCMAKE_BUILD_TYPE=Release -DUSC_BUILD_BENCH=OFF)
    [ "$dir" = "$PORTABLE" ] && opts+=(-DUSC_NATIVE=OFF)
    # shellcheck disable=SC2086
    cmake -S . -B "$dir" "${opts[@]}" ${USC_CMAKE_ARGS:-} > "$dir.configure.log" 2>&1 ||
      { cat "$dir.configure.log"; echo "golden.sh: configure of $dir failed" >&2; exit 1; }
  fi
  if [ "$dir" = "$PORTABLE" ] && ! grep -q '^USC_NATIVE:BOOL=OFF' "$dir/CMakeCache.txt"; then
    echo "golden.sh: $dir is not configured with -DUSC_NATIVE=OFF" >&2; exit 1
  fi
  cmake --build "$dir" -j "$JOBS" --target usc_tests_reliability
  echo "golden.sh: recording $dir"
  USC_GOLDEN_WRITE=1 "$dir/usc_tests_reliability" --gtest_filter='Golden.*' --gtest_brief=1
  # The file just written must pass as it stands.
  "$dir/usc_tests_reliability" --gtest_filter='Golden.*' --gtest_brief=1
done
git --no-pager diff --stat -- tests/golden/hashes.txt || true
git --no-pager diff -- tests/golden/hashes.txt || true
