#!/usr/bin/env bash
# Builds the whole test suite with AddressSanitizer + UndefinedBehaviorSanitizer (-DUSC_SANITIZE=ON,
# gcc, -O2 -g) in build-asan/ and runs every CTest suite. Any sanitizer report fails the test that
# triggered it (halt_on_error; UBSan is built with -fno-sanitize-recover). Prints the build and test
# times at the end. Usage: scripts/sanitize.sh [extra ctest arguments, e.g. -L scenarios]
# Environment: USC_ASAN_BUILD_DIR (default build-asan), USC_JOBS (default: nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${USC_ASAN_BUILD_DIR:-build-asan}"
JOBS="${USC_JOBS:-$(nproc)}"
t0=$(date +%s)
# RelWithDebInfo is -O2 -g: sanitizer reports get file:line, and the run stays fast enough for CI.
# The benchmarks are left out: they measure speed, which a sanitized build cannot tell.
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUSC_SANITIZE=ON -DUSC_BUILD_BENCH=OFF \
  > "$BUILD.configure.log" 2>&1 || { cat "$BUILD.configure.log"; echo "sanitize.sh: configure failed"; exit 1; }
# Keep going past a target that fails to build (or whose test discovery crashes under ASan), so
# every other suite still runs; the failure is reported at the end and fails the script.
build_rc=0
cmake --build "$BUILD" -j "$JOBS" -- -k || build_rc=$?
t1=$(date +%s)
# detect_leaks: the suites must not leak either. The usc binary run by the CLI suites inherits these.
# Suppressed: fontconfig's process-lifetime caches (reached through cairo's text rendering), not ours.
supp="$(cd "$BUILD" && pwd)/lsan.supp"
printf 'leak:libfontconfig.so\n' > "$supp"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$supp:print_suppressions=0}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
set +e
(cd "$BUILD" && ctest --output-on-failure -j "$JOBS" --timeout 1200 "$@")
rc=$?
set -e
t2=$(date +%s)
echo "sanitize.sh: build $((t1 - t0)) s, tests $((t2 - t1)) s, total $((t2 - t0)) s (jobs $JOBS); build exit $build_rc, ctest exit $rc"
[ $build_rc -ne 0 ] && echo "sanitize.sh: some targets did not build (search the output for 'Error'); their tests did not run"
[ $build_rc -ne 0 ] && exit $build_rc
exit $rc
