#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, -fsanitize=fuzzer,address,undefined) and runs each for a
# bounded time on a seed corpus of the shipped files (scenarios/*.yaml, scenarios/examples/*.yaml,
# configs/*.yaml). Usage: scripts/fuzz.sh [seconds per target, default 60] [target ...]
# Targets: fuzz_scenario (parse_scenario + sample_layout), fuzz_config (config YAML + --set).
# Prints executions per target; exits 1 if any target found a crash, leak or timeout (the input
# is saved as <build>/fuzz/artifacts/<target>/crash-*, timeout-*, ...). The corpus grows in
# <build>/fuzz/corpus/<target>/ and is reused by the next run.
# Environment: USC_FUZZ_BUILD_DIR (default build-fuzz), USC_JOBS (build jobs, default 2), USC_FUZZ_RUNS=N
# (stop each target after N executions, or at the time limit, whichever comes first),
# USC_FUZZ_TOLERATE=newline (multi-line error messages are counted instead of fatal, so a long run
# can look past that open finding; see docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."
SECS="${1:-60}"
shift || true
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=(fuzz_scenario fuzz_config)
BUILD="${USC_FUZZ_BUILD_DIR:-build-fuzz}"
JOBS="${USC_JOBS:-2}"

# clang and its runtime libraries (libFuzzer, ASan, UBSan) are needed only here, not by the normal build.
need=()
command -v clang++ >/dev/null 2>&1 || need+=(clang)
for p in libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "fuzz.sh: installing ${need[*]}"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${need[@]}"
fi

cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DUSC_FUZZ=ON \
  -DUSC_BUILD_TESTS=OFF -DUSC_BUILD_BENCH=OFF > "$BUILD.configure.log" 2>&1 || {
  cat "$BUILD.configure.log"; echo "fuzz.sh: CMake configure failed (log above)"; exit 1; }
cmake --build "$BUILD" --target "${TARGETS[@]}" -j "$JOBS"

# ASan records a stack trace for every allocation, which a YAML parser makes many of: a quarter of the config
# target's time went to ASan's stack depot. Without allocation traces it runs about 1.2x faster; a finding's
# report still has the faulting stack. Reproduce a saved input with ASAN_OPTIONS=malloc_context_size=30 for the
# allocation's stack too (options given in ASAN_OPTIONS are appended, so they win).
export ASAN_OPTIONS="malloc_context_size=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
status=0
summary=()
for t in "${TARGETS[@]}"; do
  # Seeds (the shipped files) are copied to $seed by CMake at configure time (fuzz/CMakeLists.txt).
  corpus="$BUILD/fuzz/corpus/$t" seed="$BUILD/fuzz/seed/$t" art="$BUILD/fuzz/artifacts/$t"
  mkdir -p "$corpus" "$art"
  dict=()
  [ -f "fuzz/${t#fuzz_}.dict" ] && dict=(-dict="fuzz/${t#fuzz_}.dict")
  runs=()
  [ -n "${USC_FUZZ_RUNS:-}" ] && runs=(-runs="$USC_FUZZ_RUNS")
  log="$BUILD/fuzz/$t.log"
  echo "== $t: ${SECS}s on $(ls "$seed" | wc -l) seed files + $(ls "$corpus" | wc -l) corpus inputs"
  start=$(date +%s)
  set +e
  "$BUILD/fuzz/$t" "$corpus" "$seed" "${dict[@]}" "${runs[@]}" -max_total_time="$SECS" -timeout=10 -rss_limit_mb=2048 \
    -max_len=8192 -print_final_stats=1 -artifact_prefix="$art/" > "$log" 2>&1
  rc=$?
  set -e
  took=$(( $(date +%s) - start ))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  cov=$(grep -o "cov: [0-9]*" "$log" | tail -1 | cut -d" " -f2 || true)
  line="$t: ${execs:-?} executions in ${took}s (${rate:-?}/s), coverage ${cov:-?} edges, corpus $(ls "$corpus" | wc -l)"
  if [ $rc -ne 0 ]; then
    line="$line: FAILED (exit $rc, see $log and $art/)"
    status=1
    grep -E "ERROR|fuzz:|SUMMARY|Test unit written" "$log" | head -20 || true
  else
    line="$line: no crash, no hang"
  fi
  echo "$line"
  summary+=("$line")
done
echo "== summary"
printf '%s\n' "${summary[@]}"
exit $status
